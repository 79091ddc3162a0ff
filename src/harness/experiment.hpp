#pragma once
// An experiment file (bench/*.yaml): which scenarios, methods, seeds and participants to run, with which
// language model, human and training settings. Loaded strictly and checked completely before any work
// starts; it expands into work items, each deterministic on its own.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "abstraction/human.hpp"
#include "abstraction/methods.hpp"
#include "config/scenario.hpp"
#include "harness/train_eval.hpp"
#include "lm/backends.hpp"
#include "policy/policy.hpp"

namespace plga::harness {

/// One scenario x method x seed (x participant): the unit that runs, is recorded and resumes.
struct WorkItem {
  std::size_t index = 0;        ///< position in the experiment's order (scenario, participant, method, seed)
  std::string scenario;         ///< scenario name
  std::string participant;      ///< "" for a generic scenario
  std::string family;           ///< the scenario's task family
  std::string method = "plga";  ///< as files name it: a built-in method's name or an external method's
  std::optional<abstraction::Method> built_in = abstraction::Method::plga;  ///< empty for an external method
  std::uint64_t seed = 0;
  /// "ripe.plga.s0", "favorite-food.p01.active-plga.s2": file names and record keys
  std::string id() const;
};

/// A method that runs outside the suite (a user's policy, in Python or anything else): its answers per test
/// state come from one answers file per item, DIR/ITEM-ID.json (plga_bench.evaluate(..., out=DIR) writes
/// them; harness/external.hpp reads them), and are executed and judged here like a built-in method's.
struct ExternalMethod {
  std::string name;
  std::filesystem::path answers;  ///< the directory of answers files
  std::string given;              ///< the directory as the experiment file names it (relative to the file)
  std::string description;
};

/// One `runs:` entry after loading: a scenario (experiment overrides applied) and what to run on it.
struct ScenarioRun {
  Scenario scenario;
  std::vector<std::string> methods;       ///< built-in and external, in the file's order
  std::vector<std::string> participants;  ///< personalised scenarios only; never empty for them
  std::string given;                      ///< as the experiment file names it ("ripe" or a path)
};

struct Experiment {
  std::filesystem::path file;
  std::string name;  ///< the results go to results/runs/NAME by default
  std::string description;
  lm::BackendSpec lm;
  abstraction::HumanKind human = abstraction::HumanKind::simulated;  ///< tty needs one worker
  int workers = 0;                                                   ///< 0: one per core
  /// s; an item still running after this long is stopped and recorded as failed (0: no limit). Not part of
  /// an item's configuration: it decides whether an item finishes, never what it finds. The default is
  /// about 40 times the slowest paper item measured (24 s) and outlasts a dead server's retries (~4 min).
  double item_timeout_s = 900;
  std::vector<std::uint64_t> seeds;
  policy::TrainSettings train;
  Head head = Head::choose;  ///< `policy: {head: choose|regress}`
  abstraction::AbstractionSettings abstraction;
  std::vector<ExternalMethod> external;  ///< `external:`, in the file's order
  std::vector<ScenarioRun> runs;

  /// The external method of that name, or nullptr.
  const ExternalMethod* external_method(const std::string& method) const;
  /// An external item's answers file (DIR/ITEM-ID.json).
  std::filesystem::path answers_file(const WorkItem& item) const;
  /// Every work item, in the canonical order that records.jsonl and the summaries follow.
  std::vector<WorkItem> items() const;
  /// The scenario as the item's participant sees it.
  Scenario scenario_for(const WorkItem& item) const;
  /// Everything that decides an item's result, as JSON: the effective scenario, the method, the seed, the
  /// language model, the human, the training and abstraction settings. Its SHA-256 is kept in the item's
  /// record; a rerun reuses a record only when they match.
  nlohmann::json item_config(const WorkItem& item) const;
  /// The effective experiment, defaults included, with its item list: saved as experiment.json.
  nlohmann::json to_json() const;
};

/// What the command line may change in an experiment.
struct ExperimentOverrides {
  std::optional<std::vector<std::uint64_t>> seeds;
  std::optional<int> workers;
};

/// Load and check an experiment; every problem is a UserError naming file:line:col, the field and what is
/// allowed: unknown scenarios, methods, backends and participants, an empty seed list, bad settings. (An
/// external method's answers files are checked when a run needs them: harness/external.hpp.)
Experiment load_experiment(const std::filesystem::path& file, const ExperimentOverrides& overrides = {});

/// "3" (seeds 0, 1, 2), "0,4,7" or "10-19": for --seeds. UserError naming `what` otherwise.
std::vector<std::uint64_t> parse_seeds(const std::string& text, const std::string& what);

}  // namespace plga::harness
