#pragma once
// Bounded fields, listed once. A section lists its fields in a visitor, `template <class V> void
// visit(Section&, V&& v)` calling v(key, field, Range) for each; the same list then reads the section from
// YAML (load_fields: unknown keys, wrong types and values out of range are UserErrors with file:line:col),
// writes it as JSON (save_fields) and reads it from command-line flags (cli/lm_backends.cpp), so the bounds
// of a field cannot differ between the places that read it.
#include <Eigen/Core>
#include <nlohmann/json.hpp>
#include <numbers>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "config/range.hpp"
#include "config/yaml_reader.hpp"

namespace plga {

namespace fields_detail {

template <class T>
using Plain = std::remove_cv_t<std::remove_reference_t<T>>;
template <class T>
struct is_optional : std::false_type {};
template <class T>
struct is_optional<std::optional<T>> : std::true_type {};

struct KeyCollector {
  std::vector<std::string> keys;
  template <class T>
  void operator()(const char* key, T&&, const Range&) {
    keys.push_back(key);
  }
};

struct Reader {
  const YamlView& block;
  template <class T>
  void operator()(const char* key, T&& field, const Range& range) {
    const auto v = block.get(key);
    if (!v) return;
    auto check = [&](double x, const YamlView& at, bool integer) {
      if (!range.contains(x)) at.fail(out_of_range(range, integer, at.is_scalar() ? at.as_string() : ""));
    };
    using F = Plain<T>;
    if constexpr (std::is_same_v<F, Degrees>) {
      const double deg = v->as_double();
      check(deg, *v, false);
      field.radians = deg * std::numbers::pi / 180.0;
    } else if constexpr (std::is_same_v<F, Eigen::Vector3d>) {
      const auto xs = v->as_doubles(3);
      const auto items = v->items();
      for (std::size_t i = 0; i < 3; ++i) check(xs[i], items[i], false);
      field = {xs[0], xs[1], xs[2]};
    } else if constexpr (std::is_same_v<F, std::vector<Eigen::Vector2d>>) {
      field.clear();
      for (const auto& item : v->items()) {
        const auto xy = item.as_doubles(2);
        check(xy[0], item.items()[0], false), check(xy[1], item.items()[1], false);
        field.emplace_back(xy[0], xy[1]);
      }
      if (field.empty()) v->fail("at least one location is needed");
    } else if constexpr (is_optional<F>::value) {
      using Inner = typename F::value_type;
      Inner x{};
      (*this)(key, x, range);
      field = x;
    } else if constexpr (std::is_same_v<F, int>) {
      field = v->as_int();
      check(field, *v, true);
    } else {
      static_assert(std::is_same_v<F, double>, "a field is an int, a double, Degrees, a point list or optional");
      field = v->as_double();
      check(field, *v, false);
    }
  }
};

struct Writer {
  nlohmann::json& out;
  template <class T>
  void operator()(const char* key, T&& field, const Range&) {
    using F = Plain<T>;
    if constexpr (std::is_same_v<F, Degrees>) {
      out[key] = field.radians * 180.0 / std::numbers::pi;
    } else if constexpr (std::is_same_v<F, Eigen::Vector3d>) {
      out[key] = {field.x(), field.y(), field.z()};
    } else if constexpr (std::is_same_v<F, std::vector<Eigen::Vector2d>>) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& p : field) list.push_back({p.x(), p.y()});
      out[key] = list;
    } else if constexpr (is_optional<F>::value) {
      if (field) out[key] = *field;
    } else {
      out[key] = field;
    }
  }
};

}  // namespace fields_detail

/// The keys a section lists, in order.
template <class Section>
std::vector<std::string> field_keys(Section& section) {
  fields_detail::KeyCollector c;
  visit(section, c);
  return c.keys;
}

/// Read the section's fields present in `block` (other keys are the caller's to check).
template <class Section>
void read_fields(Section& section, const YamlView& block) {
  visit(section, fields_detail::Reader{block});
}

/// Read a block that holds the section's fields and nothing else.
template <class Section>
void load_fields(Section& section, const YamlView& block) {
  block.expect_keys(field_keys(section));
  read_fields(section, block);
}

template <class Section>
nlohmann::json save_fields(Section& section) {
  nlohmann::json out = nlohmann::json::object();
  visit(section, fields_detail::Writer{out});
  return out;
}

}  // namespace plga
