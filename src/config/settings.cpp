#include "config/settings.hpp"

#include "config/yaml_reader.hpp"

namespace plga {
namespace {

// one visitor per section lists every field once, for both loading and saving
template <class V>
void visit(SimSettings& s, V&& v) {
  v("timestep", s.timestep, 1e-5, 0.1);
  v("solver_iterations", s.solver_iterations, 1, 1000);
  v("gravity", s.gravity, 0.0, 100.0);
  v("rolling_friction", s.rolling_friction, 0.0, 1.0);
  v("linear_damping", s.linear_damping, 0.0, 1.0);
  v("angular_damping", s.angular_damping, 0.0, 1.0);
  v("descend_speed", s.descend_speed, 0.01, 10.0);
  v("touch_speed", s.touch_speed, 0.001, 10.0);
  v("approach_gap", s.approach_gap, 0.0, 0.2);
  v("lift_speed", s.lift_speed, 0.01, 10.0);
  v("move_speed", s.move_speed, 0.01, 10.0);
  v("turn_speed", s.turn_speed, 0.01, 100.0);
  v("acceleration", s.acceleration, 0.01, 100.0);
  v("carry_height", s.carry_height, 0.05, 0.3);
  v("lowest_tip", s.lowest_tip, 0.0, 0.1);
  v("settle_steps", s.settle_steps, 0, 100000);
  v("rest_speed", s.rest_speed, 0.0, 1.0);
  v("sample_every", s.sample_every, 1, 1000);
  v("max_phase_steps", s.max_phase_steps, 10, 1000000);
}

template <class V>
void visit(RenderSettings& s, V&& v) {
  v("width", s.width, 16, 4096);
  v("height", s.height, 16, 4096);
  v("tile_size", s.tile_size, 0.001, 10.0);
  v("table_color", s.table_color, 0.0, 1.0);
  v("light_direction", s.light_direction, -1e3, 1e3);
  v("ambient", s.ambient, 0.0, 1.0);
}

template <class V>
void visit(Workspace& w, V&& v) {
  v("x_min", w.x_min, -10.0, 10.0);
  v("x_max", w.x_max, -10.0, 10.0);
  v("y_min", w.y_min, -10.0, 10.0);
  v("y_max", w.y_max, -10.0, 10.0);
  v("locations", w.locations, -10.0, 10.0);
}

struct Saver {
  nlohmann::json& out;
  template <class T>
  void operator()(const char* key, T& value, double, double) {
    if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
      out[key] = {value.x(), value.y(), value.z()};
    } else if constexpr (std::is_same_v<T, std::vector<Eigen::Vector2d>>) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& p : value) list.push_back({p.x(), p.y()});
      out[key] = list;
    } else {
      out[key] = value;
    }
  }
};

struct Loader {
  const YamlView& block;
  std::vector<std::string> keys;
  bool collecting = true;
  template <class T>
  void operator()(const char* key, T& value, double lo, double hi) {
    if (collecting) {
      keys.push_back(key);
      return;
    }
    auto v = block.get(key);
    if (!v) return;
    auto check = [&](double x, const YamlView& at) {
      if (x < lo || x > hi)
        at.fail("value " + std::to_string(x) + " is outside [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    };
    if constexpr (std::is_same_v<T, Eigen::Vector3d>) {
      const auto xs = v->as_doubles(3);
      for (double x : xs) check(x, *v);
      value = {xs[0], xs[1], xs[2]};
    } else if constexpr (std::is_same_v<T, std::vector<Eigen::Vector2d>>) {
      value.clear();
      for (const auto& item : v->items()) {
        const auto xy = item.as_doubles(2);
        check(xy[0], item), check(xy[1], item);
        value.emplace_back(xy[0], xy[1]);
      }
      if (value.empty()) v->fail("at least one location is needed");
    } else if constexpr (std::is_same_v<T, int>) {
      value = v->as_int();
      check(value, *v);
    } else {
      value = v->as_double();
      check(value, *v);
    }
  }
};

template <class Section>
void load_section(Section& section, const YamlView& block) {
  Loader loader{block, {}, true};
  visit(section, loader);
  block.expect_keys(loader.keys);
  loader.collecting = false;
  visit(section, loader);
}

}  // namespace

void apply_settings(Settings& settings, const YamlView& block) {
  block.expect_keys({"workspace", "sim", "render"});
  if (auto w = block.get("workspace")) load_section(settings.workspace, *w);
  if (auto s = block.get("sim")) load_section(settings.sim, *s);
  if (auto r = block.get("render")) load_section(settings.render, *r);
  const auto& w = settings.workspace;
  if (w.x_min >= w.x_max || w.y_min >= w.y_max) block.fail("workspace bounds are empty (min must be below max)");
}

nlohmann::json to_json(const Settings& settings) {
  Settings copy = settings;
  nlohmann::json out;
  visit(copy.workspace, Saver{out["workspace"]});
  visit(copy.sim, Saver{out["sim"]});
  visit(copy.render, Saver{out["render"]});
  return out;
}

}  // namespace plga
