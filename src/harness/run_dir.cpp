#include "harness/run_dir.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <ctime>
#include <system_error>
#include <thread>

#include "core/error.hpp"
#include "core/io.hpp"
#include "harness/record.hpp"

namespace plga::harness {
namespace fs = std::filesystem;

namespace results_layout {
fs::path record(const fs::path& out, const std::string& id) { return out / "items" / (id + ".json"); }
fs::path timing(const fs::path& out, const std::string& id) { return out / "items" / (id + ".timing.json"); }
fs::path image(const fs::path& out, const std::string& id, const std::string& what) {
  return out / "images" / (id + "." + what + ".png");
}
fs::path policies(const fs::path& out) { return out / "policies"; }
}  // namespace results_layout

nlohmann::json failed_record(const WorkItem& item, const std::string& error) {
  nlohmann::json record =
      RecordHead{item.scenario, item.participant, item.family, item.method, "", item.seed, {}}.to_json();
  record.update({{"tests", nlohmann::json::array()}, {"success_rate", 0.0}, {"error", error}});
  return record;
}

bool has_error(const nlohmann::json& record) { return !record.value("error", nlohmann::json(nullptr)).is_null(); }

namespace {

// times a lock is tried again after its file was replaced by a releasing holder
constexpr int kAttempts = 50;
// what is read of a lock file: one short line per holder
constexpr std::size_t kMaxLockBytes = 64 * 1024;

// one holder's line of a lock file
struct Holder {
  bool valid = false;
  long long pid = 0;
  std::string host, started, command, experiment, sha256;
  long long shard = 0, shards = 0;
};

std::string utc_now() {
  const std::time_t t = std::time(nullptr);
  std::tm tm{};
  ::gmtime_r(&t, &tm);
  char text[32] = {};
  std::strftime(text, sizeof text, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return text;
}

// text from a lock file as one line may show it: printable ASCII, at most 64 characters
std::string shown(const std::string& text) {
  std::string out;
  for (char c : text) out += c >= 0x20 && c < 0x7f ? c : '?';
  return out.size() > 64 ? out.substr(0, 61) + "..." : out;
}

// the last line of the lock file that names a holder; `valid` false when none does
Holder last_holder(int fd) {
  std::string bytes(kMaxLockBytes, '\0');
  const ssize_t n = ::pread(fd, bytes.data(), bytes.size(), 0);
  bytes.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  Holder last;
  for (std::size_t at = 0, end; (end = bytes.find('\n', at)) != std::string::npos; at = end + 1) {
    const nlohmann::json j = nlohmann::json::parse(bytes.substr(at, end - at), nullptr, false);
    if (!j.is_object() || !j.contains("pid") || !j["pid"].is_number_integer()) continue;
    const auto text = [&](const char* key) {
      return j.contains(key) && j[key].is_string() ? shown(j[key].get<std::string>()) : std::string("?");
    };
    const auto number = [&](const char* key) {
      return j.contains(key) && j[key].is_number_integer() ? j[key].get<long long>() : 0LL;
    };
    last = {true,
            number("pid"),
            text("host"),
            text("started"),
            text("command"),
            text("experiment"),
            text("experiment_sha256"),
            number("shard"),
            number("shards")};
  }
  return last;
}

// whether `fd` is still the file at `path`: a releasing holder unlinks it, and a lock on the old file
// guards nothing
bool still_there(int fd, const fs::path& path) {
  struct stat a {
  }, b{};
  return ::fstat(fd, &a) == 0 && ::lstat(path.c_str(), &b) == 0 && a.st_dev == b.st_dev && a.st_ino == b.st_ino;
}

int flock_now(int fd, int operation) {
  int rc = 0;
  while ((rc = ::flock(fd, operation | LOCK_NB)) != 0 && errno == EINTR) {
  }
  return rc;
}

// the shared lock, waiting up to 0.1 s for a shard that holds it alone while it writes its line
bool flock_shared_soon(int fd) {
  for (int i = 0; i < 20; ++i) {
    if (flock_now(fd, LOCK_SH) == 0) return true;
    if (errno != EWOULDBLOCK) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return false;
}

bool shares_with(const Holder& h, const RunDirUse& use) {
  return use.shards > 1 && h.command == "run" && h.shards == use.shards && h.sha256 == use.experiment_sha256;
}

// a holder on this host whose process is gone: its line is stale
bool gone(const Holder& h) {
  return h.pid > 0 && h.host == shown(host_name()) && ::kill(static_cast<pid_t>(h.pid), 0) != 0 && errno == ESRCH;
}

}  // namespace

RunDirLock::RunDirLock(const fs::path& dir, const RunDirUse& use) : dir_(dir), file_(dir / ".lock") {
  // the directories that do not exist yet, deepest first: removed again when the run is refused
  for (fs::path p = dir;
       !p.empty() && !path_exists(p, "output directory", "a directory, or a path where one can be made");
       p = p.parent_path()) {
    made_.push_back(p);
    if (p == p.parent_path()) break;
  }
  for (int attempt = 0;; ++attempt) {
    try {
      ensure_output_dir(dir);
    } catch (const UserError&) {
      release();
      throw;
    }
    fd_ = ::open(file_.c_str(), O_RDWR | O_CREAT | O_APPEND | O_CLOEXEC | O_NOFOLLOW, 0644);
    if (fd_ < 0) {
      const int error = errno;
      if (error == ENOENT && attempt < kAttempts) continue;  // a refused run removed the directory it had made
      release();
      throw UserError(path_error(file_, "lock file", std::error_code(error, std::generic_category()),
                                 "a regular file plga-bench makes, or none"));
    }
    held_ = try_lock(use);
    if (held_ != Held::none) return;
    ::close(fd_);  // unsupported, or the file was replaced while we locked it: lock the new one
    fd_ = -1;
    if (!unsupported_.empty()) return;
    if (attempt == kAttempts) refuse();
  }
}

RunDirLock::~RunDirLock() { release(); }

// each way the lock can be found (free, held alone, held by shards, being released, unsupported) decides
// here whether to go on, try again (Held::none) or refuse
RunDirLock::Held RunDirLock::try_lock(const RunDirUse& use) {
  const bool sharing = use.shards > 1;
  if (flock_now(fd_, LOCK_EX) == 0) {
    if (!still_there(fd_, file_)) return Held::none;
    held_ = Held::alone;
    write_holder(use, true);
    if (!sharing) return Held::alone;
    // let other shards of this experiment join: exclusive to shared is not atomic, and a process that takes
    // the lock in between is judged below like any holder
    held_ = Held::none;
    if (!flock_shared_soon(fd_)) refuse();
  } else if (errno != EWOULDBLOCK) {
    unsupported_ = std::strerror(errno);
    return Held::none;
  } else if (!sharing || !flock_shared_soon(fd_)) {
    if (!still_there(fd_, file_)) return Held::none;  // its holder is releasing it
    refuse();
  }
  // held shared: every holder must be a shard of this experiment, with these settings and this N
  if (!still_there(fd_, file_)) return Held::none;
  const Holder h = last_holder(fd_);
  if (!h.valid || !shares_with(h, use)) {
    if (h.valid && gone(h)) return Held::none;  // a dead process's line: try for the lock alone again
    refuse(h.valid ? "; it runs shard " + std::to_string(h.shard) + "/" + std::to_string(h.shards) +
                         " of experiment '" + h.experiment +
                         "', and only shards of one experiment with the same settings and the same N share a "
                         "directory"
                   : "");
  }
  if (h.pid != ::getpid() || h.host != shown(host_name())) write_holder(use, false);
  return Held::shared;
}

void RunDirLock::write_holder(const RunDirUse& use, bool first) const {
  const std::string line =
      nlohmann::json{
          {"pid", ::getpid()},      {"host", host_name()},          {"started", utc_now()},
          {"command", use.command}, {"experiment", use.experiment}, {"experiment_sha256", use.experiment_sha256},
          {"shard", use.shard},     {"shards", use.shards}}
          .dump(-1, ' ', false, nlohmann::json::error_handler_t::replace) +
      "\n";
  // a note that cannot be written leaves the lock held; a refused process then says it names no holder
  if (first && ::ftruncate(fd_, 0) != 0) return;
  const ssize_t written = ::write(fd_, line.data(), line.size());
  (void)written;
}

void RunDirLock::refuse(const std::string& why) {
  // a holder writes its line just after it takes the lock: give it a moment
  Holder h = last_holder(fd_);
  for (int i = 0; i < 20 && !h.valid && fd_ >= 0; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    h = last_holder(fd_);
  }
  release();
  const std::string who = h.valid ? "another plga-bench " + h.command + " (pid " + std::to_string(h.pid) + " on " +
                                        h.host + ", started " + h.started + why + ")"
                                  : "another plga-bench process (its lock file " + file_.string() + " names none)";
  throw UserError(dir_.string() + " is in use by " + who + "; wait for it or choose another --out");
}

void RunDirLock::release() noexcept {
  if (fd_ >= 0) {
    // the last holder removes the file: one that held it alone, or a shard that finds itself the last
    if ((held_ == Held::alone || (held_ == Held::shared && flock_now(fd_, LOCK_EX) == 0)) && still_there(fd_, file_))
      ::unlink(file_.c_str());
    ::close(fd_);
    fd_ = -1;
  }
  held_ = Held::none;
  for (const fs::path& d : made_) {
    std::error_code ec;
    if (fs::is_directory(fs::symlink_status(d, ec))) fs::remove(d, ec);  // only while it is empty
  }
  made_.clear();
}

}  // namespace plga::harness
