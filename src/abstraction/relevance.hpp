#pragma once
// LGA's abstraction step: one yes/no question to the language model per candidate object type and per
// candidate texture ("may the target have this type, given the command [and the preference]?"). The
// relevant features are the types answered yes x the textures answered yes, as the paper lists them.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/catalog.hpp"
#include "config/scenario.hpp"
#include "lm/ask.hpp"
#include "lm/prompts.hpp"

namespace plga::abstraction {

struct Question {
  std::string group;  ///< "object type" or "object color"
  std::string candidate;
  std::optional<bool> answer;  ///< none: no readable reply after every re-ask (counts as not relevant)
  lm::AskRecord record;
};

struct Relevance {
  RelevantFeatures features;
  std::vector<Question> questions;
  int failures = 0;              ///< questions without a readable answer
  int unanswered = 0;            ///< of those, questions the backend gave no reply to (not a measurement)
  std::string first_unanswered;  ///< why the first of them got none
  lm::Usage usage;
};

/// Ask about each of `types` and `textures` (terms_of what was seen); `preference` empty = LGA (command only).
Relevance ask_relevance(lm::LanguageModel& model, const lm::PromptTemplates& prompts, const Catalog& catalog,
                        const std::string& command, const std::optional<std::string>& preference,
                        const std::vector<std::string>& types, const std::vector<std::string>& textures);

/// The terms to ask about: the types and textures of a set of feature sets, each once, sorted.
std::pair<std::vector<std::string>, std::vector<std::string>> terms_of(const std::vector<FeatureSet>& seen);

/// The features of `scene_features` that `relevant` keeps.
FeatureSet keep(const FeatureSet& scene_features, const RelevantFeatures& relevant);

nlohmann::json to_json(const Relevance& relevance);
nlohmann::json to_json(const RelevantFeatures& features);

}  // namespace plga::abstraction
