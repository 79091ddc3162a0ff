#include "lm/backends.hpp"

#include <algorithm>
#include <type_traits>

#include "core/error.hpp"
#include "lm/offline.hpp"
#include "lm/openai.hpp"
#include "lm/oracle.hpp"

namespace plga::lm {

namespace {
// Every backend: its name and how it is made. A new backend is its own files and one line here.
struct Backend {
  const char* name;
  std::unique_ptr<LanguageModel> (*make)(const BackendSpec& spec, const GroundTruth* truth);
};

std::unique_ptr<LanguageModel> make_openai(const BackendSpec& spec, const GroundTruth*) {
  OpenAiConfig config;
  if (!spec.model.empty()) config.model = spec.model;
  if (!spec.base_url.empty()) config.base_url = spec.base_url;
  if (!spec.api_key_env.empty()) config.api_key_env = spec.api_key_env;
  if (spec.timeout_s) config.request_timeout_s = *spec.timeout_s;
  if (spec.retries) config.max_retries = *spec.retries;
  return std::make_unique<OpenAiModel>(config);
}

const std::vector<Backend>& backends() {
  static const std::vector<Backend> table = {
      {"offline",
       [](const BackendSpec&, const GroundTruth*) -> std::unique_ptr<LanguageModel> {
         return std::make_unique<OfflineModel>();
       }},
      {"oracle",
       [](const BackendSpec&, const GroundTruth* truth) -> std::unique_ptr<LanguageModel> {
         if (!truth) throw UserError("the oracle backend answers from a scenario's ground truth: give a scenario");
         return std::make_unique<OracleModel>(*truth);
       }},
      {"openai", make_openai},
  };
  return table;
}
}  // namespace

const std::vector<std::string>& known_backends() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const Backend& b : backends()) out.push_back(b.name);
    return out;
  }();
  return names;
}

void validate(const BackendSpec& spec, const std::string& where) {
  const auto& names = known_backends();
  if (std::find(names.begin(), names.end(), spec.backend) == names.end())
    throw UserError(where + " '" + spec.backend + "' is not known" + did_you_mean(closest_match(spec.backend, names)) +
                    "; allowed: " + join_allowed(names));
  BackendSpec copy = spec;  // the visitor takes the spec by reference, as the readers fill it
  visit(copy, [&](const char* key, const auto& field, const Range& range) {
    if (field && !range.contains(*field))
      throw UserError(where + ": " + key + " " +
                      out_of_range(range, std::is_integral_v<std::decay_t<decltype(*field)>>, number_text(*field)));
  });
  if (spec.backend != "openai" && (!spec.model.empty() || !spec.base_url.empty() || !spec.api_key_env.empty()))
    throw UserError(where + ": model, base URL and API key variable belong to the openai backend, not '" +
                    spec.backend + "'");
}

std::unique_ptr<LanguageModel> make_model(const BackendSpec& spec, const GroundTruth* truth) {
  validate(spec, "language model backend");
  std::unique_ptr<LanguageModel> model;
  for (const Backend& b : backends())
    if (spec.backend == b.name) model = b.make(spec, truth);
  if (spec.cache.empty()) return model;
  return std::make_unique<CachedModel>(std::move(model), spec.cache, spec.cache_mode);
}

nlohmann::json to_json(const BackendSpec& spec) {
  nlohmann::json out = {{"backend", spec.backend}};
  if (!spec.model.empty()) out["model"] = spec.model;
  if (!spec.base_url.empty()) out["base_url"] = url_without_credentials(spec.base_url);
  if (!spec.api_key_env.empty()) out["api_key_env"] = spec.api_key_env;
  if (spec.timeout_s) out["timeout_s"] = *spec.timeout_s;
  if (spec.retries) out["retries"] = *spec.retries;
  if (!spec.cache.empty()) out["cache"] = {{"path", spec.cache}, {"mode", to_string(spec.cache_mode)}};
  return out;
}

}  // namespace plga::lm
