#include "cli/lm_backends.hpp"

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
double positive_number(const Args& args, const std::string& flag, double fallback) {
  const auto v = args.get(flag);
  if (!v) return fallback;
  try {
    std::size_t used = 0;
    const double x = std::stod(*v, &used);
    if (used == v->size() && x > 0 && x <= lm::kMaxTimeoutS) return x;
  } catch (const std::exception&) {
  }
  throw UserError("--" + flag + " must be a number of seconds in (0, " + std::to_string(int(lm::kMaxTimeoutS)) +
                  "], got '" + *v + "'");
}
}  // namespace

std::unique_ptr<lm::LanguageModel> make_backend(const Args& args, const Scenario* scenario) {
  // --lm is the experiment-facing name of the same flag (plga-bench train-eval --lm offline)
  if (args.get("backend") && args.get("lm")) throw UserError("give --backend or --lm, not both");
  lm::BackendSpec spec;
  spec.backend = args.get("backend").value_or(args.get("lm").value_or("offline"));
  spec.model = args.get("model").value_or("");
  spec.base_url = args.get("base-url").value_or("");
  spec.api_key_env = args.get("api-key-env").value_or("");
  if (args.get("timeout")) spec.timeout_s = positive_number(args, "timeout", 0);
  if (args.get("retries")) {
    const std::uint64_t n = args.get_u64("retries", 0);
    if (n > std::uint64_t(lm::kMaxRetries))
      throw UserError("--retries must be in 0.." + std::to_string(lm::kMaxRetries) + ", got " + std::to_string(n));
    spec.retries = static_cast<int>(n);
  }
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
