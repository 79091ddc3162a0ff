#include "harness/pool.hpp"

#include <poll.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>
#include <cstring>
#include <iostream>
#include <stdexcept>

namespace plga::harness {

namespace {

[[noreturn]] void child_main(const WorkerPool::Work& work, int in, int reply, pid_t parent) {
  // the parent decides when to stop; a terminal's Ctrl-C reaches the whole group
  std::signal(SIGINT, SIG_IGN);
  std::signal(SIGTERM, SIG_IGN);
  ::prctl(PR_SET_PDEATHSIG, SIGKILL);
  if (::getppid() != parent) ::_exit(0);  // the parent died before prctl took effect
  std::string line;
  char c = 0;
  for (;;) {
    const ssize_t n = ::read(in, &c, 1);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    if (c != '\n') {
      line += c;
      continue;
    }
    const std::size_t index = std::stoul(line);
    line.clear();
    try {
      work(index);
    } catch (...) {
      ::_exit(3);
    }
    const std::string done = std::to_string(index) + "\n";
    if (::write(reply, done.data(), done.size()) != static_cast<ssize_t>(done.size())) break;
  }
  std::cout.flush();
  std::cerr.flush();
  ::_exit(0);  // no static destructors: OpenGL and libtorch state belongs to this process only
}

void reap(pid_t pid, int& status) {
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
}

}  // namespace

WorkerPool::WorkerPool(Work work, std::ostream& log) : work_(std::move(work)), log_(log), parent_(::getpid()) {}

// reached without close_all() only when the run threw: the busy workers' items will not be recorded, so they
// are stopped rather than waited for
WorkerPool::~WorkerPool() {
  kill_all();
  close_all();
}

WorkerPool::Worker WorkerPool::fork_worker() {
  int down[2], up[2];
  if (::pipe(down) != 0 || ::pipe(up) != 0) throw std::runtime_error(std::string("pipe: ") + std::strerror(errno));
  std::cout.flush();
  std::cerr.flush();
  log_.flush();
  const pid_t pid = ::fork();
  if (pid < 0) throw std::runtime_error(std::string("fork: ") + std::strerror(errno));
  if (pid == 0) {
    for (const Worker& w : workers_)
      if (w.pid > 0) {
        ::close(w.to);
        ::close(w.from);
      }
    // the parent's lock stays held: flock(2) releases it on LOCK_UN or the last descriptor closed
    for (int fd : close_in_workers_) ::close(fd);
    ::close(down[1]);
    ::close(up[0]);
    child_main(work_, down[0], up[1], parent_);
  }
  ::close(down[0]);
  ::close(up[1]);
  Worker w;
  w.pid = pid;
  w.to = down[1];
  w.from = up[0];
  return w;
}

void WorkerPool::spawn() { workers_.push_back(fork_worker()); }

void WorkerPool::replace_dead() {
  for (Worker& w : workers_)
    if (w.pid < 0) w = fork_worker();
}

void WorkerPool::feed(std::deque<std::size_t>& queue) {
  for (Worker& w : workers_) {
    if (w.item || queue.empty() || w.pid < 0) continue;
    const std::size_t index = queue.front();
    queue.pop_front();
    const std::string line = std::to_string(index) + "\n";
    if (::write(w.to, line.data(), line.size()) == static_cast<ssize_t>(line.size())) {
      w.item = index;
      w.started = Clock::now();
    } else {
      queue.push_front(index);  // the worker is gone; wait() reports it
    }
  }
}

void WorkerPool::kill_overdue(double limit_s) {
  if (limit_s <= 0) return;
  for (Worker& w : workers_)
    if (w.pid > 0 && w.item && !w.timed_out &&
        std::chrono::duration<double>(Clock::now() - w.started).count() > limit_s) {
      w.timed_out = true;
      ::kill(w.pid, SIGKILL);
    }
}

std::vector<std::size_t> WorkerPool::running() const {
  std::vector<std::size_t> out;
  for (const Worker& w : workers_)
    if (w.pid >= 0 && w.item) out.push_back(*w.item);
  return out;
}

WorkerPool::Event WorkerPool::retire(Worker& w, int status) {
  Event e;
  e.died = true;
  e.index = w.item.value_or(0);
  e.seconds = std::chrono::duration<double>(Clock::now() - w.started).count();
  e.timed_out = w.timed_out;
  e.why = WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")"
                              : "exit status " + std::to_string(WEXITSTATUS(status));
  w = Worker{};
  return e;
}

std::vector<WorkerPool::Event> WorkerPool::wait(int timeout_ms) {
  std::vector<pollfd> fds;
  for (const Worker& w : workers_)
    if (w.pid >= 0) fds.push_back({w.from, POLLIN, 0});
  std::vector<Event> events;
  if (::poll(fds.data(), fds.size(), timeout_ms) < 0) return events;  // EINTR: a signal; the caller looks
  for (std::size_t k = 0, i = 0; i < workers_.size(); ++i) {
    Worker& w = workers_[i];
    if (w.pid < 0) continue;
    const pollfd& p = fds[k++];
    if (!(p.revents & (POLLIN | POLLHUP | POLLERR | POLLNVAL))) continue;
    char buf[256];
    const ssize_t n = ::read(w.from, buf, sizeof buf);
    if (n > 0) {
      w.buffer.append(buf, static_cast<std::size_t>(n));
      for (std::size_t nl; (nl = w.buffer.find('\n')) != std::string::npos;) {
        w.buffer.erase(0, nl + 1);
        if (!w.item) continue;
        events.push_back({*w.item, std::chrono::duration<double>(Clock::now() - w.started).count(), false, false, ""});
        w.item.reset();
      }
      continue;
    }
    // the worker died (end of file on its pipe)
    ::close(w.to);
    ::close(w.from);
    int status = 0;
    reap(w.pid, status);
    const bool busy = w.item.has_value();
    Event e = retire(w, status);
    if (busy) events.push_back(e);
  }
  return events;
}

void WorkerPool::kill_all() {
  for (Worker& w : workers_)
    if (w.pid > 0) ::kill(w.pid, SIGKILL);
}

void WorkerPool::close_all() {
  for (Worker& w : workers_)
    if (w.pid > 0) {
      ::close(w.to);  // end of input: an idle worker exits
      ::close(w.from);
      int status = 0;
      reap(w.pid, status);
      w = Worker{};
    }
}

}  // namespace plga::harness
