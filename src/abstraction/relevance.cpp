#include "abstraction/relevance.hpp"

#include <algorithm>
#include <set>

namespace plga::abstraction {

Relevance ask_relevance(lm::LanguageModel& model, const lm::PromptTemplates& prompts, const Catalog& catalog,
                        const std::string& command, const std::optional<std::string>& preference,
                        const std::vector<std::string>& types, const std::vector<std::string>& textures) {
  Relevance out;
  for (bool about_type : {true, false})
    for (const auto& candidate : about_type ? types : textures) {
      lm::AbstractionQuery q;
      q.rule = command;
      q.preference = preference;
      q.about_type = about_type;
      q.candidate = candidate;
      q.object_list = catalog.type_names();
      q.object_colors = catalog.texture_names();
      const lm::YesNo reply = lm::ask_yes_no(model, prompts.abstraction_request(q));
      out.usage.prompt_tokens += reply.record.usage.prompt_tokens;
      out.usage.completion_tokens += reply.record.usage.completion_tokens;
      if (!reply.answer) ++out.failures;
      if (reply.record.unanswered && out.unanswered++ == 0) out.first_unanswered = reply.record.failure;
      if (reply.answer.value_or(false)) (about_type ? out.features.types : out.features.textures).push_back(candidate);
      out.questions.push_back({q.group(), candidate, reply.answer, reply.record});
    }
  return out;
}

std::pair<std::vector<std::string>, std::vector<std::string>> terms_of(const std::vector<FeatureSet>& seen) {
  std::set<std::string> types, textures;
  for (const auto& set : seen)
    for (const auto& f : set) {
      types.insert(f.type);
      textures.insert(f.texture);
    }
  return {{types.begin(), types.end()}, {textures.begin(), textures.end()}};
}

FeatureSet keep(const FeatureSet& scene_features, const RelevantFeatures& relevant) {
  FeatureSet out;
  for (const auto& f : scene_features)
    if (relevant.matches(f.type, f.texture)) out.push_back(f);
  return normalized(out);
}

nlohmann::json to_json(const RelevantFeatures& features) {
  return {{"types", features.types},
          {"textures", features.all_textures ? nlohmann::json("all") : nlohmann::json(features.textures)}};
}

nlohmann::json to_json(const Relevance& r) {
  nlohmann::json questions = nlohmann::json::array();
  for (const auto& q : r.questions)
    questions.push_back({{"group", q.group},
                         {"candidate", q.candidate},
                         {"answer", q.answer ? nlohmann::json(*q.answer) : nlohmann::json(nullptr)},
                         {"asks", q.record.asks},
                         {"cache_keys", q.record.cache_keys},
                         {"failure", q.record.failure}});
  return {{"relevant", to_json(r.features)},
          {"failures", r.failures},
          {"unanswered", r.unanswered},
          {"tokens", {{"prompt", r.usage.prompt_tokens}, {"completion", r.usage.completion_tokens}}},
          {"questions", questions}};
}

}  // namespace plga::abstraction
