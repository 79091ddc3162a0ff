// Offline language model: answers per second once WordNet and GloVe are loaded (loading is timed apart).
#include <benchmark/benchmark.h>

#include "lm/offline.hpp"
#include "lm/prompts.hpp"

namespace {

plga::lm::OfflineModel& model() {
  static plga::lm::OfflineModel m;  // loads WordNet and GloVe once, outside the timed loops
  return m;
}

void BM_OfflineAbstractionAnswer(benchmark::State& state) {
  const auto& prompts = plga::lm::PromptTemplates::standard();
  std::vector<plga::lm::Request> requests;
  for (const char* candidate : {"tomato", "peach", "star", "laptop", "drying rack", "bowl"})
    for (bool with_preference : {false, true}) {
      plga::lm::AbstractionQuery q;
      q.rule = "bring me a tomato";
      if (with_preference) q.preference = "the user only wants ripe tomatoes";
      q.candidate = candidate;
      q.object_list = {"tomato", "peach", "star", "laptop", "drying rack", "bowl"};
      q.object_colors = {"red", "green", "blue", "dark red"};
      requests.push_back(prompts.abstraction_request(q));
      q.about_type = false;
      q.candidate = with_preference ? "green" : "dark red";
      requests.push_back(prompts.abstraction_request(q));
    }
  model();
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(model().complete(requests[i++ % requests.size()]));
  state.counters["answers/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OfflineAbstractionAnswer);

void BM_OfflinePreferenceAnswer(benchmark::State& state) {
  const auto request = plga::lm::PromptTemplates::standard().preference_request(
      {"bring me a tomato",
       {"blue square (middle centre)"},
       {"red tomato (near centre)", "green tomato (far right)", "yellow star (near right)"},
       {"red tomato (far right)", "green tomato (near centre)", "purple star (near left)"}});
  model();
  for (auto _ : state) benchmark::DoNotOptimize(model().complete(request));
  state.counters["answers/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OfflinePreferenceAnswer);

// the same question to a model that has seen nothing yet: every profile built from WordNet (a sweep item
// asks its questions once each, so this is the cost it pays)
void BM_OfflinePreferenceAnswerCold(benchmark::State& state) {
  const auto request = plga::lm::PromptTemplates::standard().preference_request(
      {"sweep the food into the sink",
       {"metal sink (middle right)"},
       {"metal knife (middle centre)", "pink letter G (far right)", "red pepper (near left)"},
       {"blue block (middle centre)", "purple triangle (near centre)", "red pepper (middle left)"}});
  model();
  for (auto _ : state) {
    plga::lm::OfflineModel fresh(plga::lm::WordNet::standard(), plga::lm::Embeddings::standard());
    benchmark::DoNotOptimize(fresh.complete(request));
  }
  state.counters["answers/s"] = benchmark::Counter(double(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_OfflinePreferenceAnswerCold)->Unit(benchmark::kMicrosecond);

void BM_OfflineLoadKnowledge(benchmark::State& state) {
  for (auto _ : state) {
    auto wn = plga::lm::WordNet::load("/usr/share/wordnet");
    auto e = plga::lm::Embeddings::load(plga::lm::Embeddings::standard_path());
    benchmark::DoNotOptimize(wn.size() + e.size());
  }
}
BENCHMARK(BM_OfflineLoadKnowledge)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
