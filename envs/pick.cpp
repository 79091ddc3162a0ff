#include "envs/pick.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "config/yaml_reader.hpp"
#include "core/error.hpp"
#include "sim/suction.hpp"
#include "sim/world.hpp"

namespace plga::envs {
namespace {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << std::fixed << v;
  return s.str();
}

// where suction can hold a body: the centre of its highest part (a ring or a tray has no top in the middle)
Eigen::Vector2d grasp_point(const TypeSpec& type, const Pose& pose) {
  const PartSpec* best = &type.parts.front();
  auto top = [](const PartSpec& p) { return p.offset.z() + p.size.z() / 2; };
  for (const auto& p : type.parts) {
    const double dt = top(p) - top(*best);
    if (dt > 1e-6 || (dt > -1e-6 && p.offset.head<2>().norm() < best->offset.head<2>().norm())) best = &p;
  }
  const Eigen::Vector3d world = pose.orientation * Eigen::Vector3d(best->offset.x(), best->offset.y(), 0.0);
  return pose.position.head<2>() + world.head<2>();
}

}  // namespace

void PickEnv::validate(const Scenario& scenario) const {
  for (const auto* split : {&scenario.train, &scenario.test})
    for (const auto& context : *split) {
      int targets = 0, goals = 0;
      for (const auto& rule : context.objects) {
        targets += rule.role == "target";
        goals += rule.role == "goal";
        if (rule.role == "target")
          for (const auto& t : rule.types)
            if (catalog_.type(t).is_fixture())
              throw UserError(rule.where + ": the target type '" + t + "' is a fixture (mass 0) and cannot be picked");
      }
      if (targets != 1 || goals != 1)
        throw UserError(context.where + ": pick context '" + context.name +
                        "' needs exactly one object with role target and one with role goal (has " +
                        std::to_string(targets) + " and " + std::to_string(goals) + ")");
    }
}

Action PickEnv::oracle(const Scene& scene) const {
  const ObjectSpec* target = scene.find_role("target");
  const ObjectSpec* goal = scene.find_role("goal");
  PLGA_CHECK(target && goal, "validated pick scenes have a target and a goal");
  const Eigen::Vector2d grasp = grasp_point(catalog_.type(target->type), target->pose);
  // keep the grasp offset so that the body's centre, not the suction point, lands on the goal
  const Eigen::Vector2d place = goal->pose.position.head<2>() + (grasp - target->pose.position.head<2>());
  const double yaw = yaw_of(target->pose.orientation);
  return Action{{{grasp.x(), grasp.y(), yaw}, {place.x(), place.y(), yaw}}};
}

bool PickEnv::judge(const Scene& scene, const std::vector<Pose>& final_poses, const std::vector<double>& bottoms,
                    const std::vector<double>& speeds, const std::vector<bool>& fixtures, double goal_top,
                    double radius, double rest_speed, std::string& outcome) {
  int target = -1, goal = -1;
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    if (scene.objects[i].role == "target") target = static_cast<int>(i);
    if (scene.objects[i].role == "goal") goal = static_cast<int>(i);
  }
  PLGA_CHECK(target >= 0 && goal >= 0, "validated pick scenes have a target and a goal");
  const Eigen::Vector2d goal_xy = final_poses[goal].position.head<2>();
  auto distance = [&](int i) { return (final_poses[i].position.head<2>() - goal_xy).norm(); };
  const double d = distance(target);
  if (d > radius) {
    outcome = "the target ended " + fmt(d) + " m from the goal (allowed " + fmt(radius) + " m)";
    return false;
  }
  if (speeds[target] > rest_speed) {
    outcome = "the target is still moving (" + fmt(speeds[target]) + " m/s)";
    return false;
  }
  if (bottoms[target] > std::max(0.0, goal_top) + 0.03) {
    outcome = "the target is not down on the table or the goal (" + fmt(bottoms[target]) + " m up)";
    return false;
  }
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const int k = static_cast<int>(i);
    if (k == target || k == goal || fixtures[i]) continue;
    if (distance(k) <= radius) {
      outcome = "another object (" + scene.objects[i].texture + " " + scene.objects[i].type + ") is on the goal";
      return false;
    }
  }
  outcome = "ok";
  return true;
}

Episode PickEnv::execute(const Scene& scene, const Action& action) const {
  Episode episode;
  if (action.waypoints.size() != 2) {
    episode.outcome = "a pick action has 2 waypoints (pick, place), got " + std::to_string(action.waypoints.size());
    return episode;
  }
  const auto& settings = scenario_.settings.sim;
  sim::World world(catalog_, settings);
  world.add_scene(scene);
  const PlanarPose& pick = action.waypoints[0];
  sim::Suction suction(world, pick.x, pick.y, pick.yaw);
  sim::PickPlaceResult result = suction.pick_and_place(pick, action.waypoints[1]);
  episode.trajectory = std::move(result.trajectory);

  std::vector<double> bottoms, speeds;
  std::vector<bool> fixtures;
  for (int i = 0; i < world.body_count(); ++i) {
    fixtures.push_back(world.is_fixture(i));
    episode.final_poses.push_back(world.pose(i));
    bottoms.push_back(world.bottom_height(i));
    speeds.push_back(world.linear_velocity(i).norm());
  }
  // a rest threshold twice the settling one: bodies settle to rest_speed, judging allows for jitter
  const ObjectSpec* goal = scene.find_role("goal");
  const int goal_index = static_cast<int>(goal - scene.objects.data());
  const double goal_top = world.bottom_height(goal_index) + catalog_.type(goal->type).extent.z();
  episode.success = judge(scene, episode.final_poses, bottoms, speeds, fixtures, goal_top, scenario_.success_radius,
                          2.0 * settings.rest_speed, episode.outcome);
  if (result.outcome != "ok") episode.outcome = result.outcome + "; " + episode.outcome;
  return episode;
}

}  // namespace plga::envs
