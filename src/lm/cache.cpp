#include "lm/cache.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>
#include <algorithm>
#include <cerrno>
#include <cstring>
#include <unordered_set>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/io.hpp"
#include "core/json.hpp"

namespace plga::lm {
namespace fs = std::filesystem;

namespace {

// every line ends with this field, so the payload can be checked without parsing the line
constexpr std::string_view kChecksumTag = ",\"sha256\":\"";
constexpr std::size_t kHexDigits = 64;
constexpr std::size_t kChecksumTail = kChecksumTag.size() + kHexDigits + 2;  // tag, digits, "}
constexpr std::string_view kRequestTag = ",\"request\":";
constexpr std::size_t kReadChunk = std::size_t{1} << 20;
constexpr std::size_t kPromptShown = 80;

std::string errno_text() { return std::strerror(errno); }

bool is_hex_key(const std::string& s) {
  if (s.size() != kHexDigits) return false;
  for (const char c : s)
    if (!((c >= '0' && c <= '9') || (c >= 'a' && c <= 'f'))) return false;
  return true;
}

// flock held for the lifetime of the object; flock locks belong to the open file description
class FileLock {
 public:
  FileLock(int fd, int operation, const fs::path& path) : fd_(fd) {
    while (::flock(fd_, operation) != 0) {
      if (errno != EINTR) throw UserError("cannot lock cache file '" + path.string() + "': " + errno_text());
    }
  }
  ~FileLock() { ::flock(fd_, LOCK_UN); }
  FileLock(const FileLock&) = delete;
  FileLock& operator=(const FileLock&) = delete;

 private:
  int fd_;
};

// where a scan stopped: just after the last '\n', and how many bytes follow it (an unterminated line)
struct ScanEnd {
  std::uint64_t offset = 0;
  std::uint64_t tail_bytes = 0;
};

// read [offset, end of file) in large chunks and hand every complete line (without '\n') to on_line;
// `expected` (bytes likely to follow offset) sizes the buffer, so catching up on a few lines stays cheap
template <class OnLine>
ScanEnd scan_lines(int fd, std::uint64_t offset, const fs::path& path, OnLine&& on_line,
                   std::uint64_t expected = kReadChunk) {
  std::vector<char> buffer(static_cast<std::size_t>(std::clamp<std::uint64_t>(expected + 1, 4096, kReadChunk)));
  std::string carry;  // a line that straddles chunks
  std::uint64_t pos = offset;
  ScanEnd end{offset, 0};
  for (;;) {
    const ssize_t n = ::pread(fd, buffer.data(), buffer.size(), static_cast<off_t>(pos));
    if (n < 0) {
      if (errno == EINTR) continue;
      throw UserError("cannot read cache file '" + path.string() + "': " + errno_text());
    }
    if (n == 0) break;
    const char* p = buffer.data();
    const char* const stop = p + n;
    while (p < stop) {
      const auto* nl = static_cast<const char*>(std::memchr(p, '\n', static_cast<std::size_t>(stop - p)));
      if (nl == nullptr) {
        carry.append(p, stop);
        break;
      }
      if (carry.empty()) {
        on_line(std::string_view(p, static_cast<std::size_t>(nl - p)));
      } else {
        carry.append(p, nl);
        on_line(std::string_view(carry));
        carry.clear();
      }
      end.offset = pos + static_cast<std::uint64_t>(nl - buffer.data()) + 1;
      p = nl + 1;
    }
    pos += static_cast<std::uint64_t>(n);
  }
  end.tail_bytes = pos - end.offset;
  return end;
}

// one write() per entry; a short write (disk full, signal) is finished rather than left torn
void write_all(int fd, std::string_view bytes, const fs::path& path) {
  while (!bytes.empty()) {
    const ssize_t n = ::write(fd, bytes.data(), bytes.size());
    if (n < 0) {
      if (errno == EINTR) continue;
      throw UserError("cannot append to cache file '" + path.string() + "': " + errno_text());
    }
    bytes.remove_prefix(static_cast<std::size_t>(n));
  }
}

// what a replay miss shows so a person can tell which prompt is missing: the last user message's start
std::string prompt_start(const Request& request) {
  const Message* shown = nullptr;
  for (const auto& m : request.messages)
    if (m.role == "user") shown = &m;
  if (shown == nullptr && !request.messages.empty()) shown = &request.messages.back();
  if (shown == nullptr) return "(no messages)";
  std::string text;
  for (const char c : shown->content) {
    const bool space = c == '\n' || c == '\r' || c == '\t' || c == ' ';
    if (space && (text.empty() || text.back() == ' ')) continue;
    text += space ? ' ' : c;
  }
  if (text.size() <= kPromptShown) return text;
  // cut on a UTF-8 character boundary
  std::size_t cut = kPromptShown;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0) == 0x80) --cut;
  return text.substr(0, cut) + "...";
}

