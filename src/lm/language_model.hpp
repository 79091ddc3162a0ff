#pragma once
// The LanguageModel interface: chat messages and sampling parameters in, text out. A backend sees nothing
// but the messages; only the `oracle` backend reads a scenario's ground truth, and it says so in its name.
// Failures of the model side (network, HTTP, bodies) come back as a failed Outcome, never as an exception,
// so a sweep records them and goes on.
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

namespace plga::lm {

struct Message {
  std::string role;  ///< "system", "user" or "assistant"
  std::string content;
};

struct Request {
  std::vector<Message> messages;
  double temperature = 0.0;          ///< the paper used 0
  std::optional<std::int64_t> seed;  ///< sampling seed, for backends that take one
  int max_tokens = 1024;
  std::string template_version;  ///< version of the prompt template that built the messages
};

struct Usage {
  int prompt_tokens = 0;
  int completion_tokens = 0;
};

struct Reply {
  std::string text;
  Usage usage;
  std::string model;               ///< the model that answered, as the backend reports it
  std::string system_fingerprint;  ///< OpenAI's backend fingerprint, "" if none
  double latency_ms = 0.0;         ///< wall time of the call (0 for a cache hit); never part of a cache key
  int attempts = 1;                ///< HTTP attempts it took, retries included
  bool from_cache = false;
  std::string cache_key;  ///< set by CachedModel
};

/// Why a call failed, in words safe to record: never an API key, never a header.
struct Failure {
  std::string kind;     ///< "connection", "timeout", "http", "body", "too_large", "cache_miss", "parse", ...
  std::string message;  ///< one line for people
  int http_status = 0;  ///< the last HTTP status, 0 if none
  int attempts = 0;
};

struct Outcome {
  std::optional<Reply> reply;
  Failure failure;  ///< meaningful when !ok()
  bool ok() const { return reply.has_value(); }
  static Outcome success(Reply r) { return Outcome{std::move(r), {}}; }
  static Outcome failed(Failure f) { return Outcome{std::nullopt, std::move(f)}; }
};

class LanguageModel {
 public:
  virtual ~LanguageModel() = default;
  /// "openai", "offline", "oracle", ...: the backend family, part of every cache key.
  virtual std::string backend() const = 0;
  /// The model name, e.g. "gpt-4" or "offline-wordnet-glove-1"; part of every cache key.
  virtual std::string model() const = 0;
  /// One request. Backend failures are a failed Outcome, not an exception.
  virtual Outcome complete(const Request& request) = 0;
  /// Several requests, results in the same order. Backends that can overlap calls do; the default runs
  /// them one after another.
  virtual std::vector<Outcome> complete_all(const std::vector<Request>& requests);
};

/// The canonical JSON of a request (keys sorted by nlohmann's std::map): what a cache key hashes.
nlohmann::json canonical_json(const std::string& backend, const std::string& model, const Request& request);
/// SHA-256 (hex) of the canonical JSON: equal keys mean the same question to the same model.
std::string cache_key(const std::string& backend, const std::string& model, const Request& request);

nlohmann::json to_json(const Request& request);
nlohmann::json to_json(const Reply& reply);
nlohmann::json to_json(const Failure& failure);
Reply reply_from_json(const nlohmann::json& j);

}  // namespace plga::lm
