#include "render/textures.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "core/error.hpp"

using plga::TextureSpec;

namespace {

const std::vector<std::string> kPatterns = {"solid", "wooden",  "granite",   "tiles",   "brick", "carpet",
                                            "tiger", "rainbow", "styrofoam", "plastic", "glass", "metal"};

// colours a catalog would plausibly give each pattern; the rest get mid and dark gray
TextureSpec spec_for(const std::string& pattern, const std::string& name = "") {
  using C = Eigen::Vector3d;
  static const std::map<std::string, std::pair<C, C>> colors = {
      {"solid", {C(0.2, 0.5, 0.9), C(1.0, 0.0, 0.0)}},       {"wooden", {C(0.78, 0.58, 0.36), C(0.45, 0.28, 0.14)}},
      {"tiles", {C(0.85, 0.88, 0.92), C(0.4, 0.4, 0.4)}},    {"brick", {C(0.65, 0.25, 0.18), C(0.8, 0.78, 0.72)}},
      {"carpet", {C(0.55, 0.12, 0.15), C(0.3, 0.05, 0.1)}},  {"tiger", {C(0.95, 0.5, 0.1), C(0.05, 0.04, 0.03)}},
      {"styrofoam", {C(0.92, 0.92, 0.9), C(0.3, 0.3, 0.3)}}, {"plastic", {C(0.2, 0.4, 0.85), C(0.3, 0.3, 0.3)}},
      {"glass", {C(0.7, 0.85, 0.92), C(0.3, 0.3, 0.3)}}};
  const auto it = colors.find(pattern);
  const auto [color, color2] = it != colors.end() ? it->second : std::pair<C, C>(C(0.6, 0.6, 0.6), C(0.3, 0.3, 0.3));
  return TextureSpec{name.empty() ? "test_" + pattern : name, pattern, color, color2};
}

cv::Vec3d pixel(const cv::Mat& image, int x, int y) {
  const auto p = image.at<cv::Vec3b>(y, x);
  return {double(p[0]), double(p[1]), double(p[2])};
}

double abs_diff(const cv::Vec3d& a, const cv::Vec3d& b) {
  return (std::abs(a[0] - b[0]) + std::abs(a[1] - b[1]) + std::abs(a[2] - b[2])) / 3.0;
}

// mean absolute difference between columns x0 and x1 (or rows, when transposed first)
double column_diff(const cv::Mat& image, int x0, int x1) {
  double sum = 0.0;
  for (int y = 0; y < image.rows; ++y) sum += abs_diff(pixel(image, x0, y), pixel(image, x1, y));
  return sum / image.rows;
}

struct Seam {
  double wrap;      ///< last column against first
  double interior;  ///< mean over all neighbouring interior column pairs
};

Seam horizontal_seam(const cv::Mat& image) {
  double interior = 0.0;
  for (int x = 0; x + 1 < image.cols; ++x) interior += column_diff(image, x, x + 1);
  return {column_diff(image, image.cols - 1, 0), interior / (image.cols - 1)};
}

bool seamless(const Seam& seam) { return seam.wrap <= 2.0 * seam.interior + 1.0; }

double fraction(const cv::Mat& image, const std::function<bool(const cv::Vec3d&)>& test) {
  int count = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) count += test(pixel(image, x, y)) ? 1 : 0;
  return double(count) / (image.rows * image.cols);
}

cv::Vec3d mean_color(const cv::Mat& image) {
  const cv::Scalar m = cv::mean(image);
  return {m[0], m[1], m[2]};
}

bool near(const cv::Vec3d& p, const Eigen::Vector3d& c, double tolerance) {
  return abs_diff(p, cv::Vec3d(c[0] * 255, c[1] * 255, c[2] * 255)) <= tolerance;
}

bool same_bytes(const cv::Mat& a, const cv::Mat& b) {
  return a.size() == b.size() && a.type() == b.type() && cv::countNonZero(a.reshape(1) != b.reshape(1)) == 0;
}

}  // namespace

