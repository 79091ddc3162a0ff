#include "render/textures.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"

namespace plga {
namespace {

// every pattern is a function of tile coordinates (u, v) in [0, 1); u runs right, v runs down
using Color = Eigen::Vector3d;
constexpr double kTwoPi = 6.283185307179586;

double fract(double x) { return x - std::floor(x); }

double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }

double smoothstep(double lo, double hi, double x) {
  const double t = clamp01((x - lo) / (hi - lo));
  return t * t * (3.0 - 2.0 * t);
}

Color mix(const Color& a, const Color& b, double t) { return a + (b - a) * t; }

Color lighten(const Color& c, double t) { return mix(c, Color::Ones(), t); }

// distance (in tile units) from coordinate c to the nearest of n evenly spaced lines, one at c = 0
double line_distance(double c, int n) { return std::abs(fract(c * n + 0.5) - 0.5) / n; }

int wrap(int i, int n) { return ((i % n) + n) % n; }

// value noise on a lattice of px x py cells per tile; indices taken modulo the period make it wrap
class TileNoise {
 public:
  TileNoise(Rng rng, int px, int py) : px_(px), py_(py), values_(static_cast<std::size_t>(px * py)) {
    for (double& value : values_) value = rng.uniform();
  }

  double at(double u, double v) const {
    const double x = u * px_, y = v * py_;
    const double fx = x - std::floor(x), fy = y - std::floor(y);
    const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
    const double sx = fx * fx * (3.0 - 2.0 * fx), sy = fy * fy * (3.0 - 2.0 * fy);
    const double top = value(ix, iy) + (value(ix + 1, iy) - value(ix, iy)) * sx;
    const double bottom = value(ix, iy + 1) + (value(ix + 1, iy + 1) - value(ix, iy + 1)) * sx;
    return top + (bottom - top) * sy;
  }

 private:
  double value(int i, int j) const { return values_[static_cast<std::size_t>(wrap(j, py_) * px_ + wrap(i, px_))]; }
  int px_, py_;
  std::vector<double> values_;
};

// octaves of periodic value noise with doubling periods, normalised to [0, 1]
class TileFbm {
 public:
  TileFbm(const Rng& rng, int px, int py, int octaves) {
    for (int k = 0; k < octaves; ++k)
      layers_.emplace_back(rng.fork(static_cast<std::uint64_t>(k + 1)), px << k, py << k);
  }

  double at(double u, double v) const {
    double sum = 0.0, weight = 1.0, total = 0.0;
    for (const auto& layer : layers_) {
      sum += weight * layer.at(u, v);
      total += weight;
      weight *= 0.5;
    }
    return sum / total;
  }

 private:
  std::vector<TileNoise> layers_;
};

// one jittered point per cell of an n x n grid; neighbour search wraps, so the cells tile
class TileCells {
 public:
  struct Hit {
    double d1, d2;  ///< distance to the nearest and second nearest point, in cells
    int cell;
  };

  TileCells(Rng rng, int n) : n_(n), points_(static_cast<std::size_t>(n * n)) {
    for (auto& p : points_) p = {rng.uniform(0.15, 0.85), rng.uniform(0.15, 0.85)};
  }

  Hit at(double u, double v) const {
    const double x = u * n_, y = v * n_;
    const int ix = static_cast<int>(std::floor(x)), iy = static_cast<int>(std::floor(y));
    Hit hit{1e9, 1e9, 0};
    for (int j = iy - 1; j <= iy + 1; ++j) {
      for (int i = ix - 1; i <= ix + 1; ++i) {
        const int cell = wrap(j, n_) * n_ + wrap(i, n_);
        const auto& p = points_[static_cast<std::size_t>(cell)];
        const double d = std::hypot(i + p[0] - x, j + p[1] - y);
        if (d < hit.d1) {
          hit = {d, hit.d1, cell};
        } else if (d < hit.d2) {
          hit.d2 = d;
        }
      }
    }
    return hit;
  }

