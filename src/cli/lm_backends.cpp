#include "cli/lm_backends.hpp"

#include <optional>
#include <type_traits>

#include "config/range.hpp"
#include "core/error.hpp"
#include "harness/train_eval.hpp"
#include "lm/backends.hpp"

namespace plga::cli {

std::vector<std::string> backend_flags(std::vector<std::string> own) {
  for (const char* f :
       {"backend", "lm", "model", "base-url", "api-key-env", "timeout", "retries", "cache", "cache-mode"})
    own.push_back(f);
  return own;
}

namespace {
// the backend's bounded options as flags of the same names, with the experiment file's bounds
struct FlagReader {
  const Args& args;
  template <class T>
  void operator()(const char* key, std::optional<T>& field, const Range& range) {
    if (auto text = args.get(key))
      field = static_cast<T>(parse_number(*text, range, std::is_integral_v<T>, std::string("--") + key));
  }
};
}  // namespace

std::unique_ptr<lm::LanguageModel> make_backend(const Args& args, const Scenario* scenario) {
  // --lm is the experiment-facing name of the same flag (plga-bench train-eval --lm offline)
  if (args.get("backend") && args.get("lm")) throw UserError("give --backend or --lm, not both");
  lm::BackendSpec spec;
  spec.backend = args.get("backend").value_or(args.get("lm").value_or("offline"));
  spec.model = args.get("model").value_or("");
  spec.base_url = args.get("base-url").value_or("");
  spec.api_key_env = args.get("api-key-env").value_or("");
  visit(spec, FlagReader{args});  // --timeout, --retries
  spec.cache = args.get("cache").value_or("");
  if (spec.cache.empty() && args.get("cache-mode")) throw UserError("--cache-mode needs --cache PATH");
  if (auto mode = args.get("cache-mode")) spec.cache_mode = lm::parse_cache_mode(*mode);
  if (spec.backend == "oracle" && !scenario)
    throw UserError("--backend oracle answers from a scenario's ground truth: give --scenario FILE");
  lm::validate(spec, "--backend");
  if (!scenario) return lm::make_model(spec);
  const lm::GroundTruth truth = harness::ground_truth(*scenario);
  return lm::make_model(spec, &truth);
}

}  // namespace plga::cli
