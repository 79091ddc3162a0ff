#include "envs/layout.hpp"

#include "core/error.hpp"

namespace plga::envs {
namespace {

constexpr int kPlacementTries = 200;  // draws of a free object before its context is called impossible
constexpr double kGap = 0.01;         // m, kept between free objects and anything else

}  // namespace

// One pass over the context's rules in order, because a rule may stand on or between the ones before it
// and every draw must come from the streams in the same order (determinism); split, the order would be
// spread over several functions.
Scene sample_scene(const Scenario& scenario, const ContextSpec& context, Rng& features, Rng& rng,
                   const std::string& which) {
  const auto& locations = scenario.settings.workspace.locations;
  const Workspace& w = scenario.settings.workspace;
  PLGA_CHECK(!context.layouts.empty(), "the loader refuses contexts without a layout");
  PLGA_CHECK(&features != &rng, "features and places come from two generators");
  const std::size_t n = context.objects.size();

  // each rule's feature first, in rule order: `features` is a stream of its own, so this is the order it
  // always had, and a placement message can name what it was placing
  std::vector<Feature> feature;
  for (const ObjectRule& rule : context.objects) {
    PLGA_CHECK(rule.personal == PersonalDraw::none || !rule.pairs.empty(),
               "personal rules are resolved by for_participant");
    const std::vector<Feature> drawn = drawable(rule);
    feature.push_back(drawn[features.index(drawn.size())]);  // a cluster (dust) shares one feature
  }
  const std::vector<int>& slots = context.layouts[rng.index(context.layouts.size())];

  // where each rule's centre goes: slots (with jitter) first, then free objects in order, kept apart
  std::vector<Eigen::Vector2d> centre(n, Eigen::Vector2d::Zero());
  std::vector<bool> placed(n, false);
  const double j = scenario.position_jitter;
  for (std::size_t i = 0; i < n; ++i) {
    const ObjectRule& rule = context.objects[i];
    if (rule.free()) continue;
    const Eigen::Vector2d& at = locations[static_cast<std::size_t>(slots[i] - 1)];
    centre[i] = {at.x() + rng.uniform(-j, j), at.y() + rng.uniform(-j, j)};
    if (rule.on_previous) centre[i] = centre[i - 1];
    placed[i] = true;
  }
  auto clear_of_others = [&](std::size_t i, const Eigen::Vector2d& p) {
    const double r = context.objects[i].body_radius;
    if (p.x() - r < w.x_min || p.x() + r > w.x_max || p.y() - r < w.y_min || p.y() + r > w.y_max) return false;
    for (std::size_t k = 0; k < n; ++k) {
      if (k == i || !placed[k]) continue;
      const ObjectRule& other = context.objects[k];
      const double reach = other.body_radius + cluster_offsets(other.count, other.body_radius).front().norm();
      if ((centre[k] - p).norm() < r + reach + kGap) return false;
    }
    return true;
  };
  for (std::size_t i = 0; i < n; ++i) {
    const ObjectRule& rule = context.objects[i];
    if (!rule.free()) continue;
    bool ok = false;
    for (int attempt = 0; attempt < kPlacementTries && !ok; ++attempt) {
      Eigen::Vector2d p;
      if (rule.area) {
        p = {rng.uniform(rule.area->x_min, rule.area->x_max), rng.uniform(rule.area->y_min, rule.area->y_max)};
      } else {
        const auto& b = *rule.between;
        const Eigen::Vector2d from = centre[static_cast<std::size_t>(b.from - 1)];
        const Eigen::Vector2d to = centre[static_cast<std::size_t>(b.to - 1)];
        const Eigen::Vector2d u = (to - from).normalized();
        const double side = rng.uniform(0.0, 1.0) < 0.5 ? -1.0 : 1.0;
        p = from + rng.uniform(b.along_min, b.along_max) * (to - from) +
            side * rng.uniform(b.across_min, b.across_max) * Eigen::Vector2d(-u.y(), u.x());
      }
      ok = clear_of_others(i, p);
      if (ok) centre[i] = p;
    }
    if (!ok)
      throw UserError(rule.where + ": context '" + context.name + "', " + which +
                      (scenario.participant.empty() ? "" : ", participant " + scenario.participant) +
                      ": no place found for the " + rule.role + " (" + feature[i].texture + " " + feature[i].type +
                      ") in " + std::to_string(kPlacementTries) +
                      " draws that keeps it on the table and clear of the others; widen its area or its range");
    placed[i] = true;
  }

  Scene scene;
  scene.context = context.name;
  for (std::size_t i = 0; i < n; ++i) {
    const ObjectRule& rule = context.objects[i];
    const int support = rule.on_previous ? scene.objects.back().id : 0;
    // each body of a cluster gets its own yaw
    for (const Eigen::Vector2d& offset : cluster_offsets(rule.count, rule.body_radius)) {
      ObjectSpec o;
      o.id = static_cast<int>(scene.objects.size()) + 1;
      o.role = rule.role;
      o.type = feature[i].type;
      o.texture = feature[i].texture;
      o.slot = slots[i];
      o.on = support;
      const double yaw = rng.uniform(-scenario.yaw_jitter, scenario.yaw_jitter);
      o.pose.position = {centre[i].x() + offset.x(), centre[i].y() + offset.y(), 0.0};
      if (support != 0) o.pose.position.head<2>() = scene.objects.back().pose.position.head<2>();
      o.pose.orientation = quat_from_yaw(yaw);
      scene.objects.push_back(o);
    }
  }
  return scene;
}

}  // namespace plga::envs
