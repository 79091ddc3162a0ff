#include "envs/sweep.hpp"

#include <algorithm>
#include <cmath>

#include "core/error.hpp"
#include "envs/common.hpp"
#include "sim/spatula.hpp"
#include "sim/world.hpp"

namespace plga::envs {
namespace {

constexpr double kMargin = 0.015;  // m, kept between the spatula and anything it must not touch

struct Obstacle {
  Eigen::Vector2d centre;
  double radius;  // footprint circle
  // how far the path's centre line must stay from the centre, turning spatula included
  double clearance() const { return radius + sim::Spatula::reach() + kMargin; }
};

double distance_to_segment(const Eigen::Vector2d& p, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = ab.squaredNorm() < 1e-12 ? 0.0 : std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

bool clear(const std::vector<Eigen::Vector2d>& path, const std::vector<Obstacle>& avoid) {
  for (const auto& o : avoid)
    for (std::size_t i = 1; i < path.size(); ++i)
      if (distance_to_segment(o.centre, path[i - 1], path[i]) < o.clearance()) return false;
  return true;
}


}  // namespace

void SweepEnv::validate(const Scenario& scenario) const {
  check_roles(scenario, catalog_,
              {{"target", 1, 1, true, true}, {"goal", 1, 1}, {"avoid", 0, 1000}, {"other", 0, 1000},
               {"distractor", 0, 1000}});
  for (const auto* split : {&scenario.train, &scenario.test})
    for (const auto& context : *split)
      for (const auto& rule : context.objects)
        if (rule.on_previous)
          throw UserError(rule.where + ": a sweep scene is flat scenery; nothing stands on anything ('on' is for pick and place)");
}

Action SweepEnv::language_only(const Scene& scene) const {
  Scene without = scene;  // nothing is avoided
  for (auto& o : without.objects)
    if (o.role == "avoid") o.role = "other";
  return oracle(without);
}

std::vector<Action> SweepEnv::paths(const Scene& scene) const {
  Eigen::Vector2d from = Eigen::Vector2d::Zero();
  const std::vector<int> targets = with_role(scene, "target");
  for (int i : targets) from += scene.objects[i].pose.position.head<2>();
  from /= static_cast<double>(targets.size());
  const ObjectSpec* goal = scene.find_role("goal");
  PLGA_CHECK(goal != nullptr && !targets.empty(), "validated sweep scenes have targets and a goal");
  const Eigen::Vector2d to = goal->pose.position.head<2>();

  std::vector<Obstacle> avoid;
  for (int i : with_role(scene, "avoid")) {
    const auto& o = scene.objects[i];
    avoid.push_back({o.pose.position.head<2>(), 0.5 * catalog_.type(o.type).extent.head<2>().norm()});
  }
  auto action = [](const std::vector<Eigen::Vector2d>& path) {
    Action a;
    for (const auto& p : path) a.waypoints.push_back({p.x(), p.y(), 0.0});
    return a;
  };
  std::vector<Eigen::Vector2d> straight;
  for (int k = 0; k < kPathPoints; ++k) straight.push_back(from + (to - from) * (double(k) / (kPathPoints - 1)));
  if (clear(straight, avoid)) return {action(straight)};

  // around the first obstacle in the way: two corners beside it, as close as the spatula allows
  const Eigen::Vector2d u = (to - from).normalized();
  const Eigen::Vector2d n(-u.y(), u.x());
  const Workspace& w = scenario_.settings.workspace;
  auto on_table = [&](const Eigen::Vector2d& p) {
    return p.x() >= w.x_min && p.x() <= w.x_max && p.y() >= w.y_min && p.y() <= w.y_max;
  };
  const Obstacle* first = nullptr;
  for (const auto& o : avoid)
    if (distance_to_segment(o.centre, from, to) < o.clearance() &&
        (!first || (o.centre - from).dot(u) < (first->centre - from).dot(u)))
      first = &o;
  PLGA_CHECK(first != nullptr, "a blocked straight path has an obstacle in the way");
  const double along = (first->centre - from).dot(u);
  const double across = (first->centre - from).dot(n);
  // the side away from the robot first
  const double far_side = n.x() >= 0.0 ? 1.0 : -1.0;
  std::vector<Action> out;
  for (double side : {far_side, -far_side})
    for (double extra = 0.0; extra < 0.3; extra += 0.01) {
      const double h = first->clearance() + extra;
      const Eigen::Vector2d c1 = from + std::max(0.0, along - h) * u + (across + side * h) * n;
      const Eigen::Vector2d c2 = from + std::min((to - from).norm(), along + h) * u + (across + side * h) * n;
      const std::vector<Eigen::Vector2d> path = {from, c1, c2, to};
      if (!on_table(c1) || !on_table(c2)) break;
      if (clear(path, avoid)) {
        out.push_back(action(path));
        break;
      }
    }
  // no room to go around on the table: the straight path, which the success rule will judge
  if (out.empty()) out.push_back(action(straight));
  return out;
}

Action SweepEnv::oracle(const Scene& scene) const { return paths(scene).front(); }

double SweepEnv::shortest(const Scene& scene) const {
  double best = 1e9;
  for (const Action& a : paths(scene)) best = std::min(best, path_length(a));
  return best;
}

Episode SweepEnv::execute(const Scene& scene, const Action& action) const {
  Episode episode;
  if (action.waypoints.size() < 2) {
    episode.outcome = "a sweep action has at least 2 waypoints, got " + std::to_string(action.waypoints.size());
    return episode;
  }
  const auto& settings = scenario_.settings.sim;
  sim::World world(catalog_, settings);
  for (const auto& o : scene.objects)
    world.add(catalog_.type(o.type), o.pose, o.role == "target" ? sim::BodyKind::normal : sim::BodyKind::scenery);
  std::vector<Eigen::Vector2d> path;
  for (const auto& p : action.waypoints) path.emplace_back(p.x, p.y);
  const std::vector<int> avoid = with_role(scene, "avoid");
  sim::Spatula spatula(world);
  sim::SweepResult result = spatula.sweep(path, avoid);
  episode.trajectory = std::move(result.trajectory);
  for (int i = 0; i < world.body_count(); ++i) episode.final_poses.push_back(world.pose(i));

  auto fail = [&](std::string why) {
    episode.outcome = result.outcome == "ok" ? why : result.outcome + "; " + why;
    return episode;
  };
  if (!result.touched.empty()) {
    const auto& o = scene.objects[result.touched.front()];
    return fail("the spatula touched the " + o.texture + " " + o.type + ", which the preference avoids");
  }
  const ObjectSpec* goal = scene.find_role("goal");
  const TypeSpec& goal_type = catalog_.type(goal->type);
  int outside = 0;
  for (int i : with_role(scene, "target"))
    if (!inside_footprint(episode.final_poses[i].position.head<2>(), goal_type, goal->pose)) ++outside;
  if (outside > 0)
    return fail(std::to_string(outside) + " of " + std::to_string(with_role(scene, "target").size()) +
                " swept bodies ended outside the " + goal->type);
  const double least = shortest(scene);
  const double taken = path_length(action);
  if (taken > scenario_.path_ratio * least + 1e-9)
    return fail("the path is " + fixed3(taken) + " m, longer than " + fixed3(scenario_.path_ratio) + " x the " +
                fixed3(least) + " m the preference needs");
  if (result.outcome != "ok") {
    episode.outcome = result.outcome;
    return episode;
  }
  episode.success = true;
  episode.outcome = "ok";
  return episode;
}

std::string SweepEnv::success_rule() const {
  return "every swept body ends inside the goal's footprint, nothing avoided is touched at any step, and the "
         "path is at most " + fixed3(scenario_.path_ratio) + " x the shortest one that respects the preference";
}

}  // namespace plga::envs
