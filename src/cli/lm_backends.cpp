#include "cli/lm_backends.hpp"

#include "core/error.hpp"
#include "lm/cache.hpp"
#include "lm/offline.hpp"
#include "lm/openai.hpp"
#include "lm/oracle.hpp"

namespace plga::cli {

std::vector<std::string> backend_flags(std::vector<std::string> own) {
  for (const char* f : {"backend", "lm", "model", "base-url", "api-key-env", "timeout", "retries", "cache", "cache-mode"})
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
    if (used == v->size() && x > 0) return x;
  } catch (const std::exception&) {
  }
  throw UserError("--" + flag + " must be a positive number, got '" + *v + "'");
}
}  // namespace

std::unique_ptr<lm::LanguageModel> make_backend(const Args& args, const Scenario* scenario) {
  const std::vector<std::string> backends = {"offline", "oracle", "openai"};
  // --lm is the experiment-facing name of the same flag (plga-bench train-eval --lm offline)
  if (args.get("backend") && args.get("lm")) throw UserError("give --backend or --lm, not both");
  const std::string backend = args.get("backend").value_or(args.get("lm").value_or("offline"));
  std::unique_ptr<lm::LanguageModel> model;
  if (backend == "offline") {
    model = std::make_unique<lm::OfflineModel>();
  } else if (backend == "oracle") {
    if (!scenario) throw UserError("--backend oracle answers from a scenario's ground truth: give --scenario FILE");
    model = std::make_unique<lm::OracleModel>(*scenario);
  } else if (backend == "openai") {
    lm::OpenAiConfig config;
    if (auto m = args.get("model")) config.model = *m;
    if (auto u = args.get("base-url")) config.base_url = *u;
    if (auto k = args.get("api-key-env")) config.api_key_env = *k;
    config.request_timeout_s = positive_number(args, "timeout", config.request_timeout_s);
    config.max_retries = static_cast<int>(args.get_u64("retries", static_cast<std::uint64_t>(config.max_retries)));
    model = std::make_unique<lm::OpenAiModel>(config);
  } else {
    const std::string hint = closest_match(backend, backends);
    throw UserError("--backend '" + backend + "' is not known" + did_you_mean(hint) +
                    "; allowed: " + join_allowed(backends));
  }
  if (auto cache = args.get("cache"))
    return std::make_unique<lm::CachedModel>(std::move(model), *cache,
                                             lm::parse_cache_mode(args.get("cache-mode").value_or("read_write")));
  if (args.get("cache-mode")) throw UserError("--cache-mode needs --cache PATH");
  return model;
}

}  // namespace plga::cli