Reply as_served(const Reply& stored, const std::string& key) {
  Reply r = stored;
  r.from_cache = true;
  r.latency_ms = 0.0;
  r.cache_key = key;
  return r;
}

// the reply as the file holds it
Reply as_stored(const Reply& reply) {
  Reply r = reply;
  r.from_cache = false;
  r.cache_key.clear();
  return r;
}

fs::path existing_cache_file(const fs::path& path) {
  const fs::path file = cache_file_path(path);
  std::error_code ec;
  if (!fs::exists(file, ec)) throw UserError("cache file '" + file.string() + "' does not exist");
  if (!fs::is_regular_file(file, ec)) throw UserError("cache file '" + file.string() + "' is not a regular file");
  return file;
}

// scan a whole file under a shared lock (a live cache may be appended to meanwhile)
template <class OnLine>
ScanEnd scan_file(const fs::path& file, OnLine&& on_line) {
  const int fd = ::open(file.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw UserError("cache file '" + file.string() + "' cannot be read: " + errno_text());
  struct Closer {
    int fd;
    ~Closer() { ::close(fd); }
  } closer{fd};
  const FileLock lock(fd, LOCK_SH, file);
  return scan_lines(fd, 0, file, on_line);
}

}  // namespace

CacheMode parse_cache_mode(const std::string& text) {
  if (text == "read_write") return CacheMode::read_write;
  if (text == "replay") return CacheMode::replay;
  if (text == "off") return CacheMode::off;
  const std::vector<std::string> allowed = {"read_write", "replay", "off"};
  const std::string hint = closest_match(text, allowed);
  throw UserError("cache mode '" + text + "' is not known" + did_you_mean(hint) +
                  "; allowed: " + join_allowed(allowed));
}

std::string to_string(CacheMode mode) {
  switch (mode) {
    case CacheMode::read_write: return "read_write";
    case CacheMode::replay: return "replay";
    case CacheMode::off: return "off";
  }
  return "off";
}

fs::path cache_file_path(const fs::path& path) {
  std::error_code ec;
  if (!path.has_filename() || fs::is_directory(path, ec)) return path / "cache.jsonl";
  return path;
}

std::string cache_line(const CacheEntry& entry) {
  const nlohmann::json payload = {{"key", entry.key},
                                  {"backend", entry.backend},
                                  {"model", entry.model},
                                  {"request", to_json(entry.request)},
                                  {"reply", to_json(as_stored(entry.reply))}};
  const std::string text = payload.dump();  // compact, keys sorted
  std::string line;
  line.reserve(text.size() + kChecksumTail + 1);
  line.append(text, 0, text.size() - 1);
  line += kChecksumTag;
  line += sha256_hex(text);
  line += "\"}\n";
  return line;
}

std::optional<CacheLine> parse_cache_line(std::string_view line, bool with_request) {
  if (line.size() < kChecksumTail + 2) return std::nullopt;
  const std::string_view tail = line.substr(line.size() - kChecksumTail);
  if (tail.substr(0, kChecksumTag.size()) != kChecksumTag || tail.substr(tail.size() - 2) != "\"}") return std::nullopt;
  std::string payload(line.substr(0, line.size() - kChecksumTail));
  payload += '}';
  if (sha256_hex(payload) != tail.substr(kChecksumTag.size(), kHexDigits)) return std::nullopt;

  // a loaded cache keeps no prompts, and does not even parse them: keys are sorted, so the request is the
  // last field, and `,"request":` cannot occur earlier (a quote inside a JSON string is escaped, and a
  // reply has no such key); the prefix closed with '}' is the entry without its request
  if (!with_request) {
    const std::size_t request_at = payload.find(kRequestTag);
    if (request_at == std::string::npos) return std::nullopt;
    payload.resize(request_at);
    payload += '}';
  }
  if (json_too_deep_at(payload) != std::string::npos) return std::nullopt;  // the request is copied below
  const nlohmann::json j = nlohmann::json::parse(payload, nullptr, /*allow_exceptions=*/false);
  if (!j.is_object()) return std::nullopt;
  try {
    CacheLine out;
    out.key = j.at("key").get<std::string>();
    out.backend = j.at("backend").get<std::string>();
    out.model = j.at("model").get<std::string>();
    if (!is_hex_key(out.key) || !j.at("reply").is_object()) return std::nullopt;
    out.reply = reply_from_json(j.at("reply"));
    if (with_request) {
      if (!j.contains("request") || !j["request"].is_object()) return std::nullopt;
      out.request = j["request"];
    }
    return out;
  } catch (const nlohmann::json::exception&) {
    return std::nullopt;
  }
}

