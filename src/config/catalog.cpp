#include "config/catalog.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <numbers>

#include "config/yaml_reader.hpp"
#include "core/io.hpp"

namespace plga {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

std::vector<Eigen::Vector2d> regular_polygon(int sides, double radius, double phase) {
  std::vector<Eigen::Vector2d> points;
  for (int i = 0; i < sides; ++i) {
    const double a = phase + 2.0 * std::numbers::pi * i / sides;
    points.emplace_back(radius * std::cos(a), radius * std::sin(a));
  }
  return points;
}

bool is_convex(const std::vector<Eigen::Vector2d>& p) {
  if (p.size() < 3) return false;
  int sign = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Eigen::Vector2d a = p[(i + 1) % p.size()] - p[i];
    const Eigen::Vector2d b = p[(i + 2) % p.size()] - p[(i + 1) % p.size()];
    const double cross = a.x() * b.y() - a.y() * b.x();
    if (std::abs(cross) < 1e-12) continue;
    const int s = cross > 0 ? 1 : -1;
    if (sign && s != sign) return false;
    sign = s;
  }
  return sign != 0;
}

double positive(const YamlView& v, const char* what) {
  const double x = v.as_double();
  if (!(x > 0.0) || x > 1.0) v.fail(std::string(what) + " must be in (0, 1] m, got " + std::to_string(x));
  return x;
}

PartSpec prism_part(std::vector<Eigen::Vector2d> points, double height, const YamlView& where) {
  if (!is_convex(points)) where.fail("prism outline must be convex with at least 3 points");
  PartSpec part;
  part.kind = PartSpec::Kind::prism;
  part.polygon = std::move(points);
  double rx = 0, ry = 0;
  for (const auto& q : part.polygon) rx = std::max(rx, std::abs(q.x())), ry = std::max(ry, std::abs(q.y()));
  part.size = {2 * rx, 2 * ry, height};
  return part;
}

