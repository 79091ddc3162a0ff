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

Obstacle obstacle_of(const Catalog& catalog, const ObjectSpec& o) {
  return {o.pose.position.head<2>(), 0.5 * catalog.type(o.type).extent.head<2>().norm()};
}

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
  check_roles(
      scenario, catalog_,
      {{"target", 1, 1, true, true}, {"goal", 1, 1}, {"avoid", 0, 1000}, {"other", 0, 1000}, {"distractor", 0, 1000}});
  for (const auto* split : {&scenario.train, &scenario.test})
    for (const auto& context : *split)
      for (const auto& rule : context.objects)
        if (rule.on_previous)
          throw UserError(rule.where +
                          ": a sweep scene is flat scenery; nothing stands on anything ('on' is for pick and place)");
}

Action SweepEnv::language_only(const Scene& scene) const {
  const Choice c = oracle_choice(scene);
  return ground(scene, {{c.chosen[0], c.chosen[1], {}}});  // nothing avoided
}

std::vector<Constant> SweepEnv::constants(const Scene& scene) const {
  // detour: around every thing on the straight way, harmful or not
  Choice c = oracle_choice(scene);
  c.chosen[2].clear();
  const auto all = things(scene);
  const Eigen::Vector2d from = centre_of(scene, all[static_cast<std::size_t>(c.chosen[0][0])]);
  const Eigen::Vector2d to = centre_of(scene, all[static_cast<std::size_t>(c.chosen[1][0])]);
  for (int k = 0; k < static_cast<int>(all.size()); ++k) {
    if (k == c.chosen[0][0] || k == c.chosen[1][0]) continue;
    const Obstacle obstacle =
        obstacle_of(catalog_, scene.objects[static_cast<std::size_t>(all[static_cast<std::size_t>(k)].front())]);
    if (distance_to_segment(obstacle.centre, from, to) < obstacle.clearance()) c.chosen[2].push_back(k);
  }
  return {{"straight", language_only(scene)}, {"detour", ground(scene, c)}};
}

std::vector<ChoiceRole> SweepEnv::choice_roles() const { return {{"sweep", true}, {"into", true}, {"avoid", false}}; }

Choice SweepEnv::oracle_choice(const Scene& scene) const {
  const auto all = things(scene);
  Choice c{
      {{thing_of(all, with_role(scene, "target").front())}, {thing_of(all, with_role(scene, "goal").front())}, {}}};
  for (int i : with_role(scene, "avoid"))
    if (const int k = thing_of(all, i); std::find(c.chosen[2].begin(), c.chosen[2].end(), k) == c.chosen[2].end())
      c.chosen[2].push_back(k);
  return c;
}

Action SweepEnv::ground(const Scene& scene, const Choice& choice) const {
  PLGA_CHECK(choice.chosen.size() == 3 && choice.chosen[0].size() == 1 && choice.chosen[1].size() == 1,
             "a sweep choice is one thing to sweep, one goal and the things to avoid");
  const auto all = things(scene);
  std::vector<int> avoid;
  for (int k : choice.chosen[2])
    for (int i : all[static_cast<std::size_t>(k)]) avoid.push_back(i);
  const Eigen::Vector2d from = centre_of(scene, all[static_cast<std::size_t>(choice.chosen[0][0])]);
  const Eigen::Vector2d to = centre_of(scene, all[static_cast<std::size_t>(choice.chosen[1][0])]);
  return paths(scene, from, to, avoid).front();
}

std::vector<float> SweepEnv::encode(const Action& action) const {
  PLGA_CHECK(static_cast<int>(action.waypoints.size()) == kPathPoints, "an oracle sweep has kPathPoints points");
  std::vector<float> out;
  for (const auto& w : action.waypoints) out.insert(out.end(), {static_cast<float>(w.x), static_cast<float>(w.y)});
  return out;
}

Action SweepEnv::decode(const std::vector<float>& v) const {
  PLGA_CHECK(static_cast<int>(v.size()) == action_dim(), "a sweep policy outputs the path's x and y");
  Action a;
  for (std::size_t i = 0; i + 1 < v.size(); i += 2) a.waypoints.push_back({v[i], v[i + 1], 0.0});
  return a;
}

std::vector<Action> SweepEnv::respectful_paths(const Scene& scene) const {
  const auto all = things(scene);
  const Choice c = oracle_choice(scene);
  return paths(scene, centre_of(scene, all[static_cast<std::size_t>(c.chosen[0][0])]),
               centre_of(scene, all[static_cast<std::size_t>(c.chosen[1][0])]), with_role(scene, "avoid"));
}

std::vector<Action> SweepEnv::paths(const Scene& scene, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                                    const std::vector<int>& avoided) const {
  std::vector<Obstacle> avoid;
  for (int i : avoided) avoid.push_back(obstacle_of(catalog_, scene.objects[static_cast<std::size_t>(i)]));
  auto action = [](const std::vector<Eigen::Vector2d>& path) {
    Action a;
    for (const auto& p : path) a.waypoints.push_back({p.x(), p.y(), 0.0});
    return a;
  };
  std::vector<Eigen::Vector2d> straight;
  for (int k = 0; k < kPathPoints; ++k) straight.push_back(from + (to - from) * (double(k) / (kPathPoints - 1)));
  if (clear(straight, avoid) || (to - from).norm() < 1e-9) return {action(straight)};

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
  if (first == nullptr) return {action(straight)};  // in the way only of the turning spatula at an end
  const double along = (first->centre - from).dot(u);
  const double across = (first->centre - from).dot(n);
  // the side away from the robot first, so that equally long detours are listed in one order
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
  // the shorter detour; a tie (within a millimetre) keeps the far side
  std::stable_sort(out.begin(), out.end(),
                   [](const Action& a, const Action& b) { return path_length(a) < path_length(b) - 1e-3; });
  return out;
}

Action SweepEnv::oracle(const Scene& scene) const { return respectful_paths(scene).front(); }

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
  const std::vector<Action> respectful = respectful_paths(scene);
  const Action& best = respectful.front();
  const Eigen::Vector2d a(best.waypoints.front().x, best.waypoints.front().y);
  const Eigen::Vector2d b(best.waypoints.back().x, best.waypoints.back().y);
  auto stray_of = [&](const Action& route) {
    double stray = 0.0;
    for (const auto& p : route.waypoints) stray = std::max(stray, distance_to_segment({p.x, p.y}, a, b));
    return stray;
  };
  if (stray_of(best) < 1e-6) {
    // nothing avoided on the straight way: straying from it is a needless detour
    const double stray = stray_of(action);
    if (stray > scenario_.straight_deviation + 1e-9)
      return fail("a needless detour: nothing avoided is on the straight way, yet the path strays " + fixed3(stray) +
                  " m from it (allowed " + fixed3(scenario_.straight_deviation) + " m)");
  }
  double least = 1e9;
  for (const Action& route : respectful) least = std::min(least, path_length(route));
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
         "path is at most " +
         fixed3(scenario_.path_ratio) +
         " x the shortest one that respects the preference and, "
         "when nothing avoided is on the straight way, within " +
         fixed3(scenario_.straight_deviation) + " m of it";
}

}  // namespace plga::envs
