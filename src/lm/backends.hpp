#pragma once
// Choosing a language model by name: the one place that knows every backend, used by the command line
// and by experiment files alike.
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/range.hpp"
#include "lm/cache.hpp"
#include "lm/language_model.hpp"
#include "lm/oracle.hpp"

namespace plga::lm {

/// The bounds of a backend's options, one set for the experiment file and the command line.
inline constexpr int kMaxRetries = 100;
inline constexpr double kMaxTimeoutS = 3600;

/// Which model to ask, and how. Empty strings and unset values mean the backend's defaults.
struct BackendSpec {
  std::string backend = "offline";  ///< one of known_backends()
  std::string model;                ///< openai: the model name ("" = gpt-4)
  std::string base_url;             ///< openai: endpoint root ("" = https://api.openai.com/v1)
  std::string api_key_env;          ///< openai: the environment variable with the key ("" = OPENAI_API_KEY)
  std::optional<double> timeout_s;  ///< openai: seconds per attempt, in (0, kMaxTimeoutS]
  std::optional<int> retries;       ///< openai: retries after the first attempt, in 0..kMaxRetries
  std::string cache;                ///< a response cache file or directory; "" = none
  CacheMode cache_mode = CacheMode::read_write;
};

/// The bounded options, listed once for the experiment file and the command line (config/fields.hpp).
template <class V>
void visit(BackendSpec& spec, V&& v) {
  v("timeout", spec.timeout_s, {0.0, kMaxTimeoutS, "s", true});
  v("retries", spec.retries, {0, kMaxRetries});
}

const std::vector<std::string>& known_backends();

/// A UserError for an unknown backend ("<where> 'x' is not known (did you mean ...); allowed: ...") or a
/// value out of range; `where` names the field, e.g. "--backend".
void validate(const BackendSpec& spec, const std::string& where);

/// The model the spec asks for, wrapped in a CachedModel when it names a cache. `truth` is read by the
/// oracle backend only (an upper bound); without it the oracle is a UserError.
std::unique_ptr<LanguageModel> make_model(const BackendSpec& spec, const GroundTruth* truth = nullptr);

/// The spec as saved with results: never an API key (only the variable's name).
nlohmann::json to_json(const BackendSpec& spec);

}  // namespace plga::lm
