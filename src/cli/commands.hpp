#pragma once
// The plga-bench subcommands. Each returns the process exit status; UserErrors propagate to main.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/scenario.hpp"
#include "core/types.hpp"

namespace plga::cli {

int render_command(const std::vector<std::string>& argv);
int demos_command(const std::vector<std::string>& argv);
int export_command(const std::vector<std::string>& argv);
int scenarios_command(const std::vector<std::string>& argv);
int train_eval_command(const std::vector<std::string>& argv);
int catalog_command(const std::vector<std::string>& argv);
int cache_command(const std::vector<std::string>& argv);
int lm_command(const std::vector<std::string>& argv);
int data_command(const std::vector<std::string>& argv);
int run_command(const std::vector<std::string>& argv);
int merge_command(const std::vector<std::string>& argv);
int check_command(const std::vector<std::string>& argv);

/// The effective-config block saved with every output: command, scenario with defaults, seed, build.
nlohmann::json output_context(const std::string& command, const Scenario& scenario, std::uint64_t seed,
                              const std::string& renderer);

/// {"file": name, "sha256": digest}: which asset file an output was made with, exactly.
nlohmann::json file_identity(const std::filesystem::path& file);

class Args;
/// plga-bench scenarios --check (scenarios_check.cpp): the oracle on every demonstration and test state of
/// seeds 0-9 of each file; 0 when all succeed, 1 when one fails, 2 when a file cannot be checked.
int scenarios_check(const Args& args);

/// Load a scenario file; a personalised one is resolved for --participant (default: the first participant).
/// A generic scenario refuses --participant unless `personal_only` (commands taking many files).
Scenario load_scenario(const std::filesystem::path& file, const Args& args, bool personal_only = false);

/// Parse "type:texture,type:texture"; every name must be in the catalog.
FeatureSet parse_features(const std::string& text, const Catalog& catalog);

}  // namespace plga::cli
