#include <catch2/catch.hpp>

#include "core/rng.hpp"
#include "envs/demos.hpp"
#include "envs/pick.hpp"
#include "envs/registry.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
using plga::Catalog;
using plga::Scenario;

namespace {

const Scenario& ripe() {
  static const Scenario s = Scenario::load(plga::test::ripe_yaml(), Catalog::standard());
  return s;
}

std::uint64_t hash_of(const std::vector<plga::Demo>& demos) {
  std::string all;
  for (const auto& d : demos) all += plga::to_json(d).dump() + "\n";
  return plga::fnv1a64(all);
}

}  // namespace

TEST_CASE("the oracle succeeds on all 20 ripe demonstrations under the physical success rule") {
  const auto env = plga::envs::make_env(ripe(), Catalog::standard());
  const auto demos = plga::envs::make_demos(ripe(), *env, 0);
  REQUIRE(demos.size() == 20);
  int near = 0;
  for (const auto& d : demos) {
    INFO("demo " << d.index << ": " << d.outcome);
    REQUIRE(d.success);
    REQUIRE(d.outcome == "ok");
    const auto* target = d.scene.find_role("target");
    REQUIRE(target->texture == "red");
    near += target->slot <= 2;
  }
  REQUIRE(near == 10);  // ten per context
}

TEST_CASE("the oracle succeeds on the test states too, over several seeds") {
  const auto env = plga::envs::make_env(ripe(), Catalog::standard());
  for (std::uint64_t seed : {1, 2, 3}) {
    for (const auto& scene : plga::envs::test_scenes(ripe(), seed)) {
      const auto episode = env->execute(scene, env->oracle(scene));
      INFO("seed " << seed << ": " << episode.outcome);
      REQUIRE(episode.success);
      REQUIRE(scene.find_role("target")->texture == "dark red");
    }
  }
}

TEST_CASE("picking what the preference does not want fails, and says why") {
  const auto env = plga::envs::make_env(ripe(), Catalog::standard());
  const auto scene = plga::envs::demo_scenes(ripe(), 4).front();
  const auto* unripe = scene.find_role("other");
  const auto* goal = scene.find_role("goal");
  const plga::Action wrong{{{unripe->pose.position.x(), unripe->pose.position.y(), 0.0},
                            {goal->pose.position.x(), goal->pose.position.y(), 0.0}}};
  const auto episode = env->execute(scene, wrong);
  REQUIRE_FALSE(episode.success);
  REQUIRE_THAT(episode.outcome, Contains("the target ended") && Contains("m from the goal (allowed 0.100 m)"));

  const plga::Action nowhere{{{0.5, 0.45, 0.0}, {0.44, -0.06, 0.0}}};
  const auto missed = env->execute(scene, nowhere);
  REQUIRE_FALSE(missed.success);
  REQUIRE_THAT(missed.outcome, Contains("nothing graspable under the pick pose"));

  const auto malformed = env->execute(scene, plga::Action{{{0.5, 0.0, 0.0}}});
  REQUIRE_THAT(malformed.outcome, Contains("a pick action has 2 waypoints"));
}

TEST_CASE("the success rule refuses a second object on the goal") {
  auto scene = plga::envs::demo_scenes(ripe(), 0).front();
  std::vector<plga::Pose> poses;
  for (const auto& o : scene.objects) poses.push_back(o.pose);
  const auto goal = scene.find_role("goal")->pose;
  for (std::size_t i = 0; i < scene.objects.size(); ++i)
    if (scene.objects[i].role == "target" || scene.objects[i].role == "other") poses[i] = goal;
  const std::vector<double> zeros(scene.objects.size(), 0.0);
  std::vector<bool> fixtures(scene.objects.size(), false);
  std::string outcome;
  REQUIRE_FALSE(plga::envs::PickEnv::judge(scene, poses, zeros, zeros, fixtures, 0.004, 0.1, 0.04, outcome));
  REQUIRE(outcome == "another object (green tomato) is on the goal");
  // a fixture beside the goal (a sink, say) is not something the user put there
  for (std::size_t i = 0; i < scene.objects.size(); ++i) fixtures[i] = scene.objects[i].role == "other";
  REQUIRE(plga::envs::PickEnv::judge(scene, poses, zeros, zeros, fixtures, 0.004, 0.1, 0.04, outcome));
  REQUIRE(outcome == "ok");
}

TEST_CASE("demonstrations are reproducible from the seed") {
  const auto env = plga::envs::make_env(ripe(), Catalog::standard());
  REQUIRE(hash_of(plga::envs::make_demos(ripe(), *env, 7)) == hash_of(plga::envs::make_demos(ripe(), *env, 7)));
  REQUIRE(hash_of(plga::envs::make_demos(ripe(), *env, 7)) != hash_of(plga::envs::make_demos(ripe(), *env, 8)));
}

TEST_CASE("a pick scenario without a goal is refused with its location") {
  const auto dir = plga::test::temp_dir("pick");
  std::string text = plga::test::read_file(plga::test::ripe_yaml());
  const std::string goal = "      - {role: goal,       type: square, texture: blue,  slots: [5]}\n";
  text.erase(text.find(goal), goal.size());
  const Scenario s = Scenario::load(plga::test::write_file(dir / "nogoal.yaml", text), Catalog::standard());
  REQUIRE_THROWS_WITH(plga::envs::make_env(s, Catalog::standard()),
                      Contains("nogoal.yaml:18:5: pick context 'ripe near' needs exactly 1 object(s) with role goal "
                               "(has 0)"));
}
