#include <catch2/catch.hpp>

#include "config/catalog.hpp"
#include "core/error.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
using plga::Catalog;

namespace {
const Catalog& catalog() { return Catalog::standard(); }
}  // namespace

TEST_CASE("the catalog has every object type the paper uses") {
  // the 48 LGA types (facts.md), then the objects PLGA's scenarios add
  const std::vector<std::string> lga = {"L-shaped block", "tomato",   "peach",         "apple",
                                        "banana",         "pepper",   "drying rack",   "drying cloth",
                                        "dish towel",     "plate",    "mug",           "cup",
                                        "saucer",         "coaster",  "block",         "bowl",
                                        "container",      "cross",    "diamond",       "flower",
                                        "heart",          "hexagon",  "letter A",      "letter E",
                                        "letter G",       "letter M", "letter R",      "letter T",
                                        "letter V",       "pallet",   "pan",           "pentagon",
                                        "ring",           "round",    "shorter block", "small block",
                                        "star",           "triangle", "book",          "iPad",
                                        "phone",          "laptop",   "bin",           "stove",
                                        "sharp block",    "knife",    "rug",           "box"};
  REQUIRE(lga.size() == 48);
  const std::vector<std::string> plga = {"drying towel", "sink",      "food",          "dust",
                                         "floor",        "trash bin", "recycling bin", "square"};
  for (const auto* list : {&lga, &plga})
    for (const auto& name : *list) {
      INFO(name);
      REQUIRE(catalog().has_type(name));
    }
}

TEST_CASE("the catalog has every texture the paper uses, with dark variants") {
  const std::vector<std::string> textures = {"brick",  "tiles",   "wooden", "granite", "plastic", "styrofoam", "carpet",
                                             "tiger",  "rainbow", "blue",   "green",   "olive",   "orange",    "pink",
                                             "purple", "red",     "yellow", "cyan",    "glass",   "metal",     "gray"};
  for (const auto& name : textures) {
    INFO(name);
    REQUIRE(catalog().has_texture(name));
  }
  for (const std::string colour : {"red", "green", "blue", "olive", "orange", "pink", "purple", "yellow"}) {
    INFO(colour);
    const auto& base = catalog().texture(colour);
    const auto& dark = catalog().texture("dark " + colour);
    // VIMA-Bench: HSV value lowered by 0.3, hue kept
    REQUIRE(dark.color.maxCoeff() == Approx(base.color.maxCoeff() - 0.3).margin(1e-9));
    REQUIRE((dark.color / dark.color.maxCoeff() - base.color / base.color.maxCoeff()).norm() < 1e-9);
  }
}

TEST_CASE("every type has a sensible size and mass") {
  for (const auto& t : catalog().types()) {
    INFO(t.name);
    REQUIRE(!t.parts.empty());
    REQUIRE(t.mass >= 0.0);
    REQUIRE(t.extent.minCoeff() > 0.0);
    REQUIRE(t.extent.head<2>().maxCoeff() <= 0.25);                                 // fits between two slots
    for (const auto& p : t.parts) REQUIRE(p.offset.z() - p.size.z() / 2 >= -1e-9);  // nothing below the table
  }
  REQUIRE(catalog().type("sink").is_fixture());
  REQUIRE_FALSE(catalog().type("tomato").is_fixture());
  REQUIRE(catalog().type("ring").parts.size() == 12);  // an annulus of boxes
  REQUIRE(catalog().type("block").extent.isApprox(Eigen::Vector3d(0.05, 0.05, 0.05)));
}

TEST_CASE("unknown names are refused with the closest match and the allowed list") {
  REQUIRE_THROWS_WITH(catalog().texture("dark redd"), Contains("texture 'dark redd' is not in the catalog") &&
                                                          Contains("did you mean 'dark red'?") &&
                                                          Contains("allowed: red, green"));
  REQUIRE_THROWS_WITH(catalog().type("tomatoe"), Contains("did you mean 'tomato'?"));
}

TEST_CASE("catalog files are loaded strictly") {
  const auto dir = plga::test::temp_dir("catalog");
  auto load = [&](const std::string& text) {
    return Catalog::load(plga::test::write_file(dir / "catalog.yaml", text));
  };
  REQUIRE_THROWS_WITH(
      load("textures:\n  red: {color: [1, 0, 0]}\ntypes:\n  cube: {mass: 1, partz: []}\n"),
      Contains("catalog.yaml:4:19: field 'types.cube.partz': unknown key 'partz' (did you mean 'parts'?)"));
  REQUIRE_THROWS_WITH(load("textures:\n  red: {color: [1, 0]}\ntypes: {}\n"),
                      Contains("catalog.yaml:2:16: field 'textures.red.color': expected 3 numbers, got 2"));
  REQUIRE_THROWS_WITH(load("textures:\n  red: {color: [1, 0, 0], pattern: woody}\ntypes: {}\n"),
                      Contains("'woody' is not allowed") && Contains("wooden"));
  REQUIRE_THROWS_WITH(load("textures: {}\ntypes:\n  wedge: {mass: 1, parts: [{prism: {points: [[0, 0], [1, 0], [0.5, "
                           "-0.2], [0.5, 1]], height: 0.1}}]}\n"),
                      Contains("convex"));
  REQUIRE_THROWS_WITH(load("textures: {}\ntypes:\n  heavy: {mass: -1, parts: [{box: [0.1, 0.1, 0.1]}]}\n"),
                      Contains("field 'types.heavy.mass': mass must be in [0, 20] kg"));
}
