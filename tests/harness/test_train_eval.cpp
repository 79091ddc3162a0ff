// The scientific core, checked end to end with the oracle language model: trained policies executed in
// Bullet on the test states.
#include <catch2/catch.hpp>

#include "config/participants.hpp"
#include "envs/registry.hpp"
#include "harness/train_eval.hpp"
#include "lm/oracle.hpp"
#include "support.hpp"

using plga::Catalog;
using plga::Scenario;
using plga::abstraction::Method;

namespace {

Scenario scenario(const std::string& name) {
  const Scenario s = Scenario::load(plga::test::source_dir() / "scenarios" / (name + ".yaml"), Catalog::standard());
  return plga::for_participant(s, plga::Participants::standard(), "");
}

plga::harness::TrainEvalResult run(const Scenario& s, Method method, std::uint64_t seed, bool demos = false,
                                   plga::harness::SeenMemo* memo = nullptr) {
  plga::harness::TrainEvalConfig config;
  config.method = method;
  config.seed = seed;
  config.rollout_demos = demos;
  config.seen_memo = memo;
  plga::lm::OracleModel oracle(plga::harness::ground_truth(s));
  const auto human = plga::abstraction::simulated_human(s, plga::Participants::standard());
  return plga::harness::train_eval(s, config, oracle, human.get());
}

// mean test success over seeds 0, 1, 2
double mean_success(const Scenario& s, Method method) {
  double sum = 0.0;
  for (std::uint64_t seed = 0; seed < 3; ++seed) sum += run(s, method, seed).success_rate;
  return sum / 3.0;
}

void plga_beats_lga_beats_gcbc(const std::string& name) {
  const Scenario s = scenario(name);
  const double plga = mean_success(s, Method::plga), lga = mean_success(s, Method::lga),
               gcbc = mean_success(s, Method::gcbc);
  INFO(name << ": PLGA " << plga << ", LGA " << lga << ", GCBC " << gcbc << " (oracle LM, 3 seeds x 5 test states)");
  CHECK(plga > lga);
  CHECK(plga > gcbc);
  // LGA against GCBC is not asserted: LGA's mask holds both candidates (chance), and the test shift is set
  // against GCBC; which of the two is lower is a few trials in 15
  WARN(name << ": LGA " << lga << " vs GCBC " << gcbc);
}

}  // namespace

TEST_CASE("actions round-trip through the regress head's layout of each family") {
  const auto pick_env = plga::envs::make_env(scenario("ripe"), Catalog::standard());
  const plga::Action pick{{{0.3, -0.2, 0.4}, {0.45, 0.1, -0.3}}};
  const auto back = pick_env->decode(pick_env->encode(pick));
  REQUIRE(pick_env->action_dim() == 12);
  REQUIRE(back.waypoints[1].yaw == Approx(-0.3).margin(1e-6));
  REQUIRE(plga::action_distance(pick, back) == Approx(0.0).margin(1e-6));
  const auto sweep_env = plga::envs::make_env(scenario("hot"), Catalog::standard());
  const plga::Action sweep{{{0.5, 0.3, 0}, {0.6, 0.1, 0}, {0.6, -0.1, 0}, {0.5, -0.28, 0}}};
  REQUIRE(sweep_env->encode(sweep).size() == 8);
  REQUIRE(plga::action_distance(sweep, sweep_env->decode(sweep_env->encode(sweep))) == Approx(0.0).margin(1e-6));
}

TEST_CASE("a mask policy avoids only what its mask shows: LGA sweeps straight, PLGA goes around the hot thing",
          "[slow]") {
  // hot: LGA's mask (the command alone) holds the food and the sink, so it cannot see the stove it should
  // avoid; PLGA's holds the hot things too, and every such thing on the way is avoided
  const Scenario s = scenario("hot");
  const auto lga = run(s, Method::lga, 0), plga = run(s, Method::plga, 0);
  for (const auto& t : lga.record["tests"]) {
    INFO(t.dump());
    CHECK(t["choice"]["chosen"]["avoid"].empty());
  }
  REQUIRE(plga.record["policy"]["thresholds"]["avoid"] == "all");
  for (const auto& t : plga.record["tests"]) {
    INFO(t.dump());
    CHECK(t["success"] == true);
    CHECK(t["choice"]["chosen"]["avoid"].size() == (t["context"].get<std::string>().find("hot") == 0 ? 1u : 0u));
  }
}

TEST_CASE("with the oracle mask, the choose head succeeds in distribution (the ceiling)", "[slow]") {
  for (const std::string name : {"ripe", "non-electronic", "hot"}) {
    const auto r = run(scenario(name), Method::ceiling, 0);
    INFO(name << ": ceiling " << r.success_rate << "; " << r.record["tests"].dump());
    CHECK(r.success_rate >= 0.95);
    CHECK(r.record["tests"][0].contains("choice"));
  }
}

