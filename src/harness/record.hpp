#pragma once
// A work item's record (items/ID.json, one line of records.jsonl; schema in docs/results.md). Every writer
// starts it with the same head (RecordHead: train_eval for built-in methods and the bounds, the judge of an
// external method's answers, the runner for an item that could not run), and src/results reads it back only
// through ItemRecord::parse, which checks every field it reads and names the one that is wrong.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

namespace plga::harness {

/// The fields a reader of a run directory uses, checked where a file is read: nlohmann's const operator[] on a
/// missing key is undefined behaviour, so a file plga did not write (or an edited one) is refused, naming the
/// file and the field. Numbers of any kind count as one type.
struct FileShape {
  const std::filesystem::path& file;
  [[noreturn]] void refuse(const std::string& why) const;
  /// `j`'s field `key` of `type`; `where` names `j` in the message ("run ripe has no string 'family'").
  const nlohmann::json& need(const nlohmann::json& j, const char* key, nlohmann::json::value_t type,
                             const std::string& where = "") const;
};

/// What the item is, first in every record.
struct RecordHead {
  std::string scenario, participant, family, method;
  std::string head;  ///< "choose", "regress", "external"; empty for an item that could not run
  std::uint64_t seed = 0;
  std::optional<std::pair<std::string, std::string>> lm;  ///< the model's backend and model name, when one ran
  nlohmann::json to_json() const;
};

/// A record as results read it: the fields aggregation, the report and the gate use, and the JSON as
/// written (records.jsonl keeps it byte for byte).
struct ItemRecord {
  std::string scenario, method;
  double success_rate = 0;
  std::optional<std::string> error;                       ///< why the item failed; none: it ran to the end
  std::vector<bool> tests;                                ///< each test state's success
  std::optional<double> entropy_bits;                     ///< the preference inference's, when the method made one
  bool asked_human = false;                               ///< the human was asked (active methods)
  double words_typed = 0, features_ticked = 0;            ///< their effort, when asked
  std::vector<std::pair<std::string, double>> constants;  ///< the floor's constant policies, in their order
  std::string backend, model;                             ///< the language model, when one ran
  std::string item;                                       ///< the item id of the runner's header
  nlohmann::json written;

  /// UserError naming `file` and the field when the record lacks one plga writes or has the wrong type, or
  /// when it nests deeper than kMaxJsonDepth (core/json.hpp).
  static ItemRecord parse(nlohmann::json record, const std::filesystem::path& file);
};

}  // namespace plga::harness
