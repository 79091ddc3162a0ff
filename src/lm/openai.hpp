#pragma once
// The `openai` backend: any OpenAI-compatible chat-completions endpoint (OpenAI, vLLM, llama.cpp server,
// Ollama) over libcurl. Many requests overlap on one curl multi handle, identical ones are sent once, and
// retries wait on a timer instead of blocking the other transfers. The API key is read once from the
// environment and goes into the Authorization header and nowhere else: every text that leaves this
// backend (Reply fields, Failure messages) has it replaced by "***".
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/rng.hpp"
#include "lm/language_model.hpp"

namespace plga::lm {

/// `url` as it may be stored and shown: without user:password@ and without the query and fragment (where
/// keys travel, e.g. ?api-key=). Records, caches, reports and messages only ever hold this form.
std::string url_without_credentials(const std::string& url);

/// A chat-completions reply body, read: the reply (its text and model scrubbed of `secret`), or why it
/// cannot be read ("is not JSON: ...", one line, scrubbed).
struct ChatReply {
  std::optional<Reply> reply;
  std::string error;
};
ChatReply read_chat_reply(const std::string& body, const std::string& secret, const std::string& default_model);

/// Where and how to reach the endpoint. The constructor of OpenAiModel checks the values and throws
/// plga::UserError naming the field when one is out of range.
struct OpenAiConfig {
  /// Endpoint root without the route; requests go to `{base_url}/chat/completions`, the route inserted
  /// before any query (?api-version=...). http or https only.
  /// e.g. "http://127.0.0.1:8080/v1" for a llama.cpp server.
  std::string base_url = "https://api.openai.com/v1";
  /// Model name sent in every request and part of every cache key. Not empty.
  std::string model = "gpt-4";
  /// Name of the environment variable holding the API key, read once at construction. A missing or
  /// empty variable means no Authorization header (local servers need none).
  std::string api_key_env = "OPENAI_API_KEY";
  /// Seconds allowed for name resolution and the TCP/TLS connect of one attempt; > 0.
  double connect_timeout_s = 10;
  /// Seconds allowed for one whole attempt (connect, send, receive); > 0. With the retries and their
  /// backoff, a server that never answers costs one request at most about 4 x 60 + 7 s.
  double request_timeout_s = 60;
  /// Retries after the first attempt on 429, 5xx, timeouts and connection errors; >= 0.
  int max_retries = 3;
  /// Seconds before the first retry; doubled for each further retry; >= 0.
  double backoff_initial_s = 1.0;
  /// Seconds: upper bound of any retry delay, Retry-After included; >= 0.
  double backoff_max_s = 60.0;
  /// Transfers on the wire at once in complete_all; >= 1.
  int max_in_flight = 4;
  /// Bytes: a reply body (after decompression) longer than this aborts the transfer ("too_large"); >= 1.
  std::size_t max_reply_bytes = 4 << 20;
  /// Seed of the jitter of retry delays. Each distinct request draws from its own sub-stream of it, so
  /// delays do not depend on the order in which transfers finish.
  std::uint64_t jitter_seed = 0;
};

/// Seconds to wait before retry number `retry` (0 for the first retry):
/// min(backoff_max_s, backoff_initial_s * 2^retry) * (0.5 + 0.5 * u), u = rng.uniform() (always drawn once).
/// A Retry-After of `retry_after_s` seconds raises the delay to at least min(retry_after_s, backoff_max_s).
double retry_delay_s(const OpenAiConfig& config, int retry, Rng& rng, std::optional<double> retry_after_s);

/// OpenAI-compatible chat completions. Thread-safe: calls share nothing mutable, each complete_all drives
/// its own curl multi handle.
class OpenAiModel : public LanguageModel {
 public:
  explicit OpenAiModel(OpenAiConfig config);

  std::string backend() const override { return "openai"; }
  std::string model() const override { return config_.model; }
  const OpenAiConfig& config() const { return config_; }

  /// complete_all({request})[0].
  Outcome complete(const Request& request) override;
  /// Up to max_in_flight transfers at once; requests with the same cache key are sent once and share the
  /// reply. Results are in input order. Reply::latency_ms is the wall time from the first attempt's start
  /// to the answer, retry waits included; Reply::attempts and Failure::attempts count HTTP attempts.
  std::vector<Outcome> complete_all(const std::vector<Request>& requests) override;

 private:
  OpenAiConfig config_;
  std::string url_;
  std::string shown_url_;  // url_ as messages may show it: no credentials, no query
  std::string api_key_;    // secret: only ever copied into the Authorization header
  std::string no_proxy_;
};

}  // namespace plga::lm
