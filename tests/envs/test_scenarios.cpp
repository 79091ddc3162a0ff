// The twelve scenarios are discriminative: the oracle always succeeds, acting on the command alone often
// fails, the demonstrations hold pairs Delta detection finds, and a seed reproduces everything.
#include <catch2/catch.hpp>

#include <set>

#include "abstraction/preference.hpp"
#include "abstraction/relevance.hpp"
#include "config/participants.hpp"
#include "envs/demos.hpp"
#include "support.hpp"

using plga::Catalog;
using plga::Scenario;

namespace {

Scenario scenario(const std::string& name, const std::string& participant = "") {
  const Scenario s = Scenario::load(plga::test::source_dir() / "scenarios" / (name + ".yaml"), Catalog::standard());
  return plga::for_participant(s, plga::Participants::standard(), participant);
}

void oracle_always_succeeds(const Scenario& s, std::uint64_t seeds) {
  const auto env = plga::envs::make_env(s, Catalog::standard());
  for (std::uint64_t seed = 0; seed < seeds; ++seed) {
    for (const auto& d : plga::envs::make_demos(s, *env, seed)) {
      INFO(s.name << " " << s.participant << " seed " << seed << " demo " << d.index << ": " << d.outcome);
      REQUIRE(d.success);
    }
    for (const auto& scene : plga::envs::test_scenes(s, seed)) {
      const auto episode = env->execute(scene, env->oracle(scene));
      INFO(s.name << " " << s.participant << " seed " << seed << " test state (" << scene.context
                  << "): " << episode.outcome);
      REQUIRE(episode.success);
    }
  }
}

// the share of test states (10 seeds x 5) that acting on the command alone solves
double language_only_success(const Scenario& s) {
  const auto env = plga::envs::make_env(s, Catalog::standard());
  int ok = 0, n = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed)
    for (const auto& scene : plga::envs::test_scenes(s, seed)) {
      ok += env->execute(scene, env->language_only(scene)).success;
      ++n;
    }
  return double(ok) / n;
}

// pairs of demonstrations more than kappa apart whose language-only abstractions (the ground truth) are equal
int delta_pairs(const Scenario& s) {
  const auto env = plga::envs::make_env(s, Catalog::standard());
  std::vector<plga::Action> actions;
  std::vector<plga::FeatureSet> abstractions;
  for (const auto& d : plga::envs::make_demos(s, *env, 0)) {
    plga::FeatureSet features;
    for (const auto& o : d.scene.objects) features.push_back({o.type, o.texture});
    actions.push_back(d.action);
    abstractions.push_back(plga::abstraction::keep(plga::normalized(features), s.language_relevant));
  }
  return static_cast<int>(plga::abstraction::delta_pairs(actions, abstractions, 0.2).size());
}

void discriminative(const std::string& name) {
  const Scenario s = scenario(name);
  oracle_always_succeeds(s, 10);
  const double blind = language_only_success(s);
  INFO(name << ": acting on the command alone succeeds on " << blind * 100 << "% of 50 test states");
  CHECK(blind <= 0.6);
  INFO(name << ": pairs Delta detection finds");
  CHECK(delta_pairs(s) > 0);
}

}  // namespace

TEST_CASE("scenario ripe is discriminative") { discriminative("ripe"); }
TEST_CASE("scenario container is discriminative") { discriminative("container"); }
TEST_CASE("scenario dry is discriminative") { discriminative("dry"); }
TEST_CASE("scenario non-electronic is discriminative") { discriminative("non-electronic"); }
TEST_CASE("scenario stable is discriminative") { discriminative("stable"); }
TEST_CASE("scenario content is discriminative") { discriminative("content"); }
TEST_CASE("scenario hot is discriminative") { discriminative("hot"); }
TEST_CASE("scenario sweepable is discriminative") { discriminative("sweepable"); }
TEST_CASE("scenario sharp is discriminative") { discriminative("sharp"); }
TEST_CASE("scenario favorite-food is discriminative (first participant)") { discriminative("favorite-food"); }
TEST_CASE("scenario preferred-dish is discriminative (first participant)") { discriminative("preferred-dish"); }
TEST_CASE("scenario object-to-avoid is discriminative (first participant)") { discriminative("object-to-avoid"); }

