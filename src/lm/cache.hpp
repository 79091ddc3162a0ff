#pragma once
// The on-disk response cache: one append-only JSONL file shared by every process of a sweep, and
// CachedModel, a LanguageModel that answers from it and asks the model it wraps only for what is missing.
//
// File format (one entry per line, each line ends with '\n'):
//   {"backend":"offline","key":"<64 hex>","model":"m","reply":{...},"request":{...},"sha256":"<64 hex>"}
// - key:     lm::cache_key(backend, model, request), SHA-256 of the canonical request JSON
// - request: lm::to_json(request): messages and sampling parameters only, never an API key or a URL
// - reply:   lm::to_json(reply) with from_cache false and cache_key ""
// - sha256:  SHA-256 of the line's payload, i.e. the bytes of the line before `,"sha256":` followed by '}'
//            (the compact JSON of the other five fields, keys sorted)
// A line that does not end in '\n', is not JSON or fails its checksum (a write cut short by kill -9, a
// hand edit) is skipped on load; nothing before it is lost. The first valid entry for a key wins.
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <utility>
#include <vector>

#include <nlohmann/json.hpp>

#include "lm/language_model.hpp"

namespace plga::lm {

/// How CachedModel uses its cache.
enum class CacheMode {
  read_write,  ///< hits come from the cache; misses ask the inner model and ok replies are stored
  replay,      ///< hits come from the cache; a miss is a failed Outcome of kind "cache_miss"; never writes
  off,         ///< every request goes to the inner model; the cache file is not touched
};

/// "read_write", "replay" or "off"; a UserError lists the allowed values for anything else.
CacheMode parse_cache_mode(const std::string& text);
std::string to_string(CacheMode mode);

/// The cache file for a path: an existing directory, or a path ending in '/', means `path/cache.jsonl`;
/// anything else is the file itself (e.g. results/lm/cache.jsonl).
std::filesystem::path cache_file_path(const std::filesystem::path& path);

/// One cache entry, as CachedModel stores it.
struct CacheEntry {
  std::string key;  ///< cache_key(backend, model, request)
  std::string backend;
  std::string model;
  Request request;
  Reply reply;  ///< stored with from_cache false and cache_key ""
};

/// One line of the file (with its '\n') for `entry`, checksum included.
std::string cache_line(const CacheEntry& entry);

/// What a valid line holds; the request is skipped unless asked for (a loaded cache keeps no prompts).
struct CacheLine {
  std::string key;
  std::string backend;
  std::string model;
  Reply reply;
  std::optional<nlohmann::json> request;  ///< only when parse_cache_line(..., true)
};

/// Parse and check one line (without its '\n'); nullopt if it is not JSON, nests deeper than kMaxJsonDepth
/// (core/json.hpp), fails the checksum or lacks a field. Never throws.
std::optional<CacheLine> parse_cache_line(std::string_view line, bool with_request = false);

/// The append-only store behind CachedModel. Loading reads the file once into a key -> reply map; entries
/// other processes append later are read by refresh(). Appends open the file with O_APPEND, hold
/// flock(LOCK_EX) and write each entry with one write() call; reads hold flock(LOCK_SH), so a reader never
/// sees half of another process's line. Safe to use from several processes at once (also after fork(): a
/// child reopens the file so its locks are its own). Not thread-safe: one ResponseCache per thread.
/// I/O errors (cannot create, read or write the file) are UserErrors naming the file.
class ResponseCache {
 public:
  enum class Access {
    read_only,   ///< the file must exist; never written
    read_write,  ///< the file (and its directory) is created if missing
  };

  /// Open and load `path` (see cache_file_path for directories).
  ResponseCache(const std::filesystem::path& path, Access access);
  ~ResponseCache();
  ResponseCache(const ResponseCache&) = delete;
  ResponseCache& operator=(const ResponseCache&) = delete;
  ResponseCache(ResponseCache&&) noexcept;
  ResponseCache& operator=(ResponseCache&&) noexcept;

  /// The stored reply for `key` among the entries read so far, or nullptr.
  const Reply* find(const std::string& key) const;
  /// Read the entries appended (by any process) since the last read.
  void refresh();
  /// Append entries whose keys the file does not hold yet, under one exclusive lock, one write() per entry
  /// (a file ending in a torn line gets a '\n' first). Per entry: nullopt when it was appended, or the reply
  /// the file already holds for its key (stored first by another process: the file is the source of truth).
  std::vector<std::optional<Reply>> store(const std::vector<CacheEntry>& entries);