// ---- ResponseCache ----

// the open cache file: closed on destruction; remembers which process opened it and which inode it is
class ResponseCache::Fd {
 public:
  Fd(int fd, ::pid_t pid, ::dev_t dev, ::ino_t ino) : fd_(fd), pid_(pid), dev_(dev), ino_(ino) {}
  ~Fd() { ::close(fd_); }
  Fd(const Fd&) = delete;
  Fd& operator=(const Fd&) = delete;
  int get() const { return fd_; }
  ::pid_t pid() const { return pid_; }
  bool same_file(const struct stat& st) const { return st.st_dev == dev_ && st.st_ino == ino_; }

 private:
  int fd_;
  ::pid_t pid_;
  ::dev_t dev_;
  ::ino_t ino_;
};

ResponseCache::ResponseCache(const fs::path& path, Access access)
    : path_(cache_file_path(path)), access_(access), fd_(open_file()) {
  refresh();
}

ResponseCache::~ResponseCache() = default;
ResponseCache::ResponseCache(ResponseCache&&) noexcept = default;
ResponseCache& ResponseCache::operator=(ResponseCache&&) noexcept = default;

std::unique_ptr<ResponseCache::Fd> ResponseCache::open_file() const {
  int fd = -1;
  if (access_ == Access::read_write) {
    if (path_.has_parent_path()) ensure_output_dir(path_.parent_path());
    fd = ::open(path_.c_str(), O_RDWR | O_APPEND | O_CREAT | O_CLOEXEC, 0644);
  } else {
    std::error_code ec;
    if (!fs::exists(path_, ec))
      throw UserError("cache file '" + path_.string() + "' does not exist (replay mode only reads a recorded cache)");
    fd = ::open(path_.c_str(), O_RDONLY | O_CLOEXEC);
  }
  if (fd < 0) throw UserError("cache file '" + path_.string() + "' cannot be opened: " + errno_text());
  struct stat st {};
  if (::fstat(fd, &st) != 0 || !S_ISREG(st.st_mode)) {
    ::close(fd);
    throw UserError("cache file '" + path_.string() + "' is not a regular file");
  }
  return std::make_unique<Fd>(fd, ::getpid(), st.st_dev, st.st_ino);
}

// a forked child reopens (locks are per open file description, so a shared one would not exclude the
// parent); a file replaced by rename (cache merge) or deleted is reopened and read again from the start
void ResponseCache::reopen_if_stale() {
  struct stat st {};
  const bool replaced = ::stat(path_.c_str(), &st) != 0 || !fd_->same_file(st);
  if (!replaced && fd_->pid() == ::getpid()) return;
  if (replaced && access_ == Access::read_only && ::stat(path_.c_str(), &st) != 0) return;  // keep what we have
  fd_ = open_file();  // the old descriptor stays if this throws
  if (replaced) clear();
}

void ResponseCache::clear() {
  replies_.clear();
  offset_ = 0;
  tail_bytes_ = 0;
  entries_ = torn_ = invalid_ = 0;
}

void ResponseCache::read_new_lines(int fd) {
  struct stat st {};
  if (::fstat(fd, &st) != 0) throw UserError("cannot stat cache file '" + path_.string() + "': " + errno_text());
  const auto size = static_cast<std::uint64_t>(st.st_size);
  if (size < offset_) clear();  // truncated
  const ScanEnd end = scan_lines(
      fd, offset_, path_,
      [this](std::string_view line) {
        if (line.empty()) return;
        auto parsed = parse_cache_line(line);
        if (!parsed) {
          ++invalid_;
          return;
        }
        ++entries_;
        replies_.try_emplace(std::move(parsed->key), std::move(parsed->reply));  // the first entry for a key wins
      },
      size - offset_);
  offset_ = end.offset;
  tail_bytes_ = end.tail_bytes;
  torn_ = tail_bytes_ > 0 ? 1 : 0;
}