TEST_CASE("every participant's personalised scenarios can be played and need their preference") {
  for (const auto& p : plga::Participants::standard().all())
    for (const std::string name : {"favorite-food", "preferred-dish", "object-to-avoid"}) {
      const Scenario s = scenario(name, p.name);
      oracle_always_succeeds(s, 1);
      INFO(name << " for " << p.name);
      CHECK(delta_pairs(s) > 0);
    }
}

TEST_CASE("twelve participants, each with an answer and ticked features for the three personalised scenarios") {
  const auto& people = plga::Participants::standard().all();
  REQUIRE(people.size() == 12);
  std::set<std::string> answers;
  for (const auto& p : people) {
    REQUIRE(p.scenarios.size() == 3);
    for (const auto& [name, pref] : p.scenarios) answers.insert(pref.answer);
  }
  REQUIRE(answers.size() == 36);  // nobody answers like anybody else
}

TEST_CASE("a seed reproduces demonstrations byte for byte in every family") {
  for (const std::string name : {"hot", "non-electronic", "dry", "favorite-food"}) {
    const Scenario s = scenario(name);
    const auto env = plga::envs::make_env(s, Catalog::standard());
    auto dump = [&](std::uint64_t seed) {
      std::string all;
      for (const auto& d : plga::envs::make_demos(s, *env, seed)) all += plga::to_json(d).dump() + "\n";
      return all;
    };
    INFO(name);
    REQUIRE(dump(3) == dump(3));
    REQUIRE(dump(3) != dump(4));
  }
}

TEST_CASE("a family refuses roles it has no use for, and missing ones") {
  const auto dir = plga::test::temp_dir("roles");
  auto load = [&](const std::string& name, const std::string& find, const std::string& replace) {
    std::string text = plga::test::read_file(plga::test::source_dir() / "scenarios" / (name + ".yaml"));
    const auto at = text.find(find);
    REQUIRE(at != std::string::npos);
    text.replace(at, find.size(), replace);
    return Scenario::load(plga::test::write_file(dir / "bad.yaml", text), Catalog::standard());
  };
  REQUIRE_THROWS_WITH(plga::envs::make_env(load("ripe", "role: other,", "role: avoid,"), Catalog::standard()),
                      Catch::Matchers::Contains("role 'avoid' has no meaning in a pick scenario; allowed: target, goal, other, distractor"));
  REQUIRE_THROWS_WITH(plga::envs::make_env(load("stable", "{role: held,       type: pan,", "{role: other,       type: pan,"), Catalog::standard()),
                      Catch::Matchers::Contains("place context 'stable near' needs exactly 1 object(s) with role held (has 0)"));
  REQUIRE_THROWS_WITH(plga::envs::make_env(load("hot", "{role: target,     type: food,  texture: orange, slots: [1]}", "{role: target,     type: sink,  texture: orange, slots: [1]}"), Catalog::standard()),
                      Catch::Matchers::Contains("the target type 'sink' is a fixture (mass 0) and cannot be moved"));
}

TEST_CASE("an unknown participant and a participant for a generic scenario are refused") {
  const Scenario food = Scenario::load(plga::test::source_dir() / "scenarios" / "favorite-food.yaml", Catalog::standard());
  REQUIRE_THROWS_WITH(plga::for_participant(food, plga::Participants::standard(), "p13"),
                      Catch::Matchers::Contains("unknown participant 'p13'") && Catch::Matchers::Contains("allowed: p01, p02"));
  const Scenario ripe = Scenario::load(plga::test::ripe_yaml(), Catalog::standard());
  REQUIRE_THROWS_WITH(plga::for_participant(ripe, plga::Participants::standard(), "p01"),
                      Catch::Matchers::Contains("scenario 'ripe' is not personalised; it takes no participant"));
}