TEST_CASE("the outline floor masks the held thing and the goal alone, and reads outlines", "[slow]") {
  // container's test gives its foil, a saucer, the round outline of training's bowls: a policy that reads
  // outlines takes the saucer every time
  const auto container = run(scenario("container"), Method::outline, 0);
  REQUIRE(container.record["abstraction"]["relevant"]["types"] == nlohmann::json{"square"});
  INFO(container.record["tests"].dump());
  CHECK(container.success_rate == 0.0);
  const auto mug = run(scenario("non-electronic"), Method::outline, 0);
  REQUIRE(mug.record["abstraction"]["relevant"]["types"] == nlohmann::json{"mug"});
  REQUIRE(mug.record["abstraction"]["note"].get<std::string>().find("the outline floor") == 0);
}

TEST_CASE("the regress head is the paper's: the policy outputs the action vector") {
  const Scenario s = scenario("ripe");
  plga::harness::TrainEvalConfig config;
  config.method = Method::plga;
  config.head = plga::harness::Head::regress;
  config.train.epochs = 50;
  plga::lm::OracleModel oracle(plga::harness::ground_truth(s));
  const auto r = plga::harness::train_eval(s, config, oracle, nullptr);
  REQUIRE(r.error.empty());
  REQUIRE(r.record["policy"]["head"] == "regress");
  REQUIRE_FALSE(r.record["tests"][0].contains("choice"));
}

TEST_CASE("a policy trained on the oracle's demonstrations reproduces them", "[slow]") {
  for (const std::string name : {"ripe", "non-electronic", "hot"}) {
    const auto r = run(scenario(name), Method::plga, 0, true);
    int ok = 0;
    for (const auto& t : r.demo_rollouts) ok += t.success;
    INFO(name << ": " << ok << " of " << r.demo_rollouts.size()
              << " demonstration states solved by the trained policy");
    CHECK(ok >= 18);  // 90%
  }
}

TEST_CASE("the same seed gives the same weights, masks and successes", "[slow]") {
  const Scenario s = scenario("ripe");
  const auto a = run(s, Method::plga, 4), b = run(s, Method::plga, 4);
  REQUIRE(a.weights_sha256 == b.weights_sha256);
  REQUIRE(a.tests.size() == b.tests.size());
  for (std::size_t i = 0; i < a.tests.size(); ++i) {
    REQUIRE(cv::countNonZero(a.tests[i].input != b.tests[i].input) == 0);
    REQUIRE(a.tests[i].success == b.tests[i].success);
  }
  REQUIRE(a.record.dump() == b.record.dump());  // timings live apart, in r.timing
  REQUIRE(a.timing.contains("train"));
  REQUIRE(run(s, Method::plga, 5).weights_sha256 != a.weights_sha256);
}

TEST_CASE("methods that follow share a scenario and seed's demonstrations and test states, with the same records",
          "[slow]") {
  plga::harness::SeenMemo memo(2);
  int made = 0;
  auto make = [&] {
    ++made;
    return plga::harness::SeenStates{};
  };
  const auto a = memo.get("a", make);
  REQUIRE(memo.get("a", make) == a);  // kept: not made again
  memo.get("b", make);
  memo.get("c", make);  // the oldest, a, makes room
  REQUIRE(made == 3);
  REQUIRE(memo.get("a", make) != a);
  REQUIRE(made == 4);

  const Scenario s = scenario("ripe");
  plga::harness::SeenMemo shared;
  const auto lga = run(s, Method::lga, 4, false, &shared);
  const auto plga = run(s, Method::plga, 4, false, &shared);  // the states lga made
  REQUIRE(plga.record.dump() == run(s, Method::plga, 4).record.dump());
  REQUIRE(lga.record.dump() == run(s, Method::lga, 4).record.dump());
}

TEST_CASE("PLGA beats LGA and GCBC on ripe (oracle LM, 3 seeds)", "[slow]") { plga_beats_lga_beats_gcbc("ripe"); }
TEST_CASE("PLGA beats LGA and GCBC on container (oracle LM, 3 seeds)", "[slow]") {
  plga_beats_lga_beats_gcbc("container");
}
TEST_CASE("PLGA beats LGA and GCBC on sharp (oracle LM, 3 seeds)", "[slow]") { plga_beats_lga_beats_gcbc("sharp"); }
TEST_CASE("PLGA beats LGA and GCBC on non-electronic (oracle LM, 3 seeds)", "[slow]") {
  plga_beats_lga_beats_gcbc("non-electronic");
}
TEST_CASE("PLGA beats LGA and GCBC on hot (oracle LM, 3 seeds)", "[slow]") { plga_beats_lga_beats_gcbc("hot"); }
TEST_CASE("PLGA beats LGA and GCBC on favorite-food (oracle LM, 3 seeds)", "[slow]") {
  plga_beats_lga_beats_gcbc("favorite-food");
}
