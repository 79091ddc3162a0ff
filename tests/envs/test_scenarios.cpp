// The twelve scenarios are discriminative: the oracle always succeeds, acting on the command alone often
// fails, the demonstrations hold pairs Delta detection finds, and a seed reproduces everything.
#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <set>

#include "abstraction/preference.hpp"
#include "abstraction/relevance.hpp"
#include "config/participants.hpp"
#include "envs/demos.hpp"
#include "envs/registry.hpp"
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

// the share of test states (10 seeds x 5) that each policy ignoring the preference solves
std::map<std::string, double> constant_success(const Scenario& s) {
  const auto env = plga::envs::make_env(s, Catalog::standard());
  std::map<std::string, int> ok;
  int n = 0;
  for (std::uint64_t seed = 0; seed < 10; ++seed)
    for (const auto& scene : plga::envs::test_scenes(s, seed)) {
      for (const auto& c : env->constants(scene)) ok[c.name] += env->execute(scene, c.action).success;
      ++n;
    }
  std::map<std::string, double> out;
  for (const auto& [name, k] : ok) out[name] = double(k) / n;
  return out;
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
  // a scenario a constant policy solves more often than chance does not measure the preference
  for (const auto& [constant, rate] : constant_success(s)) {
    INFO(name << ": the constant policy '" << constant << "' succeeds on " << rate * 100 << "% of 50 test states");
    CHECK(rate <= 0.55);
  }
  INFO(name << ": pairs Delta detection finds");
  CHECK(delta_pairs(s) > 0);
}

}  // namespace

TEST_CASE("scenario ripe is discriminative", "[slow]") { discriminative("ripe"); }
TEST_CASE("scenario container is discriminative", "[slow]") { discriminative("container"); }
TEST_CASE("scenario dry is discriminative", "[slow]") { discriminative("dry"); }
TEST_CASE("scenario non-electronic is discriminative", "[slow]") { discriminative("non-electronic"); }
TEST_CASE("scenario stable is discriminative", "[slow]") { discriminative("stable"); }
TEST_CASE("scenario content is discriminative", "[slow]") { discriminative("content"); }
TEST_CASE("scenario hot is discriminative", "[slow]") { discriminative("hot"); }
TEST_CASE("scenario sweepable is discriminative", "[slow]") { discriminative("sweepable"); }
TEST_CASE("scenario sharp is discriminative", "[slow]") { discriminative("sharp"); }
TEST_CASE("scenario favorite-food is discriminative (first participant)", "[slow]") { discriminative("favorite-food"); }
TEST_CASE("scenario preferred-dish is discriminative (first participant)", "[slow]") {
  discriminative("preferred-dish");
}
TEST_CASE("scenario object-to-avoid is discriminative (first participant)", "[slow]") {
  discriminative("object-to-avoid");
}
// held out: written before any tuning and never tuned on (docs/scenarios.md)
TEST_CASE("held-out scenario unbreakable is discriminative", "[slow]") { discriminative("unbreakable"); }
TEST_CASE("held-out scenario fragile is discriminative", "[slow]") { discriminative("fragile"); }

TEST_CASE("test states are stratified over the test contexts and keyed by scenario") {
  const Scenario ripe = scenario("ripe"), container = scenario("container");
  std::map<std::string, int> share;
  for (std::uint64_t seed = 0; seed < 4; ++seed)
    for (const auto& scene : plga::envs::test_scenes(ripe, seed)) ++share[scene.context];
  REQUIRE(share.size() == 2);
  REQUIRE(share.begin()->second == 10);  // 20 states, 10 per context
  // another scenario with the same slots draws other layouts
  const auto a = plga::envs::test_scenes(ripe, 0), b = plga::envs::test_scenes(container, 0);
  int same = 0;
  for (std::size_t i = 0; i < a.size(); ++i)
    same += a[i].objects[0].slot == b[i].objects[0].slot && a[i].objects[1].slot == b[i].objects[1].slot;
  REQUIRE(same < static_cast<int>(a.size()));
}