// one entry of `parts:` may expand to several primitives (ring, tray, star)
// A strict loader: each key read and checked where it appears, in the file's order, so every message names
// its key; one block per part shape.
std::vector<PartSpec> load_part(const YamlView& v) {
  static const std::vector<std::string> kinds = {"box", "cylinder", "sphere", "prism", "ring", "tray", "star"};
  std::vector<std::string> allowed = kinds;
  allowed.push_back("at");
  allowed.push_back("yaw");
  v.expect_keys(allowed);
  std::vector<std::string> present;
  for (const auto& k : kinds)
    if (v.has(k)) present.push_back(k);
  if (present.size() != 1) v.fail("a part needs exactly one of: " + join_allowed(kinds));
  const std::string kind = present.front();
  const YamlView spec = v[kind];

  std::vector<PartSpec> parts;
  if (kind == "box") {
    const auto s = spec.as_doubles(3);
    PartSpec p;
    p.kind = PartSpec::Kind::box;
    for (int i = 0; i < 3; ++i) p.size[i] = s[i];
    parts.push_back(p);
  } else if (kind == "cylinder") {
    const auto s = spec.as_doubles(2);
    PartSpec p;
    p.kind = PartSpec::Kind::cylinder;
    p.size = {2 * s[0], 2 * s[0], s[1]};
    parts.push_back(p);
  } else if (kind == "sphere") {
    const double r = positive(spec, "sphere radius");
    PartSpec p;
    p.kind = PartSpec::Kind::sphere;
    p.size = {2 * r, 2 * r, 2 * r};
    parts.push_back(p);
  } else if (kind == "prism") {
    const double h = positive(spec["height"], "height");
    if (spec.has("points")) {
      spec.expect_keys({"points", "height"});
      std::vector<Eigen::Vector2d> points;
      for (const auto& item : spec["points"].items()) {
        const auto xy = item.as_doubles(2);
        points.emplace_back(xy[0], xy[1]);
      }
      parts.push_back(prism_part(points, h, spec));
    } else {
      spec.expect_keys({"sides", "radius", "height"});
      const int sides = spec["sides"].as_int();
      if (sides < 3 || sides > 64) spec["sides"].fail("sides must be in 3..64");
      parts.push_back(prism_part(regular_polygon(sides, positive(spec["radius"], "radius"), 0.0), h, spec));
    }
  } else if (kind == "ring") {
    // an annulus from `segments` boxes laid tangentially
    spec.expect_keys({"outer", "inner", "height", "segments"});
    const double outer = positive(spec["outer"], "outer"), inner = positive(spec["inner"], "inner");
    const double h = positive(spec["height"], "height");
    const int n = spec["segments"].as_int();
    if (inner >= outer) spec["inner"].fail("inner radius must be below outer radius");
    if (n < 6 || n > 64) spec["segments"].fail("segments must be in 6..64");
    const double mid = 0.5 * (outer + inner);
    const double chord = 2.0 * outer * std::tan(std::numbers::pi / n);
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * i / n;
      PartSpec p;
      p.kind = PartSpec::Kind::box;
      p.size = {outer - inner, chord, h};
      p.offset = {mid * std::cos(a), mid * std::sin(a), 0.0};
      p.yaw = a;
      parts.push_back(p);
    }
  } else if (kind == "tray") {
    // an open-topped box: a floor and four walls
    spec.expect_keys({"size", "wall"});
    const auto s = spec["size"].as_doubles(3);
    const double t = positive(spec["wall"], "wall");
    if (2 * t >= std::min(s[0], s[1])) spec["wall"].fail("walls leave no room inside the tray");
    auto add = [&](double sx, double sy, double sz, double x, double y, double z) {
      PartSpec p;
      p.kind = PartSpec::Kind::box;
      p.size = {sx, sy, sz};
      p.offset = {x, y, z};
      parts.push_back(p);
    };
    // walls stand on the floor, so only the floor touches the table (fewer contacts to solve)
    const double wall = s[2] - t, mid = t + wall / 2;
    add(s[0], s[1], t, 0, 0, t / 2);
    add(t, s[1], wall, (s[0] - t) / 2, 0, mid);
    add(t, s[1], wall, -(s[0] - t) / 2, 0, mid);
    add(s[0] - 2 * t, t, wall, 0, (s[1] - t) / 2, mid);
    add(s[0] - 2 * t, t, wall, 0, -(s[1] - t) / 2, mid);
  } else if (kind == "star") {
    // a convex core polygon with one triangle per point
    spec.expect_keys({"points", "outer", "inner", "height"});
    const int n = spec["points"].as_int();
    if (n < 3 || n > 12) spec["points"].fail("points must be in 3..12");
    const double outer = positive(spec["outer"], "outer"), inner = positive(spec["inner"], "inner");
    const double h = positive(spec["height"], "height");
    if (inner >= outer) spec["inner"].fail("inner radius must be below outer radius");
    const double half = std::numbers::pi / n;
    parts.push_back(prism_part(regular_polygon(n, inner, half), h, spec));
    for (int i = 0; i < n; ++i) {
      const double a = 2.0 * std::numbers::pi * i / n;
      parts.push_back(prism_part({{outer * std::cos(a), outer * std::sin(a)},
                                  {inner * std::cos(a + half), inner * std::sin(a + half)},
                                  {inner * std::cos(a - half), inner * std::sin(a - half)}},
                                 h, spec));
    }
  }
  for (auto& p : parts) {
    for (int i = 0; i < 3; ++i)
      if (!(p.size[i] > 0.0) || p.size[i] > 1.0) spec.fail("part dimensions must be in (0, 1] m");
    if (p.offset.z() == 0.0) p.offset.z() = p.size.z() / 2;  // rests on the table
  }

  // `at` and `yaw` place the whole entry in the body frame
  Eigen::Vector3d at = Eigen::Vector3d::Zero();
  bool at_has_z = false;
  if (auto a = v.get("at")) {
    const auto xyz = a->as_doubles();
    if (xyz.size() != 2 && xyz.size() != 3) a->fail("expected [x, y] or [x, y, z]");
    at = {xyz[0], xyz[1], xyz.size() == 3 ? xyz[2] : 0.0};
    at_has_z = xyz.size() == 3;
  }
  const double yaw = v.get("yaw") ? v["yaw"].as_double() * kDegree : 0.0;
  const Eigen::Rotation2Dd rot(yaw);
  for (auto& p : parts) {
    const Eigen::Vector2d xy = rot * p.offset.head<2>() + at.head<2>();
    const double z = at_has_z ? at.z() + (p.offset.z() - p.size.z() / 2) : p.offset.z();
    p.offset = {xy.x(), xy.y(), z};
    p.yaw += yaw;
  }
  return parts;
}

