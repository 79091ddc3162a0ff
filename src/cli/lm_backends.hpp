#pragma once
// Choosing a language model from command-line flags, shared by every command that asks one.
#include <memory>
#include <string>
#include <vector>

#include "cli/args.hpp"
#include "config/scenario.hpp"
#include "lm/language_model.hpp"

namespace plga::cli {

/// The backend flags (--backend, --model, --base-url, --api-key-env, --timeout, --retries, --cache,
/// --cache-mode) plus a command's own.
std::vector<std::string> backend_flags(std::vector<std::string> own);

/// The model the flags ask for, wrapped in a CachedModel when --cache is given. `scenario` is needed by
/// the oracle backend only (an upper bound that reads the ground truth).
std::unique_ptr<lm::LanguageModel> make_backend(const Args& args, const Scenario* scenario);

}  // namespace plga::cli
