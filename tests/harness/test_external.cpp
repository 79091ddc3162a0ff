// External methods: answers files executed in Bullet and judged by the scenario's rule, every refusal with
// its message, a malformed answer failing its state only.
#include <catch2/catch.hpp>

#include "config/participants.hpp"
#include "core/error.hpp"
#include "envs/demos.hpp"
#include "envs/registry.hpp"
#include "harness/external.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::Equals;
using nlohmann::json;
using plga::Catalog;
using plga::Scenario;
namespace fs = std::filesystem;

namespace {

Scenario ripe() { return Scenario::load(plga::test::source_dir() / "scenarios" / "ripe.yaml", Catalog::standard()); }

// the choose head's answer {role: thing} for a choice
json answer_of(const plga::envs::Env& env, const plga::envs::Choice& c) {
  json out = json::object();
  const auto roles = env.choice_roles();
  for (std::size_t r = 0; r < roles.size(); ++r)
    out[roles[r].name] = roles[r].one ? json(c.chosen[r].front()) : json(c.chosen[r]);
  return out;
}

// an answers file of the oracle's choices on ripe's test states of `seed`, as plga_bench.evaluate writes it
json oracle_answers(const Scenario& s, std::uint64_t seed) {
  const auto env = plga::envs::make_env(s, Catalog::standard());
  json tests = json::array();
  for (const auto& scene : plga::envs::test_scenes(s, seed))
    tests.push_back(
        {{"context", scene.context}, {"answer", answer_of(*env, env->oracle_choice(scene))}, {"success", false}});
  return {{"method", "mine"}, {"scenario", s.name}, {"participant", ""},
          {"seed", seed},     {"split", "test"},    {"config_sha256", plga::harness::scenario_sha256(s)},
          {"tests", tests}};
}

fs::path write(const json& j) {
  return plga::test::write_file(plga::test::temp_dir("answers") / "answers.json", j.dump());
}

std::string refusal(const json& j, std::uint64_t seed = 0) {
  const Scenario s = ripe();
  try {
    plga::harness::read_answers(write(j), s, "mine", seed, plga::envs::test_scenes(s, seed).size());
  } catch (const plga::UserError& e) {
    return e.what();
  }
  return "(read)";
}

}  // namespace

TEST_CASE("an external method's answers are executed physically and judged by the rule, whatever the file claims") {
  const Scenario s = ripe();
  const json answers = oracle_answers(s, 0);  // every "success" in it is false
  const auto r = plga::harness::evaluate_external(s, "mine", 0, write(answers));
  REQUIRE(r.error.empty());
  REQUIRE(r.success_rate == 1.0);
  REQUIRE(r.record["head"] == "external");
  REQUIRE(r.record["tests"].size() == answers["tests"].size());
  REQUIRE(r.record["tests"][0]["choice"] == answers["tests"][0]["answer"]);
  REQUIRE(r.record["tests"][0]["outcome"] == "ok");
  REQUIRE(!r.tests.front().executed.effector.empty());  // the effector moved in Bullet
  // the same answers, the same record (the file's name aside)
  auto again = plga::harness::evaluate_external(s, "mine", 0, write(answers)).record;
  again["answers"]["file"] = r.record["answers"]["file"];
  REQUIRE(again.dump() == r.record.dump());
}

TEST_CASE("a missing or malformed answer fails its own state, saying why, and the others are judged") {
  const Scenario s = ripe();
  json answers = oracle_answers(s, 0);
  answers["tests"][0]["answer"] = nullptr;
  answers["tests"][0]["outcome"] = "error: policy raised ValueError: no ripe fruit";
  answers["tests"][1]["answer"] = {{"pick", 99}, {"onto", 0}};
  answers["tests"][2]["answer"] = {{"grab", 0}};
  answers["tests"][3]["answer"] = json::array({0.1, 0.2});
  const auto r = plga::harness::evaluate_external(s, "mine", 0, write(answers));
  REQUIRE(r.error.empty());
  const json& t = r.record["tests"];
  REQUIRE_THAT(t[0]["outcome"].get<std::string>(), Equals("error: policy raised ValueError: no ripe fruit"));
  REQUIRE_THAT(t[1]["outcome"].get<std::string>(),
               Contains("action: role 'pick': thing 99 is out of range; allowed: 0.."));
  REQUIRE_THAT(t[2]["outcome"].get<std::string>(),
               Contains("role 'grab' is not one of the pick family's; allowed: pick, onto"));
  REQUIRE_THAT(t[3]["outcome"].get<std::string>(),
               Contains("the regress head's vector must have 12 numbers for the pick family, got 2"));
  for (int i = 0; i < 4; ++i) REQUIRE(!t[i]["success"].get<bool>());
  const std::size_t n = t.size();
  REQUIRE(r.success_rate == Approx(double(n - 4) / double(n)));
}