// axis-aligned extent of all parts, from the corners of each part's bounding box
Eigen::Vector3d extent_of(const std::vector<PartSpec>& parts) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = Eigen::Vector3d::Constant(-1e9);
  for (const auto& p : parts) {
    const Eigen::Rotation2Dd rot(p.yaw);
    const Eigen::Vector3d h = p.size / 2;
    const bool round = p.kind == PartSpec::Kind::cylinder || p.kind == PartSpec::Kind::sphere;
    for (int sx = -1; sx <= 1; sx += 2)
      for (int sy = -1; sy <= 1; sy += 2) {
        const Eigen::Vector2d c = round ? Eigen::Vector2d(sx * h.x(), sy * h.y())
                                        : Eigen::Vector2d(rot * Eigen::Vector2d(sx * h.x(), sy * h.y()));
        for (int d = 0; d < 2; ++d) {
          lo[d] = std::min(lo[d], p.offset[d] + c[d]);
          hi[d] = std::max(hi[d], p.offset[d] + c[d]);
        }
      }
    lo.z() = std::min(lo.z(), p.offset.z() - h.z());
    hi.z() = std::max(hi.z(), p.offset.z() + h.z());
  }
  return hi - lo;
}

Eigen::Vector3d load_color(const YamlView& v) {
  const auto c = v.as_doubles(3);
  for (double x : c)
    if (x < 0.0 || x > 1.0) v.fail("colour components must be in [0, 1]");
  return {c[0], c[1], c[2]};
}

// VIMA-Bench's dark variant: HSV value lowered by 0.3, hue and saturation kept
Eigen::Vector3d darker(const Eigen::Vector3d& rgb) {
  const double v = rgb.maxCoeff();
  if (v <= 0.0) return rgb;
  const double scale = std::max(0.0, v - 0.3) / v;
  return rgb * scale;
}

}  // namespace

namespace {
bool covers(const PartSpec& part, const Eigen::Vector2d& body_point) {
  const Eigen::Vector2d q = Eigen::Rotation2Dd(-part.yaw) * (body_point - part.offset.head<2>());
  switch (part.kind) {
    case PartSpec::Kind::box: return std::abs(q.x()) <= part.size.x() / 2 && std::abs(q.y()) <= part.size.y() / 2;
    case PartSpec::Kind::cylinder:
    case PartSpec::Kind::sphere: return q.norm() <= part.size.x() / 2;
    case PartSpec::Kind::prism: {
      // convex outline: the point is on the inner side of every edge (either winding)
      double sign = 0.0;
      for (std::size_t k = 0; k < part.polygon.size(); ++k) {
        const Eigen::Vector2d a = part.polygon[k], b = part.polygon[(k + 1) % part.polygon.size()];
        const double cross = (b - a).x() * (q - a).y() - (b - a).y() * (q - a).x();
        if (cross * sign < 0.0) return false;
        if (cross != 0.0) sign = cross;
      }
      return true;
    }
  }
  return false;
}
}  // namespace

Pose resting_pose(const Catalog& catalog, const Scene& scene, std::size_t i) {
  const ObjectSpec& object = scene.objects.at(i);
  Pose pose = object.pose;
  if (object.on == 0) return pose;
  const ObjectSpec& support = scene.objects.at(static_cast<std::size_t>(object.on - 1));
  const TypeSpec& base = catalog.type(support.type);
  const TypeSpec& item = catalog.type(object.type);
  const Eigen::Rotation2Dd to_support(-yaw_of(support.pose.orientation));
  const double r = 0.25 * std::min(item.extent.x(), item.extent.y());
  double top = 0.0;
  for (int a = -4; a <= 4; ++a)
    for (int b = -4; b <= 4; ++b) {
      const Eigen::Vector2d world = pose.position.head<2>() + Eigen::Vector2d(r * a / 4, r * b / 4);
      const Eigen::Vector2d local = to_support * (world - support.pose.position.head<2>());
      for (const PartSpec& part : base.parts)
        if (covers(part, local)) top = std::max(top, part.offset.z() + part.size.z() / 2);
    }
  pose.position.z() = support.pose.position.z() + top;
  return pose;
}

