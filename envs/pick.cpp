#include "envs/pick.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "envs/common.hpp"
#include "sim/suction.hpp"
#include "sim/world.hpp"

namespace plga::envs {

void PickEnv::validate(const Scenario& scenario) const {
  check_roles(scenario, catalog_,
              {{"target", 1, 1, true}, {"goal", 1, 1}, {"other", 0, 1000}, {"distractor", 0, 1000}});
}

namespace {
Action bring(const Catalog& catalog, const ObjectSpec* target, const ObjectSpec* goal) {
  PLGA_CHECK(target && goal, "validated pick scenes have a target and a goal");
  return carry(catalog, *target, goal->pose.position.head<2>());
}
}  // namespace

Action PickEnv::oracle(const Scene& scene) const {
  return bring(catalog_, scene.find_role("target"), scene.find_role("goal"));
}

namespace {
// the candidate the command allows that is nearest to (far = false) or farthest from the robot
const ObjectSpec* by_distance(const Scenario& scenario, const Scene& scene, bool far) {
  const ObjectSpec* best = nullptr;
  for (const auto& o : scene.objects) {
    if (o.role == "goal" || !scenario.language_relevant.matches(o.type, o.texture)) continue;
    const double d = o.pose.position.head<2>().norm();
    if (!best || (far ? d > best->pose.position.head<2>().norm() : d < best->pose.position.head<2>().norm())) best = &o;
  }
  return best ? best : scene.find_role("target");
}
}  // namespace

Action PickEnv::language_only(const Scene& scene) const {
  return bring(catalog_, by_distance(scenario_, scene, false), scene.find_role("goal"));
}

std::vector<Constant> PickEnv::constants(const Scene& scene) const {
  return {{"nearest", language_only(scene)},
          {"farthest", bring(catalog_, by_distance(scenario_, scene, true), scene.find_role("goal"))}};
}

std::vector<ChoiceRole> PickEnv::choice_roles() const { return {{"pick", true}, {"onto", true}}; }

Choice PickEnv::oracle_choice(const Scene& scene) const {
  const auto all = things(scene);
  return {{{thing_of(all, with_role(scene, "target").front())}, {thing_of(all, with_role(scene, "goal").front())}}};
}

Action PickEnv::ground(const Scene& scene, const Choice& choice) const {
  PLGA_CHECK(choice.chosen.size() == 2 && choice.chosen[0].size() == 1 && choice.chosen[1].size() == 1,
             "a pick choice is one thing to pick and one to put it on");
  const auto all = things(scene);
  const ObjectSpec& object =
      scene.objects[static_cast<std::size_t>(all[static_cast<std::size_t>(choice.chosen[0][0])].front())];
  return carry(catalog_, object, centre_of(scene, all[static_cast<std::size_t>(choice.chosen[1][0])]));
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
    outcome = "the target ended " + fixed3(d) + " m from the goal (allowed " + fixed3(radius) + " m)";
    return false;
  }
  if (speeds[target] > rest_speed) {
    outcome = "the target is still moving (" + fixed3(speeds[target]) + " m/s)";
    return false;
  }
  if (bottoms[target] > std::max(0.0, goal_top) + 0.03) {
    outcome = "the target is not down on the table or the goal (" + fixed3(bottoms[target]) + " m up)";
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

std::string PickEnv::success_rule() const {
  return "the target ends within " + fixed3(scenario_.success_radius) +
         " m of the goal's centre, at rest and down, with no other movable object there";
}

}  // namespace plga::envs