TEST_CASE("sweep scenes must be read: positions vary, the detour side follows the scene, a needless detour fails") {
  const Scenario hot = scenario("hot");
  const auto env = plga::envs::make_env(hot, Catalog::standard());
  std::set<long> food_x;
  int left = 0, right = 0;
  for (const auto& d : plga::envs::make_demos(hot, *env, 0)) {
    food_x.insert(std::lround(d.scene.objects[0].pose.position.x() * 100));
    if (d.action.waypoints.size() == 4 && d.scene.context == "hot stove in the way")
      (d.action.waypoints[1].x > d.action.waypoints[0].x ? left : right) += 1;
  }
  INFO("food x positions (cm) seen: " << food_x.size() << "; detours away from the robot " << left << ", towards it "
                                      << right);
  CHECK(food_x.size() >= 8);
  CHECK(left > 0);
  CHECK(right > 0);
  for (const auto& scene : plga::envs::test_scenes(hot, 0)) {
    const auto constants = env->constants(scene);  // straight, detour
    const bool avoided_on_way = scene.context == "hot pan in the way";
    const auto straight = env->execute(scene, constants[0].action), detour = env->execute(scene, constants[1].action);
    INFO(scene.context << ": straight " << straight.outcome << "; detour " << detour.outcome);
    CHECK(straight.success != avoided_on_way);
    CHECK(detour.success == avoided_on_way);
    if (!avoided_on_way) CHECK_THAT(detour.outcome, Catch::Matchers::Contains("a needless detour"));
  }
}

TEST_CASE("the choose head grounds a choice in the oracle's routine") {
  const Scenario ripe = scenario("ripe");
  const auto env = plga::envs::make_env(ripe, Catalog::standard());
  const auto scene = plga::envs::test_scenes(ripe, 0).front();
  const auto things = plga::envs::things(scene);
  REQUIRE(things.size() == scene.objects.size());
  const plga::envs::Choice right = env->oracle_choice(scene);
  REQUIRE(env->execute(scene, env->ground(scene, right)).success);
  plga::envs::Choice wrong = right;
  for (int k = 0; k < static_cast<int>(things.size()); ++k)
    if (scene.objects[static_cast<std::size_t>(things[static_cast<std::size_t>(k)].front())].role == "other")
      wrong.chosen[0] = {k};
  const auto e = env->execute(scene, env->ground(scene, wrong));
  REQUIRE_FALSE(e.success);
  REQUIRE_THAT(e.outcome, Catch::Matchers::Contains("from the goal"));
  // a cluster of dust is one thing
  const Scenario dust = scenario("sweepable");
  const auto dusty = plga::envs::test_scenes(dust, 0).front();
  REQUIRE(plga::envs::things(dusty).size() == dusty.objects.size() - 2);
}

TEST_CASE("the family registry refuses unknown families and rules a family has no use for") {
  const auto dir = plga::test::temp_dir("families");
  std::string text = plga::test::read_file(plga::test::source_dir() / "scenarios" / "ripe.yaml");
  auto with = [&](const std::string& find, const std::string& replace) {
    std::string t = text;
    t.replace(t.find(find), find.size(), replace);
    return Scenario::load(plga::test::write_file(dir / "bad.yaml", t), Catalog::standard());
  };
  REQUIRE_THROWS_WITH(plga::envs::make_env(with("family: pick", "family: pik"), Catalog::standard()),
                      Catch::Matchers::Contains("bad.yaml:11:9: field 'family': family 'pik' is not known (did you "
                                                "mean 'pick'?); allowed: pick, place, sweep"));
  REQUIRE_THROWS_WITH(
      plga::envs::make_env(with("success: {radius: 0.10}", "success: {radius: 0.10, path_ratio: 1.5}"),
                           Catalog::standard()),
      Catch::Matchers::Contains("field 'success.path_ratio' is no rule of the pick family; it reads radius"));
}

TEST_CASE("every participant's personalised scenarios can be played and need their preference", "[slow]") {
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
                      Catch::Matchers::Contains(
                          "role 'avoid' has no meaning in a pick scenario; allowed: target, goal, other, distractor"));
  REQUIRE_THROWS_WITH(
      plga::envs::make_env(load("stable", "{role: held,       type: pan,", "{role: other,       type: pan,"),
                           Catalog::standard()),
      Catch::Matchers::Contains("place context 'stable near' needs exactly 1 object(s) with role held (has 0)"));
  REQUIRE_THROWS_WITH(plga::envs::make_env(load("hot", "{role: target,     type: food,  texture: orange, area:",
                                                "{role: target,     type: sink,  texture: orange, area:"),
                                           Catalog::standard()),
                      Catch::Matchers::Contains("the target type 'sink' is a fixture (mass 0) and cannot be moved"));
}

