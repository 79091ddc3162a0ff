#pragma once
// The `oracle` backend: an UPPER BOUND, not a language model. It reads the scenario's ground truth and
// answers the paper's two prompts perfectly: the hidden preference with certainty, and abstraction
// questions from `language_relevant` (command only, as LGA asks) or `relevant` (with a preference, as PLGA
// asks). Its model name says so wherever it is recorded.
#include <string>

#include "config/scenario.hpp"
#include "lm/language_model.hpp"

namespace plga::lm {

/// What the oracle reads: one scenario's ground truth (harness::ground_truth makes it from a scenario).
struct GroundTruth {
  std::string scenario;                ///< the scenario's name, part of the model name
  std::string preference;              ///< the hidden preference (a participant's own words)
  RelevantFeatures relevant;           ///< given the preference
  RelevantFeatures language_relevant;  ///< from the command alone
};

class OracleModel : public LanguageModel {
 public:
  explicit OracleModel(GroundTruth truth) : truth_(std::move(truth)) {}
  std::string backend() const override { return "oracle"; }
  std::string model() const override { return "ground-truth-upper-bound:" + truth_.scenario; }
  Outcome complete(const Request& request) override;

 private:
  GroundTruth truth_;
};

}  // namespace plga::lm
