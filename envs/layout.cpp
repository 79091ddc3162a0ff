#include "envs/layout.hpp"

#include "core/error.hpp"

namespace plga::envs {

Scene sample_scene(const Scenario& scenario, const ContextSpec& context, Rng& features, Rng& rng) {
  const auto& locations = scenario.settings.workspace.locations;
  PLGA_CHECK(!context.layouts.empty(), "the loader refuses contexts without a layout");
  const std::vector<int>& slots = context.layouts[rng.index(context.layouts.size())];

  Scene scene;
  scene.context = context.name;
  for (std::size_t i = 0; i < context.objects.size(); ++i) {
    const ObjectRule& rule = context.objects[i];
    PLGA_CHECK(rule.personal.empty() || !rule.pairs.empty(), "personal rules are resolved by for_participant");
    const std::vector<Feature> drawn = candidates(rule);
    const Eigen::Vector2d& at = locations[static_cast<std::size_t>(slots[i] - 1)];
    const double j = scenario.position_jitter;
    Eigen::Vector2d centre(at.x() + rng.uniform(-j, j), at.y() + rng.uniform(-j, j));
    const int support = rule.on_previous ? scene.objects.back().id : 0;
    if (support != 0) centre = scene.objects.back().pose.position.head<2>();
    // a cluster (dust) shares one feature; each body gets its own yaw
    const Feature& feature = drawn[features.index(drawn.size())];
    for (const Eigen::Vector2d& offset : cluster_offsets(rule.count, rule.body_radius)) {
      ObjectSpec o;
      o.id = static_cast<int>(scene.objects.size()) + 1;
      o.role = rule.role;
      o.type = feature.type;
      o.texture = feature.texture;
      o.slot = slots[i];
      o.on = support;
      const double yaw = rng.uniform(-scenario.yaw_jitter, scenario.yaw_jitter);
      o.pose.position = {centre.x() + offset.x(), centre.y() + offset.y(), 0.0};
      o.pose.orientation = quat_from_yaw(yaw);
      scene.objects.push_back(o);
    }
  }
  return scene;
}

}  // namespace plga::envs
