// Golden determinism hashes (as Box2D's determinism test keeps): one Bullet world state and one work item's
// record, compared with the values committed in tests/golden/determinism.json for this CPU family. A change
// that moves either on purpose updates the file (the failure prints the new values); one that moves them by
// accident, a compiler flag, a library update or a reordered draw, is caught here rather than in a paper figure.
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "config/participants.hpp"
#include "core/hash.hpp"
#include "harness/train_eval.hpp"
#include "lm/oracle.hpp"
#include "sim/suction.hpp"
#include "sim/world.hpp"
#include "support.hpp"

namespace {

// the CPU family (the architecture and the widest vector unit) and the compiler (the suite's own
// floating-point code is compiled by it; the sanitizer build is clang's)
std::string cpu_family() {
  std::string family = plga::test::cpu_family();
#if defined(__clang__)
  family += "-clang";
#elif defined(__GNUC__)
  family += "-gcc";
#endif
  return family;
}

plga::Pose at(double x, double y, double yaw = 0.0) {
  plga::Pose p;
  p.position = {x, y, 0.0};
  p.orientation = plga::quat_from_yaw(yaw);
  return p;
}

// three bodies, one of them picked and placed onto another by the suction cup
std::string world_hash() {
  const plga::Catalog& catalog = plga::Catalog::standard();
  plga::sim::World world(catalog, plga::SimSettings{});
  world.add(catalog.type("tomato"), at(0.35, 0.12, 0.2));
  world.add(catalog.type("letter T"), at(0.62, -0.26, -0.4));
  world.add(catalog.type("square"), at(0.44, -0.06));
  plga::sim::Suction suction(world, 0.35, 0.12, 0.2);
  suction.pick_and_place({0.35, 0.12, 0.2}, {0.44, -0.06, 0.2});
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(world.state_hash()));
  return hex;
}

// PLGA on the frozen ripe scenario of tests/data, oracle LM, seed 0: demonstrations, rendering, masks,
// training and the test rollouts all feed the record
std::string record_sha256() {
  const plga::Scenario s = plga::for_participant(
      plga::Scenario::load(plga::test::ripe_yaml(), plga::Catalog::standard()), plga::Participants::standard(), "");
  plga::harness::TrainEvalConfig config;
  config.method = plga::abstraction::Method::plga;
  config.seed = 0;
  plga::lm::OracleModel oracle(plga::harness::ground_truth(s));
  const auto human = plga::abstraction::simulated_human(s, plga::Participants::standard());
  return plga::sha256_hex(plga::harness::train_eval(s, config, oracle, human.get()).record.dump());
}

}  // namespace

TEST_CASE("a world state and a record hash to the values committed for this CPU family") {
  const auto golden =
      nlohmann::json::parse(plga::test::read_file(plga::test::source_dir() / "tests" / "golden" / "determinism.json"));
  const std::string family = cpu_family();
  const nlohmann::json now = {{"world_state_hash", world_hash()}, {"ripe_plga_s0_record_sha256", record_sha256()}};
  if (!golden["families"].contains(family)) {
    WARN("no golden hashes for CPU family " << family
                                            << " in tests/golden/determinism.json; measured here: " << now.dump());
    return;
  }
  INFO("CPU family " << family << "; measured " << now.dump()
                     << " (update tests/golden/determinism.json only for a change meant to move them)");
  CHECK(now == golden["families"][family]);
}