TEST_CASE("every pattern gives a deterministic size x size RGB image", "[render][textures]") {
  for (const auto& pattern : kPatterns) {
    CAPTURE(pattern);
    const auto spec = spec_for(pattern);
    for (int size : {1, 37, 64}) {
      const cv::Mat image = plga::make_texture_image(spec, size);
      REQUIRE(image.type() == CV_8UC3);
      REQUIRE(image.rows == size);
      REQUIRE(image.cols == size);
      CHECK(same_bytes(image, plga::make_texture_image(spec, size)));
    }
  }
}

TEST_CASE("the texture name seeds the pattern", "[render][textures]") {
  for (const auto& pattern : kPatterns) {
    if (pattern == "solid") continue;
    CAPTURE(pattern);
    const cv::Mat a = plga::make_texture_image(spec_for(pattern, "first"), 64);
    const cv::Mat b = plga::make_texture_image(spec_for(pattern, "second"), 64);
    CHECK_FALSE(same_bytes(a, b));
  }
}

TEST_CASE("textures wrap seamlessly at their edges", "[render][textures]") {
  for (const auto& pattern : kPatterns) {
    CAPTURE(pattern);
    for (int size : {64, 128}) {
      CAPTURE(size);
      const cv::Mat image = plga::make_texture_image(spec_for(pattern), size);
      const Seam across = horizontal_seam(image);
      const Seam down = horizontal_seam(image.t());
      CAPTURE(across.wrap, across.interior, down.wrap, down.interior);
      CHECK(seamless(across));
      CHECK(seamless(down));
    }
  }
}

TEST_CASE("the seam check catches an image that does not wrap", "[render][textures]") {
  cv::Mat ramp(64, 64, CV_8UC3);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) ramp.at<cv::Vec3b>(y, x) = cv::Vec3b(uchar(x * 4), uchar(100), uchar(y * 4));
  CHECK_FALSE(seamless(horizontal_seam(ramp)));
  CHECK_FALSE(seamless(horizontal_seam(ramp.t())));
}

TEST_CASE("solid is a uniform fill of the colour", "[render][textures]") {
  TextureSpec spec{"blue", "solid", {0.2, 0.5, 0.9}, {1.0, 0.0, 0.0}};
  const cv::Mat image = plga::make_texture_image(spec, 32);
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x) REQUIRE(image.at<cv::Vec3b>(y, x) == cv::Vec3b(51, 128, 230));
}

TEST_CASE("an unknown pattern is a user error naming it and the allowed ones", "[render][textures]") {
  TextureSpec spec{"oak_board", "woden", {0.7, 0.5, 0.3}, {0.4, 0.2, 0.1}};
  try {
    plga::make_texture_image(spec, 16);
    FAIL("no error for an unknown pattern");
  } catch (const plga::UserError& e) {
    const std::string message = e.what();
    CHECK_THAT(message, Catch::Contains("oak_board"));
    CHECK_THAT(message, Catch::Contains("\"woden\""));
    CHECK_THAT(message, Catch::Contains("wooden"));
    CHECK_THAT(message, Catch::Contains("metal"));
  }
  spec.pattern = "";
  CHECK_THROWS_AS(plga::make_texture_image(spec, 16), plga::UserError);
}