  const std::filesystem::path& path() const { return path_; }
  /// Distinct keys loaded.
  std::size_t size() const { return replies_.size(); }
  /// Valid lines read (duplicates of a key included).
  std::size_t entries() const { return entries_; }
  /// 1 when the file ends in an unterminated line (a write cut short), else 0.
  std::size_t torn_lines() const { return torn_; }
  /// Complete lines skipped: not JSON, bad checksum, missing fields (an earlier torn line counts here once a
  /// later append has ended it with '\n').
  std::size_t invalid_lines() const { return invalid_; }

 private:
  class Fd;
  std::unique_ptr<Fd> open_file() const;
  void reopen_if_stale();
  void read_new_lines(int fd);  // caller holds a lock
  void clear();

  std::filesystem::path path_;
  Access access_;
  std::unique_ptr<Fd> fd_;
  std::unordered_map<std::string, Reply> replies_;
  std::uint64_t offset_ = 0;      // bytes read so far, always just after a '\n'
  std::uint64_t tail_bytes_ = 0;  // bytes after offset_ at the last read: an unterminated line
  std::size_t entries_ = 0;
  std::size_t torn_ = 0;
  std::size_t invalid_ = 0;
};

/// A LanguageModel answering from a ResponseCache and asking the model it owns for misses.
/// backend() and model() are the inner model's, so a CachedModel is a drop-in replacement. Replies served
/// from the cache have from_cache true, latency_ms 0 and cache_key set; replies the inner model produced
/// have from_cache false and cache_key set. Failed inner Outcomes are returned as they are and never stored.
/// Not thread-safe; concurrency comes from the inner model's complete_all.
class CachedModel : public LanguageModel {
 public:
  /// Counts since construction.
  struct Counters {
    std::size_t hits = 0;    ///< requests served from the cache
    std::size_t misses = 0;  ///< requests sent to the inner model (replay: requests that failed as cache_miss)
    std::size_t stored = 0;  ///< entries appended to the file
  };

  /// Owns `inner`. `cache` is a file or directory (see cache_file_path); in replay mode it must exist, in
  /// off mode it is not opened.
  CachedModel(std::unique_ptr<LanguageModel> inner, const std::filesystem::path& cache,
              CacheMode mode = CacheMode::read_write);

  std::string backend() const override { return inner_->backend(); }
  std::string model() const override { return inner_->model(); }
  Outcome complete(const Request& request) override;
  /// Hits are served from the cache; all misses (each distinct key once) go to the inner model in one
  /// complete_all call, so a batching backend overlaps them; results come back in request order.
  std::vector<Outcome> complete_all(const std::vector<Request>& requests) override;

  CacheMode mode() const { return mode_; }
  LanguageModel& inner() { return *inner_; }
  /// The store, or nullptr in off mode.
  const ResponseCache* cache() const { return cache_ ? &*cache_ : nullptr; }
  const Counters& counters() const { return counters_; }

 private:
  std::unique_ptr<LanguageModel> inner_;
  CacheMode mode_;
  std::optional<ResponseCache> cache_;
  Counters counters_;
};

/// What a cache file holds, for `plga-bench cache stats`.
struct CacheStats {
  std::filesystem::path path;
  std::size_t entries = 0;        ///< valid lines
  std::size_t distinct_keys = 0;  ///< distinct keys among them
  std::size_t torn_lines = 0;     ///< 1 if the file ends in an unterminated line
  std::size_t invalid_lines = 0;  ///< complete lines that are not valid entries
  std::uintmax_t bytes = 0;       ///< file size
  /// (backend, model) -> {entries, distinct keys}
  std::map<std::pair<std::string, std::string>, std::pair<std::size_t, std::size_t>> per_model;
};

/// Read a cache file (or directory, see cache_file_path); a UserError names a missing or unreadable file.
CacheStats cache_stats(const std::filesystem::path& path);
nlohmann::json to_json(const CacheStats& stats);

/// What an export or a merge wrote.
struct CopyReport {
  std::size_t written = 0;     ///< entries in the output
  std::size_t duplicates = 0;  ///< valid entries dropped because an earlier one had the key
  std::size_t skipped = 0;     ///< torn and invalid lines dropped
};

/// Write the valid entries of `inputs` to `out`: one line per key (first occurrence wins, inputs in order),
/// sorted by key, written atomically (temporary file and rename). `out` may be one of the inputs, but must
/// not be a cache that other processes are appending to. UserError for a missing input or unwritable out.
CopyReport merge_caches(const std::vector<std::filesystem::path>& inputs, const std::filesystem::path& out);

}  // namespace plga::lm
