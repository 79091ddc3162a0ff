#include "abstraction/preference.hpp"

#include <algorithm>

#include "lm/parsers.hpp"

namespace plga::abstraction {

std::vector<DeltaPair> delta_pairs(const std::vector<Action>& actions, const std::vector<FeatureSet>& abstractions,
                                   double kappa) {
  std::vector<DeltaPair> out;
  for (std::size_t a = 0; a < actions.size(); ++a)
    for (std::size_t b = a + 1; b < actions.size(); ++b) {
      const double d = action_distance(actions[a], actions[b]);
      if (d > kappa && abstractions[a] == abstractions[b]) out.push_back({static_cast<int>(a), static_cast<int>(b), d});
    }
  return out;
}

void order_by_unexplained(std::vector<DeltaPair>& pairs, const std::vector<Action>& actions,
                          const std::vector<std::optional<PlanarPose>>& anchors) {
  auto relative = [&](int i) {
    Action a = actions[static_cast<std::size_t>(i)];
    if (const auto& c = anchors[static_cast<std::size_t>(i)])
      for (auto& w : a.waypoints) w.x -= c->x, w.y -= c->y;
    return a;
  };
  for (auto& p : pairs) p.unexplained = action_distance(relative(p.a), relative(p.b));
  std::stable_sort(pairs.begin(), pairs.end(),
                   [](const DeltaPair& l, const DeltaPair& r) { return l.unexplained > r.unexplained; });
}

Inference infer_preference(lm::LanguageModel& model, const lm::PromptTemplates& prompts, const std::string& command,
                           std::vector<std::string> scene1, std::vector<std::string> scene2) {
  Inference out;
  out.query.rule = command;
  std::sort(scene1.begin(), scene1.end());
  std::sort(scene2.begin(), scene2.end());
  std::set_intersection(scene1.begin(), scene1.end(), scene2.begin(), scene2.end(),
                        std::back_inserter(out.query.intersection));
  std::set_difference(scene1.begin(), scene1.end(), scene2.begin(), scene2.end(),
                      std::back_inserter(out.query.scene1_only));
  std::set_difference(scene2.begin(), scene2.end(), scene1.begin(), scene1.end(),
                      std::back_inserter(out.query.scene2_only));
  const lm::Preferences reply = lm::ask_preferences(model, prompts.preference_request(out.query));
  out.record = reply.record;
  if (!reply.list || reply.list->items.empty()) {
    out.failure = reply.record.failure.empty() ? "no preference in the reply" : reply.record.failure;
    return out;
  }
  out.hypotheses = reply.list->items;
  out.normalised = reply.list->normalised;
  out.entropy_bits = lm::entropy_bits(reply.list->scores());
  std::size_t best = 0;  // the first of equal scores
  for (std::size_t i = 1; i < out.hypotheses.size(); ++i)
    if (out.hypotheses[i].second > out.hypotheses[best].second) best = i;
  out.top = out.hypotheses[best].first;
  out.top_score = out.hypotheses[best].second;
  return out;
}

nlohmann::json to_json(const DeltaPair& p) {
  return {{"a", p.a}, {"b", p.b}, {"distance", p.distance}, {"unexplained", p.unexplained}};
}

nlohmann::json to_json(const Inference& inf) {
  nlohmann::json hypotheses = nlohmann::json::array();
  for (const auto& [text, score] : inf.hypotheses) hypotheses.push_back({text, score});
  return {{"intersection", inf.query.intersection},
          {"scene1_only", inf.query.scene1_only},
          {"scene2_only", inf.query.scene2_only},
          {"hypotheses", hypotheses},
          {"entropy_bits", inf.entropy_bits},
          {"top", inf.top},
          {"top_score", inf.top_score},
          {"normalised", inf.normalised},
          {"failure", inf.failure},
          {"asks", inf.record.asks},
          {"cache_keys", inf.record.cache_keys},
          {"tokens", {{"prompt", inf.record.usage.prompt_tokens}, {"completion", inf.record.usage.completion_tokens}}}};
}

}  // namespace plga::abstraction
