#pragma once
// Where a run directory keeps each work item's files, and what every record shares: the schema version and
// the error field. The runner writes these files; src/results reads them back.
#include <filesystem>
#include <string>
#include <vector>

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

/// What a process uses a run directory for, as its lock file records it.
struct RunDirUse {
  std::string command = "run";  ///< "run" or "merge"
  std::string experiment;       ///< the experiment's name ("" for a merge)
  /// SHA-256 of the effective experiment (experiment.json): shards share a directory only when theirs agree
  std::string experiment_sha256;
  int shard = 1, shards = 1;  ///< --shard K/N; N = 1: the directory is this process's alone
};

/// The lock on a run directory, held for the life of a run or merge: flock(2) on DIR/.lock, which the
/// kernel releases when the process ends, however it ends, so a killed run leaves no stale lock. A run or
/// merge holds it alone; shards (N > 1) of one experiment with the same settings and N hold it together,
/// as docs/cluster.md lets them share a directory. The file holds one JSON line per holder (pid, host,
/// start) for the message of a process that finds the directory in use. The descriptor is close-on-exec,
/// and the runner's workers close it when they start (WorkerPool::close_in_workers), so no child keeps it.
class RunDirLock {
 public:
  /// Create `dir` when missing, then take the lock. A UserError, before anything but the directory is
  /// written, when another process holds it: "DIR is in use by another plga-bench run (pid N on HOST,
  /// started TIME); wait for it or choose another --out". On a file system without locks (some network
  /// ones) the lock is not held and unsupported() says why.
  RunDirLock(const std::filesystem::path& dir, const RunDirUse& use);
  /// Releases the lock; removes DIR/.lock when no one else holds it, and the directories the constructor
  /// made when they are still empty (a refused run leaves nothing behind).
  ~RunDirLock();
  RunDirLock(const RunDirLock&) = delete;
  RunDirLock& operator=(const RunDirLock&) = delete;

  /// The lock file's descriptor, -1 when no lock is held.
  int fd() const { return fd_; }
  /// Why no lock is held ("" when it is): the file system refused flock(2).
  const std::string& unsupported() const { return unsupported_; }

 private:
  enum class Held { none, alone, shared };
  Held try_lock(const RunDirUse& use);
  void write_holder(const RunDirUse& use, bool first) const;
  /// Release the lock, then throw the UserError naming its holder (`why` adds to what is said of it).
  [[noreturn]] void refuse(const std::string& why = "");
  void release() noexcept;

  std::filesystem::path dir_, file_;
  std::vector<std::filesystem::path> made_;  ///< directories the constructor created, deepest first
  int fd_ = -1;
  Held held_ = Held::none;
  std::string unsupported_;
};

}  // namespace plga::harness
