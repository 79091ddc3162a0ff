#pragma once
// Where a run directory keeps each work item's files, and what every record shares: the schema version and
// the error field. The runner writes these files; src/results reads them back.
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "harness/experiment.hpp"

namespace plga::harness {

/// Version of the record, summary and stats schemas (docs/results.md); bumped on any incompatible change.
inline constexpr int kRecordSchemaVersion = 1;

namespace results_layout {
std::filesystem::path record(const std::filesystem::path& out, const std::string& id);
std::filesystem::path timing(const std::filesystem::path& out, const std::string& id);
std::filesystem::path image(const std::filesystem::path& out, const std::string& id, const std::string& what);
/// The trained policies items share while a sweep runs (policy/training_cache.hpp), removed once every item
/// of the experiment has its record: policies/
std::filesystem::path policies(const std::filesystem::path& out);
}  // namespace results_layout

/// Whether a record says its item failed (its `error` is not null).
bool has_error(const nlohmann::json& record);

/// The record of an item that could not run at all (no model, a dead worker): success 0 and why.
nlohmann::json failed_record(const WorkItem& item, const std::string& error);

}  // namespace plga::harness