TEST_CASE("an unknown participant and a participant for a generic scenario are refused") {
  const Scenario food =
      Scenario::load(plga::test::source_dir() / "scenarios" / "favorite-food.yaml", Catalog::standard());
  REQUIRE_THROWS_WITH(
      plga::for_participant(food, plga::Participants::standard(), "p13"),
      Catch::Matchers::Contains("unknown participant 'p13'") && Catch::Matchers::Contains("allowed: p01, p02"));
  const Scenario ripe = Scenario::load(plga::test::ripe_yaml(), Catalog::standard());
  REQUIRE_THROWS_WITH(plga::for_participant(ripe, plga::Participants::standard(), "p01"),
                      Catch::Matchers::Contains("scenario 'ripe' is not personalised; it takes no participant"));
}

TEST_CASE("a personalised test draws from the test pool: what the participant's words cover, unseen in training") {
  // p01 avoids sharp things: training shows knives, the test a sharp block, never the other way round
  const Scenario s = scenario("object-to-avoid", "p01");
  auto drawn = [](const std::vector<plga::ContextSpec>& contexts, plga::PersonalDraw draw) {
    std::set<std::string> out;
    for (const auto& c : contexts)
      for (const auto& rule : c.objects)
        if (rule.personal == draw)
          for (const auto& f : rule.pairs) out.insert(f.texture + " " + f.type);
    return out;
  };
  const auto theirs = plga::PersonalDraw::their_choice, others = plga::PersonalDraw::not_their_choice;
  REQUIRE(drawn(s.train, theirs) == std::set<std::string>{"metal knife"});
  for (const auto& scene : plga::envs::test_scenes(s, 0))
    for (const auto& o : scene.objects) CHECK(o.type != "knife");
  // swap_textures: the sharp block in colours training gave only harmless things, never the knife's metal,
  // and the harmless things in the knife's metal wherever the test pool has them (not the dish towel)
  REQUIRE(drawn(s.test, theirs) == std::set<std::string>{"blue sharp block", "gray sharp block", "red sharp block"});
  REQUIRE(drawn(s.test, others) == std::set<std::string>{"metal iPad", "metal laptop", "metal pan", "metal spoon"});
  // one who avoids anything red: red is what they choose in training and in the test, so nothing is swapped
  const Scenario red = scenario("object-to-avoid", "p07");
  for (const auto& f : drawn(red.test, theirs)) CHECK(f.rfind("red ", 0) == 0);
  REQUIRE(drawn(red.test, theirs).size() == 6);
  // favourite food, two favourites: training's apples and peaches are red, green, yellow and pink, its
  // tomatoes orange and dark red, so the test turns the colours round for both favourites at once
  const Scenario two = scenario("favorite-food", "p06");
  REQUIRE(drawn(two.test, theirs) ==
          std::set<std::string>{"dark red apple", "orange apple", "dark red peach", "orange peach"});
  REQUIRE(drawn(two.test, others) ==
          std::set<std::string>{"red tomato", "green tomato", "yellow tomato", "pink tomato"});

  // a pool is a list of groups; a participant whose choice the test pool cannot satisfy is refused
  const auto dir = plga::test::temp_dir("test-pool");
  std::string text = plga::test::read_file(plga::test::source_dir() / "scenarios" / "object-to-avoid.yaml");
  const std::string from = "  - {types: [sharp block], textures: [blue, red, gray, metal]}";
  REQUIRE(text.find(from) != std::string::npos);
  text.replace(text.find(from), from.size(), "  - {types: [pan], textures: [metal]}");
  const Scenario without = Scenario::load(plga::test::write_file(dir / "no-sharp.yaml", text), Catalog::standard());
  REQUIRE_THROWS_WITH(plga::for_participant(without, plga::Participants::standard(), "p01"),
                      Catch::Matchers::Contains("p01.yaml") &&
                          Catch::Matchers::Contains("participant 'p01': nothing in the test_pool") &&
                          Catch::Matchers::Contains("matches their choice (a their-choice object in context") &&
                          Catch::Matchers::Contains("their choice must match some of the pool and not all of it"));
  const std::string group = "test_pool:\n";
  REQUIRE(text.find(group) != std::string::npos);
  text.replace(text.find(group), group.size(), "test_pool:\n  - {types: [sharp block], textures: all}\n");
  REQUIRE_THROWS_WITH(Scenario::load(plga::test::write_file(dir / "all.yaml", text), Catalog::standard()),
                      Catch::Matchers::Contains("field 'test_pool[0].textures'") &&
                          Catch::Matchers::Contains("a pool lists its textures"));
}
