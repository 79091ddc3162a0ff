#include <catch2/catch.hpp>

#include <set>

#include "config/scenario.hpp"
#include "envs/demos.hpp"
#include "perception/captioner.hpp"
#include "perception/mask.hpp"
#include "render/renderer.hpp"
#include "support.hpp"

using plga::Catalog;
using plga::Scenario;

namespace {

struct Fixture {
  Scenario scenario = Scenario::load(plga::test::ripe_yaml(), Catalog::standard());
  plga::render::Renderer renderer{Catalog::standard(), scenario.settings.render, scenario.settings.workspace};
};

Fixture& fixture() {
  static Fixture f;
  return f;
}

}  // namespace

TEST_CASE("the captioner and the scene agree object for object") {
  auto& f = fixture();
  for (const auto& scene : plga::envs::demo_scenes(f.scenario, 11)) {
    const auto frame = f.renderer.render(scene);
    const auto caption = plga::perception::caption(frame.segmentation, scene, f.renderer.camera());
    REQUIRE(caption.objects.size() == scene.objects.size());
    for (std::size_t i = 0; i < scene.objects.size(); ++i) {
      const auto& o = scene.objects[i];
      const auto& c = caption.objects[i];
      REQUIRE(c.id == o.id);
      REQUIRE(c.type == o.type);
      REQUIRE(c.texture == o.texture);
      REQUIRE(c.pixels == cv::countNonZero(frame.segmentation == o.id));
      // symmetric bodies: the visible centroid is the footprint centre
      if (o.type == "tomato" || o.type == "square")
        REQUIRE((c.centroid_world - o.pose.position.head<2>()).norm() < 0.004);
    }
    REQUIRE(caption.features().size() == 4);
  }
}

TEST_CASE("a mask holds exactly the pixels of the relevant objects") {
  auto& f = fixture();
  const auto scene = plga::envs::demo_scenes(f.scenario, 5).front();
  const auto frame = f.renderer.render(scene);
  const plga::FeatureSet relevant = {{"tomato", "red"}, {"square", "blue"}};
  const auto mask = plga::perception::instantiate(frame.segmentation, scene, relevant);

  std::set<int> wanted;
  for (const auto& o : scene.objects)
    if ((o.type == "tomato" && o.texture == "red") || o.type == "square") wanted.insert(o.id);
  REQUIRE(wanted.size() == 2);
  for (int r = 0; r < frame.segmentation.rows; ++r)
    for (int c = 0; c < frame.segmentation.cols; ++c) {
      const bool in = wanted.count(frame.segmentation.at<unsigned char>(r, c)) > 0;
      REQUIRE(mask.full.at<unsigned char>(r, c) == (in ? 255 : 0));
    }

  REQUIRE(mask.small.rows == 36);
  REQUIRE(mask.small.cols == 72);
  const double full_share = cv::countNonZero(mask.full) / double(mask.full.total());
  const double small_share = cv::countNonZero(mask.small) / double(mask.small.total());
  // any coverage counts at the policy's size, so a thin object never vanishes: the small mask holds at least
  // the full one's share, and not much more
  REQUIRE(small_share >= full_share - 0.001);
  REQUIRE(small_share <= 2.0 * full_share + 0.01);

  const auto empty = plga::perception::instantiate(frame.segmentation, scene, {{"tomato", "purple"}});
  REQUIRE(cv::countNonZero(empty.full) == 0);
}