TEST_CASE("patterns look like what they are named", "[render][textures]") {
  const auto image_of = [](const std::string& pattern) { return plga::make_texture_image(spec_for(pattern), 128); };

  SECTION("tiger: bold near-black stripes on orange") {
    const cv::Mat image = image_of("tiger");
    const auto orange = spec_for("tiger").color;
    CHECK(fraction(image, [&](const cv::Vec3d& p) { return near(p, orange, 25.0); }) > 0.4);
    CHECK(fraction(image, [](const cv::Vec3d& p) { return p[0] < 40 && p[1] < 40 && p[2] < 40; }) > 0.15);
  }
  SECTION("tiles and brick: grout or mortar of color2 between faces of color") {
    for (const std::string pattern : {"tiles", "brick"}) {
      CAPTURE(pattern);
      const cv::Mat image = image_of(pattern);
      const auto spec = spec_for(pattern);
      const double grout = fraction(image, [&](const cv::Vec3d& p) { return near(p, spec.color2, 6.0); });
      CHECK(grout > 0.04);
      CHECK(grout < 0.3);
      CHECK(fraction(image, [&](const cv::Vec3d& p) { return near(p, spec.color, 25.0); }) > 0.5);
    }
  }
  SECTION("wooden: light wood with dark grain") {
    const cv::Mat image = image_of("wooden");
    const auto spec = spec_for("wooden");
    CHECK(fraction(image, [&](const cv::Vec3d& p) { return near(p, spec.color, 15.0); }) > 0.2);
    CHECK(fraction(image, [&](const cv::Vec3d& p) { return near(p, spec.color2, 20.0); }) > 0.05);
    // grain runs along u, so neighbours along a row differ less than along a column
    const Seam across = horizontal_seam(image), down = horizontal_seam(image.t());
    CHECK(across.interior < down.interior);
  }
  SECTION("rainbow: red, green and blue bands whatever the colour") {
    const cv::Mat image = image_of("rainbow");
    CHECK(fraction(image, [](const cv::Vec3d& p) { return p[0] > 180 && p[1] < 60 && p[2] < 60; }) > 0.08);
    CHECK(fraction(image, [](const cv::Vec3d& p) { return p[1] > 150 && p[0] < 80 && p[2] < 80; }) > 0.08);
    CHECK(fraction(image, [](const cv::Vec3d& p) { return p[2] > 180 && p[0] < 80 && p[1] < 120; }) > 0.08);
    auto other = spec_for("rainbow");
    other.color = {0.0, 0.0, 0.0};
    CHECK(same_bytes(image, plga::make_texture_image(other, 128)));
  }
  SECTION("granite: dark and light speckles") {
    const cv::Mat image = image_of("granite");
    CHECK(fraction(image, [](const cv::Vec3d& p) { return p[0] < 50; }) > 0.01);
    CHECK(fraction(image, [](const cv::Vec3d& p) { return p[0] > 190; }) > 0.01);
  }
  SECTION("metal: gray with horizontal brush marks") {
    const cv::Mat image = image_of("metal");
    const cv::Vec3d mean = mean_color(image);
    CHECK(std::abs(mean[0] - mean[2]) < 5.0);
    CHECK(std::abs(mean[0] - 153.0) < 20.0);
    const Seam across = horizontal_seam(image), down = horizontal_seam(image.t());
    CHECK(across.interior * 2.0 < down.interior);
  }
  SECTION("styrofoam, plastic and glass") {
    const cv::Vec3d foam = mean_color(image_of("styrofoam"));
    CHECK(foam[0] > 200);
    CHECK(foam[2] > 200);
    const cv::Mat plastic = image_of("plastic");
    CHECK(near(mean_color(plastic), spec_for("plastic").color, 15.0));
    CHECK(fraction(plastic, [&](const cv::Vec3d& p) { return near(p, spec_for("plastic").color, 30.0); }) > 0.8);
    const cv::Mat glass = image_of("glass");
    const cv::Vec3d tint = mean_color(glass);
    CHECK(tint[2] > tint[0] + 20);
    CHECK(fraction(glass, [](const cv::Vec3d& p) { return p[0] > 235 && p[1] > 235 && p[2] > 235; }) > 0.01);
  }
  SECTION("carpet: a weave mixing both colours") {
    const cv::Mat image = image_of("carpet");
    const auto spec = spec_for("carpet");
    const cv::Vec3d mean = mean_color(image);
    CHECK(mean[0] < spec.color[0] * 255);
    CHECK(mean[0] > spec.color2[0] * 255 * 0.8);
    CHECK(fraction(image, [&](const cv::Vec3d& p) { return near(p, spec.color2, 12.0); }) > 0.05);
  }
}
