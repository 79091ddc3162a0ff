#include "envs/layout.hpp"

#include "core/error.hpp"

namespace plga::envs {

Scene sample_scene(const Scenario& scenario, const ContextSpec& context, Rng& rng) {
  const auto& locations = scenario.settings.workspace.locations;
  PLGA_CHECK(!context.layouts.empty(), "the loader refuses contexts without a layout");
  const std::vector<int>& slots = context.layouts[rng.index(context.layouts.size())];

  Scene scene;
  scene.context = context.name;
  for (std::size_t i = 0; i < context.objects.size(); ++i) {
    const ObjectRule& rule = context.objects[i];
    ObjectSpec o;
    o.id = static_cast<int>(i) + 1;
    o.role = rule.role;
    o.type = rule.types[rng.index(rule.types.size())];
    o.texture = rule.textures[rng.index(rule.textures.size())];
    o.slot = slots[i];
    const Eigen::Vector2d& at = locations[static_cast<std::size_t>(o.slot - 1)];
    const double j = scenario.position_jitter;
    const double x = at.x() + rng.uniform(-j, j);
    const double y = at.y() + rng.uniform(-j, j);
    const double yaw = rng.uniform(-scenario.yaw_jitter, scenario.yaw_jitter);
    o.pose.position = {x, y, 0.0};
    o.pose.orientation = quat_from_yaw(yaw);
    scene.objects.push_back(o);
  }
  return scene;
}

}  // namespace plga::envs