const Reply* ResponseCache::find(const std::string& key) const {
  const auto it = replies_.find(key);
  return it == replies_.end() ? nullptr : &it->second;
}

void ResponseCache::refresh() {
  reopen_if_stale();
  const FileLock lock(fd_->get(), LOCK_SH, path_);
  read_new_lines(fd_->get());
}

std::vector<std::optional<Reply>> ResponseCache::store(const std::vector<CacheEntry>& entries) {
  PLGA_CHECK(access_ == Access::read_write, "ResponseCache::store on a read-only cache");
  std::vector<std::optional<Reply>> out;
  out.reserve(entries.size());
  if (entries.empty()) return out;
  reopen_if_stale();
  const int fd = fd_->get();
  const FileLock lock(fd, LOCK_EX, path_);
  // catch up under the lock: a key another process stored meanwhile is not written twice
  read_new_lines(fd);
  for (const auto& e : entries) {
    if (const Reply* existing = find(e.key)) {
      out.emplace_back(*existing);
      continue;
    }
    std::string line = cache_line(e);
    // a torn last line (a writer killed mid-write) is ended first, so this entry starts on a fresh line
    const bool end_torn = tail_bytes_ > 0;
    if (end_torn) line.insert(line.begin(), '\n');
    write_all(fd, line, path_);
    // nobody else writes while we hold the lock, so the new end of file is known without reading it
    offset_ += tail_bytes_ + line.size();
    if (end_torn) ++invalid_;
    tail_bytes_ = 0;
    torn_ = 0;
    ++entries_;
    replies_.try_emplace(e.key, as_stored(e.reply));
    out.emplace_back(std::nullopt);
  }
  return out;
}

// ---- CachedModel ----

CachedModel::CachedModel(std::unique_ptr<LanguageModel> inner, const fs::path& cache, CacheMode mode)
    : inner_(std::move(inner)), mode_(mode) {
  PLGA_CHECK(inner_ != nullptr, "CachedModel needs an inner model");
  if (mode_ != CacheMode::off)
    cache_.emplace(cache,
                   mode_ == CacheMode::replay ? ResponseCache::Access::read_only : ResponseCache::Access::read_write);
}

Outcome CachedModel::complete(const Request& request) {
  if (mode_ == CacheMode::off) return inner_->complete(request);
  return std::move(complete_all({request}).front());
}

// Look every request up, ask the inner model the misses in one batch, store the answers; one function
// because the replay-mode refusals, another process's entries for the same key and equal requests in one
// batch are decided together.
std::vector<Outcome> CachedModel::complete_all(const std::vector<Request>& requests) {
  if (mode_ == CacheMode::off) return inner_->complete_all(requests);
  const std::string backend_name = backend(), model_name = model();
  const std::size_t n = requests.size();
  std::vector<std::string> keys;
  keys.reserve(n);
  for (const auto& r : requests) keys.push_back(cache_key(backend_name, model_name, r));

  std::vector<std::optional<Outcome>> out(n);
  auto serve_hits = [&] {
    bool missing = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (out[i]) continue;
      if (const Reply* hit = cache_->find(keys[i])) {
        out[i] = Outcome::success(as_served(*hit, keys[i]));
        ++counters_.hits;
      } else {
        missing = true;
      }
    }
    return missing;
  };
  // before paying for a miss, read what other processes stored since our last read
  if (serve_hits()) {
    cache_->refresh();
    serve_hits();
  }

  // each missing key is asked once, in order of first appearance
  std::vector<std::size_t> ask;                       // request index per distinct missing key
  std::unordered_map<std::string, std::size_t> slot;  // key -> position in ask
  for (std::size_t i = 0; i < n; ++i)
    if (!out[i] && slot.try_emplace(keys[i], ask.size()).second) ask.push_back(i);

  if (mode_ == CacheMode::replay) {
    for (std::size_t i = 0; i < n; ++i) {
      if (out[i]) continue;
      ++counters_.misses;
      Failure f;
      f.kind = "cache_miss";
      f.message = "no cached reply for key " + keys[i] + " (" + backend_name + "/" + model_name + ") in '" +
                  cache_->path().string() + "' (replay mode); last user message: \"" + prompt_start(requests[i]) + "\"";
      out[i] = Outcome::failed(std::move(f));
    }
  } else if (!ask.empty()) {
    std::vector<Request> batch;
    batch.reserve(ask.size());
    for (const std::size_t i : ask) batch.push_back(requests[i]);
    std::vector<Outcome> results;
    if (batch.size() == 1)
      results.push_back(inner_->complete(batch.front()));
    else
      results = inner_->complete_all(batch);
    PLGA_CHECK(results.size() == batch.size(), "inner complete_all returned a different number of outcomes");
    counters_.misses += ask.size();

    std::vector<CacheEntry> entries;
    std::vector<std::size_t> entry_of;  // position in ask of each entry
    for (std::size_t j = 0; j < ask.size(); ++j) {
      if (!results[j].ok()) continue;
      entries.push_back({keys[ask[j]], backend_name, model_name, requests[ask[j]], *results[j].reply});
      entry_of.push_back(j);
    }
    const std::vector<std::optional<Reply>> stored = cache_->store(entries);
    for (std::size_t e = 0; e < entries.size(); ++e) {
      Outcome& result = results[entry_of[e]];
      if (stored[e]) {
        // another process stored this key first: the file is the truth, so a replay gives the same answer
        result.reply = as_served(*stored[e], entries[e].key);
      } else {
        result.reply->cache_key = entries[e].key;
        result.reply->from_cache = false;
        ++counters_.stored;
      }
    }
    for (std::size_t i = 0; i < n; ++i) {
      if (out[i]) continue;
      const std::size_t j = slot.at(keys[i]);
      if (ask[j] == i || !results[j].ok()) {
        out[i] = results[j];
      } else {
        // the same request twice in one batch: the second is served by the first's answer
        out[i] = Outcome::success(as_served(*results[j].reply, keys[i]));
        ++counters_.hits;
      }
    }
  }

  std::vector<Outcome> done;
  done.reserve(n);
  for (auto& o : out) done.push_back(std::move(*o));
  return done;
}