TEST_CASE("an answers file for another item is refused, naming the file, the field and this item's value") {
  const Scenario s = ripe();
  const json good = oracle_answers(s, 0);
  REQUIRE(refusal(good) == "(read)");
  auto with = [&](const char* key, const json& value) {
    json j = good;
    j[key] = value;
    return refusal(j);
  };
  REQUIRE_THAT(with("method", "theirs"), Contains("field 'method' is 'theirs', but this item's is 'mine'"));
  REQUIRE_THAT(with("scenario", "stable"), Contains("field 'scenario' is 'stable', but this item's is 'ripe'"));
  REQUIRE_THAT(with("seed", 3), Contains("field 'seed' is 3, but this item's is 0"));
  REQUIRE_THAT(with("seed", -1), Contains("field 'seed' must be a non-negative integer"));
  REQUIRE_THAT(with("split", "train"), Contains("a run judges the test states"));
  REQUIRE_THAT(with("config_sha256", "0"), Contains("the answers are for other states"));
  REQUIRE_THAT(with("tests", json::array()), Contains("field 'tests' has 0 entries; this item has"));
  json j = good;
  j["tests"][0].erase("answer");
  REQUIRE_THAT(refusal(j), Contains("tests[0] must be an object with 'answer'"));
  j = good;
  j["tests"][0]["outcome"] = 7;
  REQUIRE_THAT(refusal(j), Contains("tests[0]: field 'outcome' must be a text"));
  j["tests"][0] = {{"answer", nullptr}, {"outcome", std::string(2000, 'x')}};  // a long reason is cut, not refused
  const auto cut = plga::harness::read_answers(write(j), s, "mine", 0, good["tests"].size());
  REQUIRE(cut.answers[0].why_none.size() == 1003);
  // a value of the file is never echoed whole (a long or deeply nested one would break the message)
  REQUIRE_THAT(with("method", std::string(500, 'm')),
               Contains("is 'mmmm") && Contains("...', but this item's is 'mine'"));
  json unsplit = good;
  unsplit.erase("split");
  const auto with_split = [&](const std::string& name, std::size_t depth) {
    const std::string nested = std::string(depth, '[') + std::string(depth, ']');  // as text: dump() recurses
    return plga::test::write_file(plga::test::temp_dir("answers") / name,
                                  "{\"split\": " + nested + ", " + unsplit.dump().substr(1));
  };
  REQUIRE_THROWS_WITH(plga::harness::read_answers(with_split("nested.json", 63), s, "mine", 0, good["tests"].size()),
                      Contains("field 'split' is a JSON array; a run judges the test states"));
  // deeper than any answer: refused before it is parsed, naming where the 65th level opens
  const fs::path deep = with_split("deep.json", 100000);
  REQUIRE_THROWS_WITH(plga::harness::read_answers(deep, s, "mine", 0, good["tests"].size()),
                      Equals(deep.string() + ":1:74: JSON nested deeper than 64 levels; allowed: at most 64"));
  // a deep answer, which the digest serialises and the record copies
  std::string text = good.dump();
  const std::string first = "\"answer\":";
  REQUIRE(text.find(first) != std::string::npos);
  text.insert(text.find(first) + first.size(), std::string(200000, '[') + std::string(200000, ']') + ",\"was\":");
  const fs::path answer = plga::test::write_file(plga::test::temp_dir("answers") / "deep-answer.json", text);
  REQUIRE_THROWS_WITH(plga::harness::read_answers(answer, s, "mine", 0, good["tests"].size()),
                      Contains(answer.string() + ":1:") && Contains(": JSON nested deeper than 64 levels"));
  REQUIRE_THAT(with("method", 5), Contains("field 'method' must be the method's name"));
  REQUIRE_THAT(refusal(json::array()), Contains("not a JSON object"));
  const fs::path torn = plga::test::write_file(plga::test::temp_dir("answers") / "torn.json", "{\"method\": \"mi");
  REQUIRE_THROWS_WITH(plga::harness::read_answers(torn, s, "mine", 0, 1),
                      Contains("torn.json: not valid JSON (at byte"));
  const fs::path nowhere = plga::test::temp_dir("answers") / "none.json";
  REQUIRE_THROWS_WITH(plga::harness::read_answers(nowhere, s, "mine", 0, 1),
                      Contains("none.json: no answers file for this item") && Contains("plga_bench.evaluate"));
  // and the item that meets such a file is a recorded failure, not a crash
  const auto r = plga::harness::evaluate_external(s, "mine", 0, nowhere);
  REQUIRE_THAT(r.record["error"].get<std::string>(), Contains("no answers file"));
  REQUIRE(r.record["answers"]["sha256"] == "missing");
}
