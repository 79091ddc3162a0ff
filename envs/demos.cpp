#include "envs/demos.hpp"

#include "core/rng.hpp"
#include "envs/layout.hpp"

namespace plga::envs {

std::string scene_label(std::uint64_t seed, const std::string& what, int index) {
  return "seed " + std::to_string(seed) + ", " + what + " " + std::to_string(index);
}

std::vector<Scene> demo_scenes(const Scenario& scenario, std::uint64_t seed) {
  const Rng root = Rng(seed).fork("demos");
  std::vector<Scene> scenes;
  for (const auto& context : scenario.train)
    for (int i = 0; i < scenario.demos_per_context; ++i) {
      // the same features for demonstration i of every context, placed by the context's own stream
      Rng features = root.fork("features").fork(static_cast<std::uint64_t>(i));
      Rng rng = root.fork("places").fork(context.name).fork(static_cast<std::uint64_t>(i));
      const int index = static_cast<int>(scenes.size());
      scenes.push_back(sample_scene(scenario, context, features, rng, scene_label(seed, "train demonstration", index)));
    }
  return scenes;
}

namespace {
// state i from context (i + seed) mod n: equal shares, and an odd count favours no context over the seeds
std::vector<Scene> stratified(const Scenario& scenario, const std::vector<ContextSpec>& contexts, const Rng& root,
                              std::uint64_t seed, const std::string& what) {
  std::vector<Scene> scenes;
  for (int i = 0; i < scenario.test_states; ++i) {
    Rng rng = root.fork(static_cast<std::uint64_t>(i));
    const ContextSpec& context = contexts[(static_cast<std::size_t>(i) + seed) % contexts.size()];
    Rng features = rng.fork("features");
    scenes.push_back(sample_scene(scenario, context, features, rng, scene_label(seed, what, i)));
  }
  return scenes;
}
}  // namespace

std::vector<Scene> test_scenes(const Scenario& scenario, std::uint64_t seed) {
  return stratified(scenario, scenario.test, Rng(seed).fork("test").fork(scenario.name).fork(scenario.participant),
                    seed, "test state");
}

std::vector<Scene> training_like_scenes(const Scenario& scenario, std::uint64_t seed) {
  return stratified(scenario, scenario.train,
                    Rng(seed).fork("training-like").fork(scenario.name).fork(scenario.participant), seed,
                    "training-like state");
}

std::vector<Demo> make_demos(const Scenario& scenario, const Env& env, std::uint64_t seed) {
  std::vector<Demo> demos;
  int index = 0;
  for (Scene& scene : demo_scenes(scenario, seed)) {
    Demo d;
    d.index = index++;
    d.language = scenario.command;
    d.action = env.oracle(scene);
    Episode e = env.execute(scene, d.action);
    d.scene = std::move(scene);
    d.trajectory = std::move(e.trajectory);
    d.final_poses = std::move(e.final_poses);
    d.success = e.success;
    d.outcome = e.outcome;
    demos.push_back(std::move(d));
  }
  return demos;
}

}  // namespace plga::envs