// ---- stats, export, merge ----

CacheStats cache_stats(const fs::path& path) {
  CacheStats stats;
  stats.path = existing_cache_file(path);
  std::unordered_set<std::string> keys;
  std::map<std::pair<std::string, std::string>, std::unordered_set<std::string>> model_keys;
  const ScanEnd end = scan_file(stats.path, [&](std::string_view line) {
    if (line.empty()) return;
    const auto parsed = parse_cache_line(line);
    if (!parsed) {
      ++stats.invalid_lines;
      return;
    }
    ++stats.entries;
    keys.insert(parsed->key);
    const auto model_id = std::make_pair(parsed->backend, parsed->model);
    ++stats.per_model[model_id].first;
    model_keys[model_id].insert(parsed->key);
  });
  stats.torn_lines = end.tail_bytes > 0 ? 1 : 0;
  stats.bytes = end.offset + end.tail_bytes;
  stats.distinct_keys = keys.size();
  for (auto& [model_id, counts] : stats.per_model) counts.second = model_keys[model_id].size();
  return stats;
}

nlohmann::json to_json(const CacheStats& stats) {
  nlohmann::json models = nlohmann::json::array();
  for (const auto& [model_id, counts] : stats.per_model)
    models.push_back({{"backend", model_id.first},
                      {"model", model_id.second},
                      {"entries", counts.first},
                      {"distinct_keys", counts.second}});
  return {{"path", stats.path.string()},
          {"entries", stats.entries},
          {"distinct_keys", stats.distinct_keys},
          {"torn_lines", stats.torn_lines},
          {"invalid_lines", stats.invalid_lines},
          {"bytes", stats.bytes},
          {"models", models}};
}

CopyReport merge_caches(const std::vector<fs::path>& inputs, const fs::path& out) {
  PLGA_CHECK(!inputs.empty(), "merge_caches needs at least one input");
  // sorted by key, so the output depends only on the entries, not on the order they were appended in
  std::map<std::string, std::string> lines;
  CopyReport report;
  for (const auto& input : inputs) {
    const fs::path file = existing_cache_file(input);
    const ScanEnd end = scan_file(file, [&](std::string_view line) {
      if (line.empty()) return;
      auto parsed = parse_cache_line(line);
      if (!parsed) {
        ++report.skipped;
        return;
      }
      if (!lines.try_emplace(std::move(parsed->key), line).second) ++report.duplicates;
    });
    if (end.tail_bytes > 0) ++report.skipped;
  }
  std::string text;
  for (const auto& [key, line] : lines) {
    text += line;
    text += '\n';
  }
  const fs::path out_file = cache_file_path(out);
  if (out_file.has_parent_path()) ensure_output_dir(out_file.parent_path());
  write_file_atomic(out_file, text);
  report.written = lines.size();
  return report;
}

}  // namespace plga::lm
