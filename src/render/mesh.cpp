#include "render/mesh.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <Eigen/Geometry>

namespace plga::render {
namespace {

constexpr int kRoundSegments = 32;

struct Builder {
  std::vector<Vertex>& out;
  Eigen::Matrix3d rotation;
  Eigen::Vector3d offset;

  void vertex(const Eigen::Vector3d& p, const Eigen::Vector3d& n) {
    const Eigen::Vector3d wp = rotation * p + offset;
    const Eigen::Vector3d wn = (rotation * n).normalized();
    out.push_back({{float(wp.x()), float(wp.y()), float(wp.z())}, {float(wn.x()), float(wn.y()), float(wn.z())}});
  }
  void triangle(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c,
                const Eigen::Vector3d& n) {
    vertex(a, n), vertex(b, n), vertex(c, n);
  }
  void quad(const Eigen::Vector3d& a, const Eigen::Vector3d& b, const Eigen::Vector3d& c, const Eigen::Vector3d& d,
            const Eigen::Vector3d& n) {
    triangle(a, b, c, n), triangle(a, c, d, n);
  }
  // a vertical prism over a convex outline, counter-clockwise seen from above
  void prism(const std::vector<Eigen::Vector2d>& outline, double half_height) {
    const double lo = -half_height, hi = half_height;
    const std::size_t n = outline.size();
    for (std::size_t i = 1; i + 1 < n; ++i) {
      const auto& a = outline[0];
      const auto& b = outline[i];
      const auto& c = outline[i + 1];
      triangle({a.x(), a.y(), hi}, {b.x(), b.y(), hi}, {c.x(), c.y(), hi}, {0, 0, 1});
      triangle({a.x(), a.y(), lo}, {c.x(), c.y(), lo}, {b.x(), b.y(), lo}, {0, 0, -1});
    }
    for (std::size_t i = 0; i < n; ++i) {
      const auto& a = outline[i];
      const auto& b = outline[(i + 1) % n];
      const Eigen::Vector2d edge = b - a;
      const Eigen::Vector3d normal(edge.y(), -edge.x(), 0.0);
      quad({a.x(), a.y(), lo}, {b.x(), b.y(), lo}, {b.x(), b.y(), hi}, {a.x(), a.y(), hi}, normal.normalized());
    }
  }
  void sphere(double r) {
    const int rings = 12, segments = 24;
    auto at = [&](int i, int j) {
      const double theta = std::numbers::pi * i / rings, phi = 2.0 * std::numbers::pi * j / segments;
      return Eigen::Vector3d(r * std::sin(theta) * std::cos(phi), r * std::sin(theta) * std::sin(phi),
                             r * std::cos(theta));
    };
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < segments; ++j) {
        const Eigen::Vector3d a = at(i, j), b = at(i + 1, j), c = at(i + 1, j + 1), d = at(i, j + 1);
        // smooth normals read better than facets on round fruit
        vertex(a, a), vertex(b, b), vertex(c, c);
        vertex(a, a), vertex(c, c), vertex(d, d);
      }
  }
};

std::vector<Eigen::Vector2d> ccw(std::vector<Eigen::Vector2d> p) {
  double area = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& a = p[i];
    const auto& b = p[(i + 1) % p.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  if (area < 0) std::reverse(p.begin(), p.end());
  return p;
}

}  // namespace

std::vector<Vertex> mesh_of(const TypeSpec& type) {
  std::vector<Vertex> out;
  for (const auto& part : type.parts) {
    Builder b{out, Eigen::AngleAxisd(part.yaw, Eigen::Vector3d::UnitZ()).toRotationMatrix(), part.offset};
    const Eigen::Vector3d h = part.size / 2;
    switch (part.kind) {
      case PartSpec::Kind::box:
        b.prism({{h.x(), h.y()}, {-h.x(), h.y()}, {-h.x(), -h.y()}, {h.x(), -h.y()}}, h.z());
        break;
      case PartSpec::Kind::cylinder: {
        std::vector<Eigen::Vector2d> circle;
        for (int i = 0; i < kRoundSegments; ++i) {
          const double a = 2.0 * std::numbers::pi * i / kRoundSegments;
          circle.emplace_back(h.x() * std::cos(a), h.y() * std::sin(a));
        }
        b.prism(circle, h.z());
        break;
      }
      case PartSpec::Kind::sphere: b.sphere(h.x()); break;
      case PartSpec::Kind::prism: b.prism(ccw(part.polygon), h.z()); break;
    }
  }
  return out;
}

}  // namespace plga::render
