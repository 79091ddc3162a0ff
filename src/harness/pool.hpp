#pragma once
// The runner's worker processes. Each is forked once and runs work items by index, one at a time: the parent
// writes "INDEX\n" down a pipe, the child runs the item (which writes its own files) and replies the same line.
// Forking (not threads) keeps OpenGL contexts and libtorch state apart, and lets a hung or crashed item be
// killed without losing the others; a dead worker is reported with its item and why, and can be replaced.
#include <sys/types.h>

#include <chrono>
#include <cstddef>
#include <deque>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

namespace plga::harness {

class WorkerPool {
 public:
  using Clock = std::chrono::steady_clock;
  /// Runs in the child for each index it is sent; an exception ends the child with status 3 (the parent
  /// reports it as a death). The child never returns to the caller's code: it _exits.
  using Work = std::function<void(std::size_t index)>;

  /// What happened to a busy worker during wait().
  struct Event {
    std::size_t index = 0;   ///< the item
    double seconds = 0;      ///< since the item was sent
    bool died = false;       ///< false: the worker replied (the item is done)
    bool timed_out = false;  ///< died because kill_overdue() killed it
    std::string why;         ///< how it died: "signal 9 (Killed)", "exit status 3"
  };

  /// `log` is flushed before each fork so that no buffered output is written twice.
  WorkerPool(Work work, std::ostream& log);
  ~WorkerPool();  ///< kill_all() and close_all(): after an exception, nothing waits for busy workers
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  /// Fork one more worker.
  void spawn();
  /// Send the front of `queue` to each idle live worker.
  void feed(std::deque<std::size_t>& queue);
  /// Kill the workers whose item has run longer than `limit_s` (0: no limit); wait() reports them.
  void kill_overdue(double limit_s);
  /// Wait up to `timeout_ms` for replies and deaths. A dead worker's slot is empty until replace_dead().
  std::vector<Event> wait(int timeout_ms);
  /// Fork a new worker in every slot whose worker died.
  void replace_dead();
  /// SIGKILL every live worker (a second Ctrl-C).
  void kill_all();
  /// End of input for every worker (an idle one exits), then reap them.
  void close_all();

  /// The items being run now, in worker order.
  std::vector<std::size_t> running() const;

  /// A descriptor the workers must not hold (the run directory's lock): each worker closes its copy when
  /// it starts, so none keeps the lock however long it outlives the parent.
  void close_in_workers(int fd) { close_in_workers_.push_back(fd); }

 private:
  struct Worker {
    pid_t pid = -1;
    int to = -1, from = -1;
    std::optional<std::size_t> item;
    Clock::time_point started;
    std::string buffer;
    bool timed_out = false;
  };
  Worker fork_worker();
  Event retire(Worker& w, int status);

  Work work_;
  std::ostream& log_;
  pid_t parent_;
  std::vector<Worker> workers_;
  std::vector<int> close_in_workers_;
};

}  // namespace plga::harness
