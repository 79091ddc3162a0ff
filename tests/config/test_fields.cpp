#include <catch2/catch.hpp>

#include "config/fields.hpp"
#include "core/error.hpp"

using Catch::Matchers::Contains;
using plga::Range;
using plga::YamlView;

namespace {

// a section of every field kind, listed once as the suite's sections are
struct Section {
  int count = 3;
  double speed = 0.5;
  double yaw = 0.0;  // rad
  std::optional<double> timeout;
  Eigen::Vector3d color{0.1, 0.2, 0.3};
  std::vector<Eigen::Vector2d> points{{0.0, 0.0}};
};
template <class V>
void visit(Section& s, V&& v) {
  v("count", s.count, {1, 10});
  v("speed", s.speed, {0.0, 2.0, "m/s", true});
  v("yaw_deg", plga::Degrees{s.yaw}, {0.0, 180.0, "degrees"});
  v("timeout", s.timeout, {0.0, 60.0, "s", true});
  v("color", s.color, {0.0, 1.0});
  v("points", s.points, {-1.0, 1.0});
}

Section load(const std::string& text) {
  Section s;
  plga::load_fields(s, YamlView::load_string(text, "t.yaml"));
  return s;
}

}  // namespace

TEST_CASE("a field list reads YAML strictly and writes the same keys back") {
  Section s = load("{count: 7, speed: 2, yaw_deg: 90, timeout: 5, color: [1, 0, 0.5], points: [[0.5, -0.5]]}");
  CHECK(s.count == 7);
  CHECK(s.speed == 2.0);
  CHECK(s.yaw == Approx(std::numbers::pi / 2));
  CHECK(s.timeout == 5.0);
  CHECK(s.color == Eigen::Vector3d(1, 0, 0.5));
  REQUIRE(s.points.size() == 1);
  CHECK(s.points[0] == Eigen::Vector2d(0.5, -0.5));
  const nlohmann::json saved = plga::save_fields(s);
  CHECK(saved == nlohmann::json::parse(
                     R"({"count": 7, "speed": 2.0, "yaw_deg": 90.0, "timeout": 5.0, "color": [1.0, 0.0, 0.5],
                         "points": [[0.5, -0.5]]})"));
  CHECK(saved["count"].is_number_integer());

  // absent fields keep their defaults; an unset optional is not written
  Section d = load("{}");
  CHECK(d.count == 3);
  CHECK_FALSE(plga::save_fields(d).contains("timeout"));
}

TEST_CASE("a field out of its range, of the wrong type or unknown is refused at its place") {
  CHECK_THROWS_WITH(load("{count: 11}"), Contains("t.yaml:1:9: field 'count': must be in 1..10, got 11"));
  CHECK_THROWS_WITH(load("{speed: 0}"), Contains("field 'speed': must be in (0, 2] m/s, got 0"));
  CHECK_THROWS_WITH(load("{yaw_deg: 181}"), Contains("field 'yaw_deg': must be in [0, 180] degrees, got 181"));
  CHECK_THROWS_WITH(load("{color: [0, 2, 0]}"), Contains("t.yaml:1:13: field 'color[1]': must be in [0, 1], got 2"));
  CHECK_THROWS_WITH(load("{points: []}"), Contains("field 'points': at least one location is needed"));
  CHECK_THROWS_WITH(load("{count: 2.5}"), Contains("field 'count': expected an integer, got '2.5'"));
  CHECK_THROWS_WITH(load("{cuont: 2}"), Contains("unknown key 'cuont' (did you mean 'count'?)"));
}

TEST_CASE("a flag's number is whole and in range, with the same message as a file's") {
  CHECK(Range{0, 256, "", false, "0: one per core"}.text(true) == "0..256 (0: one per core)");
  CHECK(Range{0.0, 1e6, "s", false, "0: no limit"}.text(false) == "[0, 1000000] s (0: no limit)");
  CHECK(Range{1e-5, 0.1}.text(false) == "[1e-05, 0.1]");
  const Range seconds{0.0, 3600.0, "s", true};
  CHECK(plga::parse_number("12.5", seconds, false, "--timeout") == 12.5);
  CHECK(plga::parse_number("100", Range{0, 100}, true, "--retries") == 100);
  CHECK_THROWS_WITH(plga::parse_number("1e9", seconds, false, "--timeout"),
                    "--timeout must be in (0, 3600] s, got '1e9'");
  for (const std::string bad : {"", " 5", "5s", "nan", "inf", "0x10", "2.0"})
    CHECK_THROWS_WITH(plga::parse_number(bad, Range{0, 100}, true, "--retries"),
                      "--retries must be in 0..100, got '" + bad + "'");
  CHECK_THROWS_AS(plga::parse_number("99999999999999999999999", Range{0, 100}, true, "--retries"), plga::UserError);
}
