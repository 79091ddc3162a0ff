#include <catch2/catch.hpp>

#include <set>

#include <opencv2/imgproc.hpp>

#include "config/catalog.hpp"
#include "render/renderer.hpp"

using plga::Catalog;
using plga::ObjectSpec;
using plga::Scene;
using plga::render::Renderer;

namespace {

ObjectSpec object(int id, const std::string& type, const std::string& texture, double x, double y, double yaw = 0) {
  ObjectSpec o;
  o.id = id;
  o.type = type;
  o.texture = texture;
  o.pose.position = {x, y, 0.0};
  o.pose.orientation = plga::quat_from_yaw(yaw);
  return o;
}

Renderer& renderer() {
  static Renderer r(Catalog::standard(), plga::RenderSettings{}, plga::Workspace{});
  return r;
}

cv::Scalar mean_colour(const plga::render::Frame& f, int id) { return cv::mean(f.rgb, f.segmentation == id); }

}  // namespace

TEST_CASE("frames have the VIMA top-down size and an llvmpipe renderer") {
  Scene scene;
  const auto f = renderer().render(scene);
  REQUIRE(f.rgb.rows == 128);
  REQUIRE(f.rgb.cols == 256);
  REQUIRE(f.rgb.type() == CV_8UC3);
  REQUIRE(f.segmentation.type() == CV_8UC1);
  REQUIRE(cv::countNonZero(f.segmentation) == 0);
  REQUIRE_THAT(renderer().gl_description(), Catch::Matchers::Contains("llvmpipe"));
}

TEST_CASE("segmentation ids are exact and objects appear where the camera says") {
  Scene scene;
  scene.objects = {object(1, "block", "red", 0.344, -0.266), object(2, "round", "blue", 0.625, 0.125),
                   object(3, "square", "green", 0.4375, -0.0625, 0.3)};
  const auto f = renderer().render(scene);
  std::set<int> ids;
  for (int r = 0; r < f.segmentation.rows; ++r)
    for (int c = 0; c < f.segmentation.cols; ++c) ids.insert(f.segmentation.at<unsigned char>(r, c));
  REQUIRE(ids == std::set<int>{0, 1, 2, 3});
  const double mpp = renderer().camera().metres_per_pixel();
  for (const auto& o : scene.objects) {
    cv::Moments m = cv::moments(f.segmentation == o.id, true);
    const Eigen::Vector2d centroid(m.m10 / m.m00 + 0.5, m.m01 / m.m00 + 0.5);
    const Eigen::Vector2d expected = renderer().camera().pixel_of(o.pose.position.x(), o.pose.position.y());
    INFO(o.type);
    REQUIRE((centroid - expected).norm() < 0.75);
    // a top-down orthographic view: the footprint area in pixels matches the catalog size
    const auto& extent = Catalog::standard().type(o.type).extent;
    if (o.type == "block") REQUIRE(m.m00 == Approx(extent.x() * extent.y() / (mpp * mpp)).epsilon(0.15));
  }
}

TEST_CASE("the textures the scenarios contrast are told apart at 128 x 256") {
  // pairs a person must tell apart: mean colours at least this far apart (0..255 RGB distance)
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"red", "dark red"},  {"red", "green"}, {"green", "dark green"}, {"red", "orange"},  {"wooden", "granite"},
      {"wooden", "carpet"}, {"red", "pink"},  {"blue", "cyan"},        {"glass", "metal"}, {"tiles", "styrofoam"},
      {"yellow", "olive"},  {"brick", "red"}, {"tiger", "orange"},     {"gray", "metal"}};
  for (const auto& [a, b] : pairs) {
    Scene scene;
    scene.objects = {object(1, "block", a, 0.4, 0.2), object(2, "block", b, 0.4, -0.2)};
    const auto f = renderer().render(scene);
    const cv::Scalar ca = mean_colour(f, 1), cb = mean_colour(f, 2);
    cv::Scalar sa, sb, ma, mb;
    cv::meanStdDev(f.rgb, ma, sa, f.segmentation == 1);
    cv::meanStdDev(f.rgb, mb, sb, f.segmentation == 2);
    const double mean_gap = cv::norm(ca - cb);
    const double texture_gap = std::abs(cv::norm(sa) - cv::norm(sb));
    INFO(a << " vs " << b << ": mean gap " << mean_gap << ", texture gap " << texture_gap);
    REQUIRE((mean_gap > 40.0 || texture_gap > 15.0));
  }
}

TEST_CASE("rendering is deterministic") {
  Scene scene;
  scene.objects = {object(1, "tomato", "red", 0.35, 0.12), object(2, "star", "tiger", 0.6, -0.2, 0.7),
                   object(3, "bowl", "wooden", 0.62, 0.12)};
  const auto a = renderer().render(scene);
  const auto b = renderer().render(scene);
  REQUIRE(cv::norm(a.rgb, b.rgb, cv::NORM_INF) == 0);
  REQUIRE(cv::norm(a.segmentation, b.segmentation, cv::NORM_INF) == 0);
}

TEST_CASE("a stacked object rests on its support's top, for the camera as for physics") {
  // a bowl in a sink, one on a drying rack, one on the table: the camera shows each bowl whole, and
  // resting_pose (which World::add_scene uses too) puts each on the top of what holds it
  Scene scene;
  scene.objects = {object(1, "sink", "cyan", 0.34, -0.27), object(2, "bowl", "yellow", 0.34, -0.27),
                   object(3, "drying rack", "metal", 0.34, 0.13), object(4, "bowl", "yellow", 0.34, 0.13),
                   object(5, "bowl", "yellow", 0.62, 0.0)};
  scene.objects[1].on = 1;
  scene.objects[3].on = 3;
  const Catalog& catalog = Catalog::standard();
  REQUIRE(plga::resting_pose(catalog, scene, 1).position.z() == Approx(0.01));  // the sink's floor
  REQUIRE(plga::resting_pose(catalog, scene, 3).position.z() == Approx(0.03));  // the rack's bars
  REQUIRE(plga::resting_pose(catalog, scene, 4).position.z() == 0.0);
  const auto f = renderer().render(scene);
  const int in_sink = cv::countNonZero(f.segmentation == 2), on_rack = cv::countNonZero(f.segmentation == 4),
            on_table = cv::countNonZero(f.segmentation == 5);
  INFO("bowl pixels: in the sink " << in_sink << ", on the rack " << on_rack << ", on the table " << on_table);
  // drawn at the table's height, the sink's floor hid the bowl's base (a ring, about half the pixels)
  CHECK(in_sink == Approx(on_table).epsilon(0.08));
  CHECK(on_rack == Approx(on_table).epsilon(0.08));
}
