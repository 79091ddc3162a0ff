// Policy training and inference throughput on one thread, at the paper's settings (20 demonstrations,
// batch 10, 750 epochs = 15,000 samples per model). Its own executable, plga-perf-policy, so that the
// foundation benchmarks build without libtorch. scripts/bench_policy.sh runs it beside the PyTorch peer.
#include <benchmark/benchmark.h>

#include "core/rng.hpp"
#include "policy/policy.hpp"

namespace {

using plga::policy::Dataset;
using plga::policy::Policy;

// the peer's synthetic set: 2-4 rectangles of ones per mask, or uniform RGB; Gaussian text; targets in [-1, 1)
Dataset synthetic(int channels, int text_dim) {
  plga::Rng rng(0);
  Dataset d;
  d.channels = channels;
  d.text_dim = text_dim;
  for (int i = 0; i < 20; ++i) {
    std::vector<float> image(std::size_t(channels) * 36 * 72, 0.0f), action(12), text(text_dim);
    if (channels == 1) {
      for (int r = 0, n = 2 + int(rng.index(3)); r < n; ++r) {
        const int y0 = int(rng.index(32)), x0 = int(rng.index(68)), h = 3 + int(rng.index(9)),
                  w = 3 + int(rng.index(17));
        for (int y = y0; y < std::min(36, y0 + h); ++y)
          for (int x = x0; x < std::min(72, x0 + w); ++x) image[std::size_t(y) * 72 + x] = 1.0f;
      }
    } else {
      for (auto& v : image) v = float(rng.uniform());
    }
    for (auto& v : text) v = float(rng.uniform(-1, 1));
    for (auto& v : action) v = float(rng.uniform(-1, 1));
    d.add(image, action, text);
  }
  return d;
}

void train(benchmark::State& state, int channels, int text_dim) {
  const auto data = synthetic(channels, text_dim);
  std::int64_t samples = 0;
  double loss = 0;
  std::uint64_t seed = 0;
  for (auto _ : state) {
    plga::policy::TrainReport report;
    benchmark::DoNotOptimize(Policy::train(data, {}, seed++, &report));
    samples += report.samples;
    loss = report.final_loss;
  }
  state.counters["samples/s"] = benchmark::Counter(double(samples), benchmark::Counter::kIsRate);
  state.counters["final_loss"] = loss;
}

void BM_TrainMask(benchmark::State& state) { train(state, 1, 0); }
BENCHMARK(BM_TrainMask)->Unit(benchmark::kSecond)->UseRealTime()->MinTime(3.0);
void BM_TrainGcbc100(benchmark::State& state) { train(state, 3, 100); }
BENCHMARK(BM_TrainGcbc100)->Unit(benchmark::kSecond)->UseRealTime()->MinTime(3.0);
void BM_TrainGcbc384(benchmark::State& state) { train(state, 3, 384); }
BENCHMARK(BM_TrainGcbc384)->Unit(benchmark::kSecond)->UseRealTime()->MinTime(3.0);

void act(benchmark::State& state, int channels, int text_dim) {
  const auto data = synthetic(channels, text_dim);
  plga::policy::TrainSettings settings;
  settings.epochs = 5;
  const auto policy = Policy::train(data, settings, 0);
  const std::size_t image = std::size_t(channels) * 36 * 72;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t j = i++ % 20;
    benchmark::DoNotOptimize(policy.act({data.images.data() + j * image, image},
                                        {data.text.data() + j * std::size_t(text_dim), std::size_t(text_dim)}));
  }
  state.counters["forwards/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}

void BM_ActMask(benchmark::State& state) { act(state, 1, 0); }
BENCHMARK(BM_ActMask)->Unit(benchmark::kMicrosecond);
void BM_ActGcbc384(benchmark::State& state) { act(state, 3, 384); }
BENCHMARK(BM_ActGcbc384)->Unit(benchmark::kMicrosecond);

}  // namespace
