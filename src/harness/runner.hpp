#pragma once
// Running an experiment's work items on N worker processes, into a results directory that a rerun resumes:
//   OUT/experiment.json         the effective experiment and its item list
//   OUT/items/ID.json           one record per finished item (written atomically; deterministic bytes)
//   OUT/items/ID.timing.json    its wall seconds per stage, renderer and host (not deterministic)
//   OUT/images/ID.*.png         observation, policy input and executed action of test 0
//   OUT/runs.jsonl              one line per invocation: how long, how many workers, which shard, what ran
//   OUT/.lock                   while a run lasts: its lock and who holds it (RunDirLock, run_dir.hpp)
// Workers are forked before anything touches OpenGL or libtorch; an item whose worker dies becomes a
// recorded failure and the worker is replaced.
#include <cstddef>
#include <filesystem>
#include <iosfwd>
#include <memory>
#include <string>

#include "harness/experiment.hpp"

namespace plga::harness {

class RunDirLock;

/// Shard K of N (1-based): the items whose index is K-1 modulo N.
struct Shard {
  int index = 1, count = 1;
  bool whole() const { return count == 1; }
  bool has(const WorkItem& item) const {
    return item.index % static_cast<std::size_t>(count) == static_cast<std::size_t>(index - 1);
  }
  std::string text() const { return std::to_string(index) + "/" + std::to_string(count); }
};
/// "K/N" with 1 <= K <= N; UserError otherwise.
Shard parse_shard(const std::string& text);

struct RunOptions {
  std::filesystem::path out;
  Shard shard;
  bool retry_failed = false;  ///< rerun items whose record holds an error (a crash, an LM that was down)
  bool progress_bar = false;  ///< redraw one status line (a terminal); otherwise one log line per item
};

struct RunOutcome {
  std::size_t planned = 0;   ///< items of this shard
  std::size_t reused = 0;    ///< already complete in OUT
  std::size_t ran = 0;       ///< finished by this invocation
  std::size_t failed = 0;    ///< of those, records with an error
  bool interrupted = false;  ///< stopped by SIGINT or SIGTERM before the end
  /// why the run stopped early: the language model answered none of the first items that need it
  std::string lm_unavailable;
  bool complete = false;  ///< every item of the experiment (all shards) has a record in OUT
  int workers = 0;        ///< the experiment's `workers`, or one per usable core when it is 0
  double wall_seconds = 0;
  /// OUT's lock (harness/run_dir.hpp), held while this outcome lives: the caller writes the report under it
  std::shared_ptr<const RunDirLock> lock;
};

/// Lock OUT (refusing it while another run or merge uses it), check it (refusing results of a different
/// experiment or item settings, before any work starts), then
/// run every item of the shard that has no record yet. Ctrl-C (SIGINT) or SIGTERM: no new items start, the
/// running ones finish and are kept; a second signal abandons them. Progress and messages go to `log`.
RunOutcome run_experiment(const Experiment& experiment, const RunOptions& options, std::ostream& log);

/// SHA-256 of an item's configuration (Experiment::item_config), kept in its record.
std::string config_sha256(const Experiment& experiment, const WorkItem& item);

}  // namespace plga::harness
