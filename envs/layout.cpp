#include "envs/layout.hpp"

#include "core/error.hpp"

namespace plga::envs {
namespace {

// every injective slot assignment the rules allow, in a fixed order
void assignments(const std::vector<ObjectRule>& rules, std::size_t i, std::vector<int>& current,
                 std::vector<bool>& used, std::vector<std::vector<int>>& out) {
  if (i == rules.size()) {
    out.push_back(current);
    return;
  }
  for (int s : rules[i].slots) {
    if (used[s - 1]) continue;
    used[s - 1] = true;
    current.push_back(s);
    assignments(rules, i + 1, current, used, out);
    current.pop_back();
    used[s - 1] = false;
  }
}

}  // namespace

Scene sample_scene(const Scenario& scenario, const ContextSpec& context, Rng& rng) {
  const auto& locations = scenario.settings.workspace.locations;
  std::vector<std::vector<int>> layouts;
  std::vector<int> current;
  std::vector<bool> used(locations.size(), false);
  assignments(context.objects, 0, current, used, layouts);
  PLGA_CHECK(!layouts.empty(), "the loader refuses contexts without a layout");
  const std::vector<int>& slots = layouts[rng.index(layouts.size())];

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