 private:
  int n_;
  std::vector<std::array<double, 2>> points_;
};

// samples a colour function at pixel centres; colours are 0..1 RGB, stored as R, G, B bytes
template <class F>
cv::Mat paint(int size, F&& color_at) {
  cv::Mat image(size, size, CV_8UC3);
  for (int y = 0; y < size; ++y) {
    auto* row = image.ptr<cv::Vec3b>(y);
    for (int x = 0; x < size; ++x) {
      const Color c = color_at((x + 0.5) / size, (y + 0.5) / size);
      for (int k = 0; k < 3; ++k) row[x][k] = static_cast<uchar>(std::lround(clamp01(c[k]) * 255.0));
    }
  }
  return image;
}

cv::Mat solid(const TextureSpec& spec, Rng&, int size) {
  return paint(size, [&](double, double) -> Color { return spec.color; });
}

cv::Mat wooden(const TextureSpec& spec, Rng& rng, int size) {
  const TileFbm warp(rng.fork("warp"), 2, 2, 3);
  const TileNoise fibre(rng.fork("fibre"), 4, 64);
  const double p1 = rng.uniform(), p2 = rng.uniform();
  return paint(size, [&](double u, double v) -> Color {
    // four growth rings along v, bent by integer-frequency waves so they still wrap
    const double t = 4.0 * v + 0.08 * std::sin(kTwoPi * (u + p1)) + 0.04 * std::sin(kTwoPi * (3.0 * u + p2)) +
                     0.6 * (warp.at(u, v) - 0.5);
    const double ring = fract(t);
    const double late = smoothstep(0.5, 0.8, ring) * (1.0 - smoothstep(0.84, 0.97, ring));
    const double g = clamp01(0.9 * late + 0.3 * ring + 0.5 * (fibre.at(u, v) - 0.5));
    return mix(spec.color, spec.color2, g);
  });
}

// round specks: one per cell of a jittered grid, each dark, light or absent with its own radius
struct Specks {
  Specks(Rng rng, int n) : cells(rng.fork("cells"), n), kind(static_cast<std::size_t>(n * n)), radius(kind.size()) {
    for (std::size_t i = 0; i < kind.size(); ++i) {
      const double k = rng.uniform();
      kind[i] = k < 0.45 ? -1 : (k < 0.7 ? 1 : 0);
      radius[i] = rng.uniform(0.15, 0.32);
    }
  }
  // -1..1: negative for a dark speck, positive for a light one
  double at(double u, double v) const {
    const auto hit = cells.at(u, v);
    const auto i = static_cast<std::size_t>(hit.cell);
    return kind[i] * (1.0 - smoothstep(radius[i] - 0.06, radius[i] + 0.04, hit.d1));
  }
  TileCells cells;
  std::vector<int> kind;
  std::vector<double> radius;
};

cv::Mat granite(const TextureSpec& spec, Rng& rng, int size) {
  const TileFbm mottle(rng.fork("mottle"), 5, 5, 3);
  const Specks coarse(rng.fork("coarse"), 9), fine(rng.fork("fine"), 17);
  const Color black = spec.color2 * 0.25, white = lighten(spec.color, 0.75);
  return paint(size, [&](double u, double v) -> Color {
    Color c = mix(spec.color, spec.color2, smoothstep(0.38, 0.62, mottle.at(u, v)));
    const double s = std::clamp(coarse.at(u, v) + fine.at(u, v), -1.0, 1.0);
    return s < 0.0 ? mix(c, black, -s) : mix(c, white, s);
  });
}

cv::Mat tiles(const TextureSpec& spec, Rng& rng, int size) {
  std::array<double, 4> shade{};
  for (double& s : shade) s = rng.uniform(0.9, 1.05);
  const TileNoise grain(rng.fork("grain"), 16, 16);
  return paint(size, [&](double u, double v) -> Color {
    // 2 x 2 tiles; the grout lines sit on u, v = 0 and 0.5, split evenly across the wrap
    const double d = std::min(line_distance(u, 2), line_distance(v, 2));
    const double grout = 1.0 - smoothstep(0.018, 0.026, d);
    const int cell = static_cast<int>(v * 2.0) * 2 + static_cast<int>(u * 2.0);
    const double bevel = 1.0 - 0.12 * (1.0 - smoothstep(0.026, 0.05, d));
    const Color tile = spec.color * (shade[static_cast<std::size_t>(cell)] * bevel * (0.96 + 0.08 * grain.at(u, v)));
    return mix(tile, spec.color2, grout);
  });
}

cv::Mat brick(const TextureSpec& spec, Rng& rng, int size) {
  constexpr int kRows = 4, kPerRow = 2;
  std::array<double, kRows * kPerRow> shade{};
  for (double& s : shade) s = rng.uniform(0.82, 1.08);
  const TileNoise rough(rng.fork("rough"), 24, 24);
  return paint(size, [&](double u, double v) -> Color {
    // even row count keeps the half-brick offset of odd rows consistent across the wrap
    const double rv = v * kRows;
    const int row = static_cast<int>(rv);
    const double bu = u * kPerRow + 0.5 * (row % 2);
    const int col = static_cast<int>(bu) % kPerRow;
    const double du = std::min(fract(bu), 1.0 - fract(bu)) / kPerRow;
    const double dv = std::min(fract(rv), 1.0 - fract(rv)) / kRows;
    const double mortar = 1.0 - smoothstep(0.012, 0.02, std::min(du, dv));
    const Color face =
        spec.color * (shade[static_cast<std::size_t>(row * kPerRow + col)] * (0.9 + 0.2 * rough.at(u, v)));
    return mix(face, spec.color2, mortar);
  });
}

cv::Mat carpet(const TextureSpec& spec, Rng& rng, int size) {
  const TileNoise fibre(rng.fork("fibre"), 96, 96), tuft(rng.fork("tuft"), 32, 32);
  return paint(size, [&](double u, double v) -> Color {
    // a diamond lattice (|x| + |y| of triangle waves, integer periods) with a darker centre knot
    const double d = std::abs(fract(4.0 * u) - 0.5) + std::abs(fract(4.0 * v) - 0.5);
    const double outline = 1.0 - smoothstep(0.07, 0.13, std::abs(d - 0.5));
    const double weave = std::max(outline, 0.45 * (1.0 - smoothstep(0.1, 0.2, d)));
    const double fuzz = 0.78 + 0.3 * (0.6 * fibre.at(u, v) + 0.4 * tuft.at(u, v));
    return mix(spec.color, spec.color2, 0.8 * weave) * fuzz;
  });
}

cv::Mat tiger(const TextureSpec& spec, Rng& rng, int size) {
  const TileFbm warp(rng.fork("warp"), 3, 3, 2);
  const TileNoise width(rng.fork("width"), 3, 3);
  const double phase = rng.uniform();
  return paint(size, [&](double u, double v) -> Color {
    // three diagonal stripes per row; integer coefficients of u and v keep them periodic
    const double t =
        3.0 * u + 2.0 * v + 0.12 * std::sin(kTwoPi * (2.0 * u - 2.0 * v + phase)) + 0.3 * (warp.at(u, v) - 0.5);
    const double s = std::abs(fract(t) - 0.5);
    const double half = 0.1 + 0.1 * width.at(u, v);
    const double stripe = 1.0 - smoothstep(half - 0.03, half + 0.01, s);
    return mix(spec.color * (0.92 + 0.12 * warp.at(v, u)), spec.color2, stripe);
  });
}

cv::Mat rainbow(const TextureSpec&, Rng& rng, int size) {
  static const std::array<Color, 6> bands = {Color(0.9, 0.1, 0.1),   Color(1.0, 0.55, 0.05), Color(0.97, 0.9, 0.1),
                                             Color(0.15, 0.72, 0.2), Color(0.12, 0.35, 0.9), Color(0.55, 0.2, 0.8)};
  const double phase = rng.uniform();
  return paint(size, [&](double u, double v) -> Color {
    // red straddles the wrap and the wave stays under half a band, so no band edge touches the border
    const double t = 6.0 * u + 0.5 + 0.3 * std::sin(kTwoPi * (v + phase));
    const int i = static_cast<int>(std::floor(t));
    const double blend = smoothstep(0.8, 1.0, fract(t));
    return mix(bands[static_cast<std::size_t>(wrap(i, 6))], bands[static_cast<std::size_t>(wrap(i + 1, 6))], blend);
  });
}

cv::Mat styrofoam(const TextureSpec& spec, Rng& rng, int size) {
  constexpr int kBeads = 7;
  const TileCells beads(rng.fork("beads"), kBeads);
  std::array<double, kBeads * kBeads> shade{};
  for (double& s : shade) s = rng.uniform(0.96, 1.02);
  const Color base = lighten(spec.color, 0.3);
  return paint(size, [&](double u, double v) -> Color {
    // each bead is a dome, darkest in the creases where two beads meet
    const auto hit = beads.at(u, v);
    const double crease = 1.0 - smoothstep(0.0, 0.12, hit.d2 - hit.d1);
    const double r = hit.d1 / 0.7;
    const double dome = std::sqrt(clamp01(1.0 - r * r));
    return base * (shade[static_cast<std::size_t>(hit.cell)] * (0.8 + 0.2 * dome - 0.08 * crease));
  });
}

cv::Mat plastic(const TextureSpec& spec, Rng& rng, int size) {
  const TileFbm sheen(rng.fork("sheen"), 2, 2, 2);
  return paint(size, [&](double u, double v) -> Color {
    const double n = sheen.at(u, v);
    return mix(spec.color * (0.96 + 0.06 * n), lighten(spec.color, 0.3), 0.5 * smoothstep(0.5, 0.8, n));
  });
}

cv::Mat glass(const TextureSpec& spec, Rng& rng, int size) {
  const TileFbm cloud(rng.fork("cloud"), 2, 2, 2);
  const double p1 = rng.uniform(), p2 = rng.uniform();
  const Color pale = lighten(spec.color, 0.25);
  return paint(size, [&](double u, double v) -> Color {
    // narrow peaks of cos^n along u - v give a few diagonal glints
    const double d = u - v;
    const double streak = std::pow(0.5 + 0.5 * std::cos(kTwoPi * (2.0 * d + p1)), 60.0) +
                          0.7 * std::pow(0.5 + 0.5 * std::cos(kTwoPi * (d + p2)), 200.0);
    const Color body = mix(pale, spec.color * 0.85, 0.5 * cloud.at(u, v) + 0.25 * std::cos(kTwoPi * (u + v)));
    return mix(body, Color::Ones(), clamp01(0.75 * streak));
  });
}

cv::Mat metal(const TextureSpec& spec, Rng& rng, int size) {
  const TileNoise coarse(rng.fork("coarse"), 2, 48), fine(rng.fork("fine"), 4, 160);
  const double phase = rng.uniform();
  return paint(size, [&](double u, double v) -> Color {
    // short periods along u and long ones along v stretch the noise into horizontal brush marks
    const double brushed = 0.55 * coarse.at(u, v) + 0.45 * fine.at(u, v);
    const double band = 0.06 * std::cos(kTwoPi * (v + phase));
    return spec.color * (1.0 + 0.3 * (brushed - 0.5) + band);
  });
}

using PatternFn = cv::Mat (*)(const TextureSpec&, Rng&, int);

const std::vector<std::pair<std::string, PatternFn>>& pattern_table() {
  static const std::vector<std::pair<std::string, PatternFn>> table = {
      {"solid", solid},         {"wooden", wooden},   {"granite", granite}, {"tiles", tiles},
      {"brick", brick},         {"carpet", carpet},   {"tiger", tiger},     {"rainbow", rainbow},
      {"styrofoam", styrofoam}, {"plastic", plastic}, {"glass", glass},     {"metal", metal}};
  return table;
}

}  // namespace

cv::Mat make_texture_image(const TextureSpec& spec, int size) {
  PLGA_CHECK(size > 0, "texture image size must be positive");
  for (const auto& [name, draw] : pattern_table()) {
    if (name != spec.pattern) continue;
    Rng rng(fnv1a64(spec.name));
    return draw(spec, rng, size);
  }
  std::vector<std::string> allowed;
  for (const auto& entry : pattern_table()) allowed.push_back(entry.first);
  const std::string hint = closest_match(spec.pattern, allowed);
  throw UserError("texture \"" + spec.name + "\": unknown pattern \"" + spec.pattern + "\"" +
                  (hint.empty() ? "" : " (did you mean \"" + hint + "\"?)") + "; allowed: " + join_allowed(allowed));
}

}  // namespace plga
