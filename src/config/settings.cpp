#include "config/settings.hpp"

#include "config/fields.hpp"

namespace plga {

// one visitor per section lists every field once (config/fields.hpp), for loading and saving; in plga, not
// an unnamed namespace, so that the templates of fields.hpp find them by argument-dependent lookup
template <class V>
void visit(SimSettings& s, V&& v) {
  v("timestep", s.timestep, {1e-5, 0.1});
  v("solver_iterations", s.solver_iterations, {1, 1000});
  v("gravity", s.gravity, {0.0, 100.0});
  v("rolling_friction", s.rolling_friction, {0.0, 1.0});
  v("linear_damping", s.linear_damping, {0.0, 1.0});
  v("angular_damping", s.angular_damping, {0.0, 1.0});
  v("descend_speed", s.descend_speed, {0.01, 10.0});
  v("touch_speed", s.touch_speed, {0.001, 10.0});
  v("approach_gap", s.approach_gap, {0.0, 0.2});
  v("lift_speed", s.lift_speed, {0.01, 10.0});
  v("move_speed", s.move_speed, {0.01, 10.0});
  v("turn_speed", s.turn_speed, {0.01, 100.0});
  v("acceleration", s.acceleration, {0.01, 100.0});
  v("carry_height", s.carry_height, {0.05, 0.3});
  v("lowest_tip", s.lowest_tip, {0.0, 0.1});
  v("settle_steps", s.settle_steps, {0, 100000});
  v("rest_speed", s.rest_speed, {0.0, 1.0});
  v("sample_every", s.sample_every, {1, 1000});
  v("max_phase_steps", s.max_phase_steps, {10, 1000000});
}

template <class V>
void visit(RenderSettings& s, V&& v) {
  v("width", s.width, {16, 4096});
  v("height", s.height, {16, 4096});
  v("tile_size", s.tile_size, {0.001, 10.0});
  v("table_color", s.table_color, {0.0, 1.0});
  v("light_direction", s.light_direction, {-1e3, 1e3});
  v("ambient", s.ambient, {0.0, 1.0});
}

template <class V>
void visit(Workspace& w, V&& v) {
  v("x_min", w.x_min, {-10.0, 10.0});
  v("x_max", w.x_max, {-10.0, 10.0});
  v("y_min", w.y_min, {-10.0, 10.0});
  v("y_max", w.y_max, {-10.0, 10.0});
  v("locations", w.locations, {-10.0, 10.0});
}

void apply_settings(Settings& settings, const YamlView& block) {
  block.expect_keys({"workspace", "sim", "render"});
  if (auto w = block.get("workspace")) load_fields(settings.workspace, *w);
  if (auto s = block.get("sim")) load_fields(settings.sim, *s);
  if (auto r = block.get("render")) load_fields(settings.render, *r);
  const auto& w = settings.workspace;
  if (w.x_min >= w.x_max || w.y_min >= w.y_max) block.fail("workspace bounds are empty (min must be below max)");
}

nlohmann::json to_json(const Settings& settings) {
  Settings copy = settings;  // a visitor reads and writes, so it takes its section by reference
  return {
      {"workspace", save_fields(copy.workspace)}, {"sim", save_fields(copy.sim)}, {"render", save_fields(copy.render)}};
}

}  // namespace plga
