#pragma once
// PLGA's step before abstraction: find demonstration pairs whose behaviour differs although the
// language-only abstraction is the same (Delta), ask the language model which hidden preference explains
// one such pair, and measure how sure it is (entropy of its distribution, bits).
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "core/types.hpp"
#include "lm/ask.hpp"
#include "lm/prompts.hpp"

namespace plga::abstraction {

struct DeltaPair {
  int a = 0, b = 0;          ///< demonstration indices, a < b
  double distance = 0.0;     ///< action distance, m
  double unexplained = 0.0;  ///< action distance relative to where the language-relevant things lie, m
};

/// Every pair (a < b) of demonstrations more than `kappa` apart whose language-only abstractions are equal,
/// in (a, b) order. `abstractions[i]` belongs to `actions[i]`.
std::vector<DeltaPair> delta_pairs(const std::vector<Action>& actions, const std::vector<FeatureSet>& abstractions,
                                   double kappa);

/// Order Delta pairs by the part of their difference the language-relevant things do not explain: each
/// demonstration's waypoints taken relative to the centroid of the things its language-only abstraction
/// keeps (`anchors[i]`, none when it keeps nothing). With layouts that vary, two demonstrations of one
/// context differ because the things lie elsewhere; two that differ by the hidden preference (a detour
/// against a straight sweep, the near tomato against the far one) differ relative to them too. Stable:
/// equal pairs keep their (a, b) order.
void order_by_unexplained(std::vector<DeltaPair>& pairs, const std::vector<Action>& actions,
                          const std::vector<std::optional<PlanarPose>>& anchors);

struct Inference {
  lm::PreferenceQuery query;
  std::vector<std::pair<std::string, double>> hypotheses;  ///< as the model scored them (normalised)
  double entropy_bits = 0.0;
  std::string top;  ///< the most likely preference (the first of equals)
  double top_score = 0.0;
  bool normalised = false;  ///< the reply's scores did not sum to 1 and were rescaled
  std::string failure;      ///< "" when the model gave a readable distribution
  lm::AskRecord record;
};

/// The preference query on the phrases of two scenes (what they share and what each has alone).
Inference infer_preference(lm::LanguageModel& model, const lm::PromptTemplates& prompts, const std::string& command,
                           std::vector<std::string> scene1, std::vector<std::string> scene2);

/// Active PLGA asks the human exactly when the model is less sure than `epsilon` bits allow.
inline bool should_ask(double entropy_bits, double epsilon) { return entropy_bits > epsilon; }

nlohmann::json to_json(const DeltaPair& pair);
nlohmann::json to_json(const Inference& inference);

}  // namespace plga::abstraction