const std::vector<std::string>& texture_patterns() {
  static const std::vector<std::string> patterns = {"solid", "wooden",  "granite",   "tiles",   "brick", "carpet",
                                                    "tiger", "rainbow", "styrofoam", "plastic", "glass", "metal"};
  return patterns;
}

Catalog Catalog::load(const std::filesystem::path& file) {
  const YamlView root = YamlView::load_file(file);
  root.expect_keys({"textures", "types"});
  Catalog catalog;
  catalog.file_ = file;

  for (const auto& [name, v] : root["textures"].entries()) {
    TextureSpec t;
    t.name = name;
    v.expect_keys({"color", "color2", "pattern", "dark_of"});
    if (auto base = v.get("dark_of")) {
      const std::string of = base->as_string();
      const auto it = catalog.texture_index_.find(of);
      if (it == catalog.texture_index_.end()) base->fail("'" + of + "' must be defined above '" + name + "'");
      t = catalog.textures_[it->second];
      t.name = name;
      t.color = darker(t.color);
      t.color2 = darker(t.color2);
    } else {
      t.color = load_color(v["color"]);
      if (auto c2 = v.get("color2")) t.color2 = load_color(*c2);
      if (auto p = v.get("pattern")) t.pattern = p->as_choice(texture_patterns());
    }
    catalog.texture_index_[name] = static_cast<int>(catalog.textures_.size());
    catalog.textures_.push_back(t);
  }

  for (const auto& [name, v] : root["types"].entries()) {
    v.expect_keys({"mass", "friction", "parts"});
    TypeSpec t;
    t.name = name;
    t.mass = v["mass"].as_double();
    if (t.mass < 0.0 || t.mass > 20.0) v["mass"].fail("mass must be in [0, 20] kg (0 = fixture)");
    if (auto f = v.get("friction")) {
      t.friction = f->as_double();
      if (t.friction < 0.0 || t.friction > 2.0) f->fail("friction must be in [0, 2]");
    }
    for (const auto& part : v["parts"].items())
      for (auto& p : load_part(part)) t.parts.push_back(p);
    if (t.parts.empty()) v["parts"].fail("a type needs at least one part");
    t.extent = extent_of(t.parts);
    catalog.type_index_[name] = static_cast<int>(catalog.types_.size());
    catalog.types_.push_back(std::move(t));
  }
  return catalog;
}

const Catalog& Catalog::standard() {
  static const Catalog catalog = load(assets_dir() / "catalog.yaml");
  return catalog;
}

namespace {
template <class Map>
int lookup(const Map& index, const std::string& name, const char* what, const std::vector<std::string>& names) {
  const auto it = index.find(name);
  if (it != index.end()) return it->second;
  const std::string hint = closest_match(name, names);
  throw UserError(std::string(what) + " '" + name + "' is not in the catalog" + did_you_mean(hint) +
                  "; allowed: " + join_allowed(names));
}
}  // namespace

int Catalog::type_index(const std::string& name) const {
  return lookup(type_index_, name, "object type", type_names());
}
int Catalog::texture_index(const std::string& name) const {
  return lookup(texture_index_, name, "texture", texture_names());
}
const TypeSpec& Catalog::type(const std::string& name) const { return types_[type_index(name)]; }
const TextureSpec& Catalog::texture(const std::string& name) const { return textures_[texture_index(name)]; }

std::vector<std::string> Catalog::type_names() const {
  std::vector<std::string> out;
  for (const auto& t : types_) out.push_back(t.name);
  return out;
}
std::vector<std::string> Catalog::texture_names() const {
  std::vector<std::string> out;
  for (const auto& t : textures_) out.push_back(t.name);
  return out;
}

}  // namespace plga
