// The depth bound on JSON from outside: the scanner that runs before any parse, the walk over a parsed
// value, and the messages of parse_json and read_json_file.
#include <catch2/catch.hpp>

#include <string>

#include "core/error.hpp"
#include "core/json.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using plga::json_too_deep_at;
constexpr auto npos = std::string::npos;

namespace {
// appends rather than operator+, which g++ 12 misreads under -Wrestrict
template <class... Parts>
std::string cat(const Parts&... parts) {
  std::string s;
  (s.append(parts), ...);
  return s;
}

std::string nested(std::size_t depth, char open = '[', char close = ']') {
  return cat(std::string(depth, open), std::string(depth, close));
}
}  // namespace

TEST_CASE("json depth: 64 levels are accepted, the bracket that opens the 65th is found") {
  CHECK(json_too_deep_at("") == npos);
  CHECK(json_too_deep_at("42") == npos);
  CHECK(json_too_deep_at(nested(64)) == npos);
  CHECK(json_too_deep_at(nested(65)) == 64);
  CHECK(json_too_deep_at(nested(200000)) == 64);
  // objects and arrays count alike, and siblings do not add up
  std::string mixed;
  for (int i = 0; i < 32; ++i) mixed += "{\"a\":[";
  for (int i = 0; i < 32; ++i) mixed += "]}";
  CHECK(json_too_deep_at(mixed) == npos);
  CHECK(json_too_deep_at(cat("[", mixed, "]")) == 1 + 6 * 31 + 5);  // the '[' of the 32nd {"a":[
  CHECK(json_too_deep_at(cat("[", nested(63), ",", nested(63), "]")) == npos);
  CHECK(json_too_deep_at(nested(3), 2) == 2);
}

TEST_CASE("json depth: brackets inside strings do not count, escapes included") {
  const std::string brackets = cat("\"", std::string(1000, '['), "\"");
  CHECK(json_too_deep_at(brackets) == npos);
  CHECK(json_too_deep_at(cat("{\"k\": ", brackets, "}")) == npos);
  // an escaped quote does not end the string; an escaped backslash before a quote does
  CHECK(json_too_deep_at(cat("[\"\\\"", std::string(100, '['), "\"]")) == npos);
  CHECK(json_too_deep_at(cat("[\"\\\\\"", std::string(100, '['))) == 5 + 63);
  // \u escapes hold no quote or bracket
  CHECK(json_too_deep_at(cat("[\"\\u005b\\u0022\",", nested(63), "]")) == npos);
  // closing brackets at level 0 do not lower the count below the parser's
  CHECK(json_too_deep_at(cat("]]]]", nested(65))) == 4 + 64);
}

TEST_CASE("json depth: a parsed value is walked without recursion") {
  nlohmann::json shallow = nlohmann::json::parse(nested(64));
  CHECK_FALSE(plga::json_deeper_than(shallow));
  CHECK(plga::json_deeper_than(nlohmann::json::parse(nested(65))));
  CHECK_FALSE(plga::json_deeper_than(nlohmann::json(3)));
  CHECK(plga::json_deeper_than(nlohmann::json::parse("{\"a\": {\"b\": []}}"), 2));
  CHECK_FALSE(plga::json_deeper_than(nlohmann::json::parse("{\"a\": {\"b\": 1}, \"c\": [1]}"), 2));
  // nlohmann parses and destroys without recursion: only dump, copy and == would overflow
  CHECK(plga::json_deeper_than(nlohmann::json::parse(nested(200000))));
}

TEST_CASE("json depth: parse_json and read_json_file name the input, its line and column") {
  REQUIRE_THROWS_WITH(plga::parse_json(cat("{\n  \"a\": ", nested(100000), "}"), "reply"),
                      Equals("reply:2:71: JSON nested deeper than 64 levels; allowed: at most 64"));
  CHECK(plga::parse_json("{\"a\": [1, 2]}", "reply") == nlohmann::json::parse("{\"a\": [1, 2]}"));
  CHECK(plga::parse_json("{\"a\": ", "reply").is_discarded());
  CHECK(plga::parse_json(nested(64), "reply").is_array());
  const auto dir = plga::test::temp_dir("json");
  const auto deep = plga::test::write_file(dir / "deep.json", nested(70, '{', '}'));
  REQUIRE_THROWS_WITH(
      plga::read_json_file(deep, "record"),
      Equals("record '" + deep.string() + "':1:65: JSON nested deeper than 64 levels; allowed: at most 64"));
  const auto torn = plga::test::write_file(dir / "torn.json", "{\"a\": [");
  REQUIRE_THROWS_WITH(plga::read_json_file(torn, "summary"), Equals(torn.string() + " is not valid JSON (summary)"));
  REQUIRE_THROWS_WITH(plga::read_json_file(dir / "none.json", "summary"), Contains("cannot be read"));
}
