#pragma once
// The `oracle` backend: an UPPER BOUND, not a language model. It reads the scenario's ground truth and
// answers the paper's two prompts perfectly: the hidden preference with certainty, and abstraction
// questions from `language_relevant` (command only, as LGA asks) or `relevant` (with a preference, as PLGA
// asks). Its model name says so wherever it is recorded.
#include "config/scenario.hpp"
#include "lm/language_model.hpp"

namespace plga::lm {

class OracleModel : public LanguageModel {
 public:
  explicit OracleModel(const Scenario& scenario) : scenario_(scenario) {}
  std::string backend() const override { return "oracle"; }
  std::string model() const override { return "ground-truth-upper-bound:" + scenario_.name; }
  Outcome complete(const Request& request) override;

 private:
  const Scenario& scenario_;
};

}  // namespace plga::lm
