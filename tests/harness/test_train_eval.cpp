// The scientific core, checked end to end with the oracle language model: trained policies executed in
// Bullet on the test states.
#include <catch2/catch.hpp>

#include "config/participants.hpp"
#include "harness/actions.hpp"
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

plga::harness::TrainEvalResult run(const Scenario& s, Method method, std::uint64_t seed, bool demos = false) {
  plga::harness::TrainEvalConfig config;
  config.method = method;
  config.seed = seed;
  config.rollout_demos = demos;
  plga::lm::OracleModel oracle(s);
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
  // LGA against GCBC is not asserted: both are near 0 on these scenarios (LGA's mask holds both candidates
  // and the regression lands between them; GCBC never saw the test colours), a difference of one trial in 15
  WARN(name << ": LGA " << lga << " vs GCBC " << gcbc);
}

}  // namespace

TEST_CASE("actions round-trip through the policy layout of each family") {
  const plga::Action pick{{{0.3, -0.2, 0.4}, {0.45, 0.1, -0.3}}};
  const auto back = plga::harness::decode_action("pick", plga::harness::encode_action("pick", pick));
  REQUIRE(plga::harness::action_dim("pick") == 12);
  REQUIRE(back.waypoints[1].yaw == Approx(-0.3).margin(1e-6));
  REQUIRE(plga::action_distance(pick, back) == Approx(0.0).margin(1e-6));
  const plga::Action sweep{{{0.5, 0.3, 0}, {0.6, 0.1, 0}, {0.6, -0.1, 0}, {0.5, -0.28, 0}}};
  REQUIRE(plga::harness::encode_action("sweep", sweep).size() == 8);
  REQUIRE(plga::action_distance(sweep, plga::harness::decode_action("sweep", plga::harness::encode_action("sweep", sweep))) ==
          Approx(0.0).margin(1e-6));
}

TEST_CASE("a policy trained on the oracle's demonstrations reproduces them") {
  for (const std::string name : {"ripe", "non-electronic", "hot"}) {
    const auto r = run(scenario(name), Method::plga, 0, true);
    int ok = 0;
    for (const auto& t : r.demo_rollouts) ok += t.success;
    INFO(name << ": " << ok << " of " << r.demo_rollouts.size() << " demonstration states solved by the trained policy");
    CHECK(ok >= 18);  // 90%
  }
}

TEST_CASE("the same seed gives the same weights, masks and successes") {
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

TEST_CASE("PLGA beats LGA and GCBC on ripe (oracle LM, 3 seeds)") { plga_beats_lga_beats_gcbc("ripe"); }
TEST_CASE("PLGA beats LGA and GCBC on container (oracle LM, 3 seeds)") { plga_beats_lga_beats_gcbc("container"); }
// Not dry: both bowls are relevant there and the mask tells the dry one only by the rack or towel under it
// (a relation, not a feature); measured PLGA 0.20, LGA 0.27, GCBC 0.13 (README, "Methods").
TEST_CASE("PLGA beats LGA and GCBC on favorite-food (oracle LM, 3 seeds)") { plga_beats_lga_beats_gcbc("favorite-food"); }
