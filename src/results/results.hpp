#pragma once
// A results directory after its items ran: aggregation into records.jsonl, summary.csv/json and stats.csv,
// the figures and the report; merging shard directories; the regression check against a reference.
// Every file but the context blocks and timing.jsonl is byte-identical for the same items, however they
// were scheduled, sharded or resumed. The schema is docs/results.md.
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "harness/record.hpp"
#include "results/stats.hpp"

namespace plga::results {

/// The comparisons of built-in methods in stats.csv: per scenario of the kind, a one-sided Welch test that
/// `a` beats `b`, with Holm's correction within the family. The report finds the paper's by these names.
inline constexpr const char* kPlgaOverLga = "generic: plga > lga";
inline constexpr const char* kActiveOverPassive = "personalised: active-plga > plga";
inline constexpr const char* kActiveOverLga = "personalised: active-plga > lga";
struct Comparison {
  const char* family;
  const char* a;
  const char* b;
  bool personal;  ///< on the personalised scenarios, else the generic ones
};
inline constexpr Comparison kComparisons[] = {{kPlgaOverLga, "plga", "lga", false},
                                              {kActiveOverPassive, "active-plga", "plga", true},
                                              {kActiveOverLga, "active-plga", "lga", true},
                                              {"personalised: plga > lga", "plga", "lga", true}};

/// The stages of an item's wall time, in timing.jsonl's and the report's order.
inline constexpr const char* kStages[] = {"demos", "render", "lm", "train", "eval", "total"};

/// The built-in methods each external method is tested against (stats.csv family "external: X > B").
inline constexpr const char* kExternalComparisons[] = {"gcbc", "lga", "plga", "active-plga"};

/// One scenario x method over its seeds (and participants).
struct Cell {
  std::string scenario, method, family;
  bool personal = false;
  std::vector<double> rates;  ///< per item, in item order
  int errors = 0, trials = 0, successes = 0;
  double mean = 0, se = 0;
  stats::Interval wilson{0, 1};
  std::vector<double> entropies;  ///< items whose method inferred a preference
  int asked = 0;                  ///< items that asked the human
  std::vector<double> words, ticks;
};

/// One hypothesis test of stats.csv; `family` groups the tests Holm corrects together.
struct TestRow {
  std::string family, scenario, a, b;
  std::size_t n_a = 0, n_b = 0;
  double mean_a = 0, mean_b = 0;
  stats::TTest test;
  double p_holm = 0;
};

struct Aggregate {
  nlohmann::json experiment;                 ///< experiment.json
  std::vector<harness::ItemRecord> records;  ///< in item order
  std::vector<nlohmann::json> timings;       ///< in item order; a missing timing is null
  std::vector<Cell> cells;                   ///< in run order, methods in the run's order
  std::vector<TestRow> tests;
  nlohmann::json context;  ///< schema, git revisions, build types, renderers, hosts, LM, workers, wall time
  nlohmann::json timing;   ///< seconds per stage: total and mean per item
  const Cell* cell(const std::string& scenario, const std::string& method) const;
};

/// Read OUT (experiment.json, every item's record and timing, runs.jsonl); UserError naming the missing items
/// if incomplete. The context's wall time is the sum over the invocations (runs.jsonl) that ran items.
Aggregate aggregate(const std::filesystem::path& out);

/// Write records.jsonl, timing.jsonl, summary.csv, summary.json, stats.csv, figures/*.png, report.md and
/// report.html into OUT.
void write_results(const std::filesystem::path& out, const Aggregate& results);

/// Copy the items of shard directories into OUT (refusing different experiments or conflicting records)
/// and return how many items OUT has; OUT may be one of the inputs.
std::size_t merge_results(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out);

/// What the regression gate found, one line each.
struct CheckOutcome {
  std::vector<std::string> problems;  ///< "ripe plga: success 0.20, reference 0.60 +- 0.21"; empty = pass
  std::vector<std::string> warnings;  ///< what passes but is not checked (with allow_unchecked)
};

/// The regression gate (results/check.cpp): every (scenario, method) of `reference` must be in OUT's
/// summary.json within the reference's tolerance, no cell of the run may have errored items, and every cell
/// of the run must be in the reference (with `allow_unchecked`, a cell that is not is a warning). UserError
/// for unreadable files, a reference from another experiment, or one whose fields are not as
/// docs/results.md states (tolerances and successes in [0, 1], n a positive integer, cells non-empty and
/// each scenario x method once), naming the file and the field.
CheckOutcome check_against(const std::filesystem::path& out, const std::filesystem::path& reference,
                           bool allow_unchecked = false);

/// A reference from OUT's summary: every cell's success with `tolerance`.
nlohmann::json make_reference(const std::filesystem::path& out, double tolerance);

}  // namespace plga::results
