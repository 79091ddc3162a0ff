// Foundation throughput: Bullet steps, RGB + segmentation frames, pick-and-place primitives.
// Run: build/bench/perf/plga-perf (one core: the renderer uses LP_NUM_THREADS=0 unless set).
#include <benchmark/benchmark.h>

#include "config/scenario.hpp"
#include "envs/demos.hpp"
#include "envs/registry.hpp"
#include "perception/captioner.hpp"
#include "perception/mask.hpp"
#include "render/renderer.hpp"
#include "sim/world.hpp"

namespace {

using plga::Catalog;

const plga::Scenario& ripe() {
  static const plga::Scenario s =
      plga::Scenario::load(std::string(PLGA_SOURCE_DIR) + "/scenarios/ripe.yaml", Catalog::standard());
  return s;
}

// ten bodies of different shapes on a 2 x 5 grid over the table, all awake (none may sleep)
plga::Scene ten_objects() {
  const char* types[] = {"tomato", "block", "star", "bowl", "mug", "letter A", "ring", "container", "banana", "pan"};
  plga::Scene scene;
  for (int i = 0; i < 10; ++i) {
    plga::ObjectSpec o;
    o.id = i + 1;
    o.type = types[i];
    o.texture = i % 2 ? "wooden" : "red";
    o.pose.position = {0.36 + 0.26 * (i / 5), -0.4 + 0.2 * (i % 5), 0.0};
    o.pose.orientation = plga::quat_from_yaw(0.3 * i);
    scene.objects.push_back(o);
  }
  return scene;
}

void BM_BulletStep10Objects(benchmark::State& state) {
  plga::sim::World world(Catalog::standard(), ripe().settings.sim);
  world.add_scene(ten_objects());
  world.step(240);  // past the first contacts
  for (auto _ : state) world.step();
  state.SetItemsProcessed(state.iterations());
  state.counters["steps/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_BulletStep10Objects);

void render_frames(benchmark::State& state, const plga::Scene& scene) {
  plga::render::Renderer renderer(Catalog::standard(), ripe().settings.render, ripe().settings.workspace);
  for (auto _ : state) {
    auto frame = renderer.render(scene);
    benchmark::DoNotOptimize(frame.rgb.data);
  }
  state.counters["frames/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(renderer.gl_description());
}

void BM_RenderRgbSegRipe(benchmark::State& state) { render_frames(state, plga::envs::demo_scenes(ripe(), 0).front()); }
BENCHMARK(BM_RenderRgbSegRipe);

void BM_RenderRgbSeg10Objects(benchmark::State& state) { render_frames(state, ten_objects()); }
BENCHMARK(BM_RenderRgbSeg10Objects);

void BM_CaptionAndMask(benchmark::State& state) {
  plga::render::Renderer renderer(Catalog::standard(), ripe().settings.render, ripe().settings.workspace);
  const plga::Scene scene = plga::envs::demo_scenes(ripe(), 0).front();
  const auto frame = renderer.render(scene);
  for (auto _ : state) {
    auto caption = plga::perception::caption(frame.segmentation, scene, renderer.camera());
    auto mask = plga::perception::instantiate(frame.segmentation, scene, caption.features());
    benchmark::DoNotOptimize(mask.small.data);
  }
  state.counters["scenes/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_CaptionAndMask);

// one oracle pick-and-place on a fresh world, stepped until everything rests
void BM_PickAndPlacePrimitive(benchmark::State& state) {
  const auto env = plga::envs::make_env(ripe(), Catalog::standard());
  const auto scenes = plga::envs::demo_scenes(ripe(), 0);
  std::size_t i = 0;
  long steps = 0;
  for (auto _ : state) {
    const auto& scene = scenes[i++ % scenes.size()];
    auto episode = env->execute(scene, env->oracle(scene));
    steps += episode.trajectory.steps;
    benchmark::DoNotOptimize(episode.success);
  }
  state.counters["primitives/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["steps/primitive"] = double(steps) / double(state.iterations());
}
BENCHMARK(BM_PickAndPlacePrimitive)->Unit(benchmark::kMillisecond);

// what plga_bench's reset + step do from Python, in C++: observe a test state, ground the oracle's choice,
// execute it on a fresh world, observe the scene after (bench/perf/python_step.py times the Python side)
void BM_EpisodeObserveStepObserve(benchmark::State& state) {
  const auto env = plga::envs::make_env(ripe(), Catalog::standard());
  const auto scenes = plga::envs::test_scenes(ripe(), 0);
  plga::render::Renderer renderer(Catalog::standard(), ripe().settings.render, ripe().settings.workspace);
  auto observe = [&](const plga::Scene& scene) {
    const auto frame = renderer.render(scene);
    const auto caption = plga::perception::caption(frame.segmentation, scene, renderer.camera());
    benchmark::DoNotOptimize(plga::perception::phrases(caption, ripe().settings.workspace).size());
  };
  std::vector<plga::envs::Choice> choices;  // outside the timing, as python_step.py does
  for (const auto& scene : scenes) choices.push_back(env->oracle_choice(scene));
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t at = i++ % scenes.size();
    plga::Scene scene = scenes[at];
    observe(scene);
    const auto episode = env->execute(scene, env->ground(scene, choices[at]));
    for (std::size_t k = 0; k < scene.objects.size(); ++k) scene.objects[k].pose = episode.final_poses[k];
    observe(scene);
    benchmark::DoNotOptimize(episode.success);
  }
  state.counters["episodes/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_EpisodeObserveStepObserve)->Unit(benchmark::kMillisecond);

}  // namespace
