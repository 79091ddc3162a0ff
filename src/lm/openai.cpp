#include "lm/openai.hpp"

#include <curl/curl.h>

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>
#include <memory>
#include <mutex>
#include <string_view>
#include <unordered_map>
#include <utility>

#include "core/error.hpp"
#include "core/io.hpp"
#include "core/json.hpp"

namespace plga::lm {

double retry_delay_s(const OpenAiConfig& config, int retry, Rng& rng, std::optional<double> retry_after_s) {
  // draw first and always, so a Retry-After never shifts the jitter of later retries
  const double u = rng.uniform();
  const double cap = std::max(0.0, config.backoff_max_s);
  const double grown = std::max(0.0, config.backoff_initial_s) * std::ldexp(1.0, std::clamp(retry, 0, 1000));
  double delay = std::min(cap, grown) * (0.5 + 0.5 * u);
  if (retry_after_s && std::isfinite(*retry_after_s) && *retry_after_s > 0)
    delay = std::max(delay, std::min(*retry_after_s, cap));
  return delay;
}

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;

struct EasyDeleter {
  void operator()(CURL* handle) const { curl_easy_cleanup(handle); }
};
struct MultiDeleter {
  void operator()(CURLM* handle) const { curl_multi_cleanup(handle); }
};
struct SlistDeleter {
  void operator()(curl_slist* list) const { curl_slist_free_all(list); }
};
using EasyHandle = std::unique_ptr<CURL, EasyDeleter>;
using MultiHandle = std::unique_ptr<CURLM, MultiDeleter>;
using HeaderList = std::unique_ptr<curl_slist, SlistDeleter>;

void global_init() {
  static std::once_flag once;
  std::call_once(once, [] { curl_global_init(CURL_GLOBAL_DEFAULT); });
}

constexpr std::size_t kExcerptBytes = 200;

std::string trim(std::string_view text) {
  const auto first = text.find_first_not_of(" \t\r\n");
  if (first == std::string_view::npos) return "";
  const auto last = text.find_last_not_of(" \t\r\n");
  return std::string(text.substr(first, last - first + 1));
}

bool starts_with_nocase(std::string_view text, std::string_view prefix) {
  if (text.size() < prefix.size()) return false;
  for (std::size_t i = 0; i < prefix.size(); ++i) {
    const auto a = static_cast<unsigned char>(text[i]);
    const auto b = static_cast<unsigned char>(prefix[i]);
    if (std::tolower(a) != std::tolower(b)) return false;
  }
  return true;
}

// the key must not survive in anything this backend hands out, whatever a server echoes back
std::string scrub(std::string text, const std::string& secret) {
  if (secret.empty()) return text;
  for (auto pos = text.find(secret); pos != std::string::npos; pos = text.find(secret, pos + 3))
    text.replace(pos, secret.size(), "***");
  return text;
}

// a body as it may be shown: a JSON body decoded first (an echo of the key as "sk\u002d..." is the key),
// then scrubbed; a body nested too deep to decode is not shown at all, as it could hide an escaped key
std::string scrub_body(const std::string& body, const std::string& secret) {
  if (json_too_deep_at(body) != std::string::npos)
    return "(a body nested deeper than " + std::to_string(kMaxJsonDepth) + " levels, not shown)";
  const json j = json::parse(body, nullptr, false);
  if (j.is_discarded()) return scrub(body, secret);
  return scrub(j.dump(-1, ' ', false, json::error_handler_t::replace), secret);
}

// a message is one line of valid UTF-8 of bounded length: failures are dumped to JSON, which throws on
// invalid UTF-8, and shown to people
std::string excerpt(std::string_view text, std::size_t max_bytes = kExcerptBytes) {
  // every input byte gives one output byte, so a text that is too long keeps room for the "..."
  const std::size_t budget = text.size() > max_bytes ? max_bytes - 3 : max_bytes;
  std::string out;
  std::size_t i = 0;
  while (i < text.size()) {
    const std::size_t len = utf8_sequence_length(text, i);
    const std::size_t step = len == 0 ? 1 : len;
    if (out.size() + step > budget) break;
    const auto c = static_cast<unsigned char>(text[i]);
    if (len == 0)
      out += '?';
    else if (len == 1 && (c < 0x20 || c == 0x7F))
      out += ' ';
    else
      out.append(text.substr(i, len));
    i += step;
  }
  if (i < text.size()) out += "...";
  return trim(out);
}

std::string format_seconds(double s) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", s);
  return buf;
}

// Retry-After is either delta-seconds or an HTTP date
std::optional<double> parse_retry_after(std::string_view raw) {
  const std::string value = trim(raw);
  if (value.empty()) return std::nullopt;
  char* end = nullptr;
  const double seconds = std::strtod(value.c_str(), &end);
  if (end != value.c_str() && *end == '\0') {
    if (std::isfinite(seconds) && seconds >= 0) return seconds;
    return std::nullopt;
  }
  const std::time_t when = curl_getdate(value.c_str(), nullptr);
  if (when == -1) return std::nullopt;
  return std::max(0.0, std::difftime(when, std::time(nullptr)));
}

std::string request_payload(const std::string& model, const Request& request) {
  json messages = json::array();
  for (const auto& m : request.messages) messages.push_back({{"role", m.role}, {"content", m.content}});
  json j = {{"model", model},
            {"messages", std::move(messages)},
            {"temperature", request.temperature},
            {"max_tokens", request.max_tokens}};
  if (request.seed) j["seed"] = *request.seed;
  return j.dump(-1, ' ', false, json::error_handler_t::replace);
}

// loopback endpoints (llama.cpp, vLLM, tests) are never reached through a proxy from the environment
std::string no_proxy_list() {
  const char* env = std::getenv("no_proxy");
  if (env == nullptr || *env == '\0') env = std::getenv("NO_PROXY");
  const std::string user = env ? trim(env) : "";
  if (user == "*") return user;
  return (user.empty() ? "" : user + ",") + "localhost,127.0.0.1,::1";
}

// one attempt on the wire; the easy handle is declared last so it goes first, before what it points to
struct Transfer {
  std::size_t job = 0;
  HeaderList headers;
  std::string body;
  std::size_t limit = 0;
  bool too_large = false;
  std::optional<double> retry_after;
  char error[CURL_ERROR_SIZE] = {};
  CURLM* multi = nullptr;  // set while the easy handle is attached
  EasyHandle easy;

  Transfer() = default;
  Transfer(const Transfer&) = delete;
  Transfer& operator=(const Transfer&) = delete;
  ~Transfer() {
    if (multi != nullptr && easy) curl_multi_remove_handle(multi, easy.get());
  }
};

// curl callbacks must not throw: an exception through C frames is undefined
std::size_t on_body(char* data, std::size_t size, std::size_t count, void* user) {
  auto* t = static_cast<Transfer*>(user);
  const std::size_t bytes = size * count;
  if (bytes > t->limit - t->body.size()) {
    t->too_large = true;
    return 0;
  }
  try {
    t->body.append(data, bytes);
  } catch (...) {
    return 0;
  }
  return bytes;
}

std::size_t on_header(char* data, std::size_t size, std::size_t count, void* user) {
  auto* t = static_cast<Transfer*>(user);
  const std::size_t bytes = size * count;
  const std::string_view line(data, bytes);
  try {
    // a status line starts a new response (after a 100 Continue): forget the previous one's headers
    if (line.substr(0, 5) == "HTTP/")
      t->retry_after.reset();
    else if (starts_with_nocase(line, "retry-after:"))
      t->retry_after = parse_retry_after(line.substr(12));
  } catch (...) {
    return 0;
  }
  return bytes;
}

struct Job {
  std::string payload;
  Rng jitter;
  int attempts = 0;
  bool in_flight = false;
  Clock::time_point due{};
  Clock::time_point started{};
  std::optional<Outcome> outcome;
};

struct Attempt {
  std::optional<Reply> reply;
  Failure failure;
  bool retryable = false;
  std::optional<double> retry_after;
};

// one complete_all: the jobs (distinct requests), the transfers on the wire and the multi handle
class Driver {
 public:
  Driver(std::string backend, const OpenAiConfig& config, const std::string& url, const std::string& shown_url,
         const std::string& key, const std::string& no_proxy)
      : backend_(std::move(backend)),
        config_(config),
        url_(url),
        shown_url_(shown_url),
        key_(key),
        no_proxy_(no_proxy) {}
  Driver(const Driver&) = delete;
  Driver& operator=(const Driver&) = delete;
  ~Driver() { transfers_.clear(); }  // detach every easy handle before the multi handle goes

  std::vector<Outcome> run(const std::vector<Request>& requests);

 private:
  void drive();
  void start(std::size_t index);
  void finish(CURL* handle, CURLcode code);
  Attempt classify(Transfer& t, CURLcode code) const;
  Attempt parse_reply(const std::string& body) const;
  void settle(Job& job, Outcome outcome);
  Failure make_failure(std::string kind, std::string message, int status = 0) const;

  const std::string backend_;
  const OpenAiConfig& config_;
  const std::string& url_;
  const std::string& shown_url_;  // url_ without user:password@ or ?query: what messages may show
  const std::string& key_;
  const std::string& no_proxy_;
  MultiHandle multi_;
  std::vector<Job> jobs_;
  std::map<CURL*, std::unique_ptr<Transfer>> transfers_;
  std::size_t remaining_ = 0;
};

Failure Driver::make_failure(std::string kind, std::string message, int status) const {
  return Failure{std::move(kind), excerpt(scrub(std::move(message), key_), 400), status, 0};
}

std::vector<Outcome> Driver::run(const std::vector<Request>& requests) {
  std::vector<Outcome> out(requests.size());
  constexpr auto none = static_cast<std::size_t>(-1);
  std::vector<std::size_t> job_of(requests.size(), none);
  std::unordered_map<std::string, std::size_t> by_key;
  for (std::size_t i = 0; i < requests.size(); ++i) {
    std::string key;
    try {
      key = cache_key(backend_, config_.model, requests[i]);
    } catch (const json::exception& e) {
      out[i] = Outcome::failed(make_failure("request", std::string("the request cannot be encoded: ") + e.what()));
      continue;
    }
    const auto [it, fresh] = by_key.emplace(key, jobs_.size());
    if (fresh) {
      // each distinct request jitters from its own sub-stream: delays do not depend on completion order
      jobs_.push_back(Job{request_payload(config_.model, requests[i]),
                          Rng(config_.jitter_seed).fork(key),
                          0,
                          false,
                          {},
                          {},
                          std::nullopt});
    }
    job_of[i] = it->second;
  }
  drive();
  for (std::size_t i = 0; i < requests.size(); ++i)
    if (job_of[i] != none) out[i] = *jobs_[job_of[i]].outcome;
  return out;
}

void Driver::settle(Job& job, Outcome outcome) {
  job.outcome = std::move(outcome);
  --remaining_;
}

void Driver::drive() {
  remaining_ = jobs_.size();
  if (remaining_ == 0) return;
  multi_.reset(curl_multi_init());
  if (!multi_) {
    for (auto& job : jobs_) settle(job, Outcome::failed(make_failure("connection", "curl_multi_init failed")));
    return;
  }
  const auto max_in_flight = static_cast<std::size_t>(std::max(1, config_.max_in_flight));
  while (remaining_ > 0) {
    const auto now = Clock::now();
    for (std::size_t i = 0; i < jobs_.size() && transfers_.size() < max_in_flight; ++i) {
      const Job& job = jobs_[i];
      if (!job.outcome && !job.in_flight && job.due <= now) start(i);
    }
    int running = 0;
    curl_multi_perform(multi_.get(), &running);
    int queued = 0;
    while (CURLMsg* msg = curl_multi_info_read(multi_.get(), &queued)) {
      if (msg->msg != CURLMSG_DONE) continue;
      // the message dies with the handle: copy what is needed first
      CURL* handle = msg->easy_handle;
      const CURLcode code = msg->data.result;
      finish(handle, code);
    }
    if (remaining_ == 0) break;

    // sleep until a socket is ready, a curl timer fires or a retry falls due, whichever is first
    int timeout_ms = 1000;
    if (transfers_.size() < max_in_flight) {
      const auto later = Clock::now();
      for (const auto& job : jobs_) {
        if (job.outcome || job.in_flight) continue;
        const auto wait = std::chrono::ceil<std::chrono::milliseconds>(job.due - later).count();
        timeout_ms = std::min(timeout_ms, static_cast<int>(std::max<decltype(wait)>(0, wait)));
      }
    }
    if (timeout_ms > 0) curl_multi_poll(multi_.get(), nullptr, 0, timeout_ms, nullptr);
  }
}

void Driver::start(std::size_t index) {
  Job& job = jobs_[index];
  if (job.attempts == 0) job.started = Clock::now();
  ++job.attempts;
  auto t = std::make_unique<Transfer>();
  t->job = index;
  t->limit = config_.max_reply_bytes;
  t->easy.reset(curl_easy_init());
  if (!t->easy) {
    Failure f = make_failure("connection", "curl_easy_init failed");
    f.attempts = job.attempts;
    settle(job, Outcome::failed(std::move(f)));
    return;
  }
  curl_slist* list = nullptr;
  const auto add = [&](const std::string& header) {
    if (curl_slist* grown = curl_slist_append(list, header.c_str())) list = grown;
  };
  add("Content-Type: application/json");
  add("Accept: application/json");
  add("Expect:");  // no 100-continue round trip before the body
  if (!key_.empty()) add("Authorization: Bearer " + key_);
  t->headers.reset(list);

  const auto ms = [](double s) { return static_cast<long>(std::max(1.0, std::ceil(s * 1000.0))); };
  CURL* h = t->easy.get();
  curl_easy_setopt(h, CURLOPT_URL, url_.c_str());
  curl_easy_setopt(h, CURLOPT_PROTOCOLS_STR, "http,https");
  curl_easy_setopt(h, CURLOPT_NOPROXY, no_proxy_.c_str());
  curl_easy_setopt(h, CURLOPT_POST, 1L);
  curl_easy_setopt(h, CURLOPT_POSTFIELDS, job.payload.data());
  curl_easy_setopt(h, CURLOPT_POSTFIELDSIZE_LARGE, static_cast<curl_off_t>(job.payload.size()));
  curl_easy_setopt(h, CURLOPT_HTTPHEADER, t->headers.get());
  curl_easy_setopt(h, CURLOPT_USERAGENT, "plga-bench");
  curl_easy_setopt(h, CURLOPT_ACCEPT_ENCODING, "");
  curl_easy_setopt(h, CURLOPT_NOSIGNAL, 1L);
  curl_easy_setopt(h, CURLOPT_CONNECTTIMEOUT_MS, ms(config_.connect_timeout_s));
  curl_easy_setopt(h, CURLOPT_TIMEOUT_MS, ms(config_.request_timeout_s));
  curl_easy_setopt(h, CURLOPT_MAXFILESIZE_LARGE, static_cast<curl_off_t>(config_.max_reply_bytes));
  curl_easy_setopt(h, CURLOPT_WRITEFUNCTION, &on_body);
  curl_easy_setopt(h, CURLOPT_WRITEDATA, t.get());
  curl_easy_setopt(h, CURLOPT_HEADERFUNCTION, &on_header);
  curl_easy_setopt(h, CURLOPT_HEADERDATA, t.get());
  curl_easy_setopt(h, CURLOPT_ERRORBUFFER, t->error);

  if (curl_multi_add_handle(multi_.get(), h) != CURLM_OK) {
    Failure f = make_failure("connection", "curl_multi_add_handle failed");
    f.attempts = job.attempts;
    settle(job, Outcome::failed(std::move(f)));
    return;
  }
  t->multi = multi_.get();
  job.in_flight = true;
  transfers_.emplace(h, std::move(t));
}

void Driver::finish(CURL* handle, CURLcode code) {
  auto node = transfers_.extract(handle);
  if (node.empty()) return;
  Transfer& t = *node.mapped();
  Job& job = jobs_[t.job];
  job.in_flight = false;
  Attempt attempt = classify(t, code);
  node.mapped().reset();  // detach and free the handle now, not at the end of the run

  const auto now = Clock::now();
  if (attempt.reply) {
    Reply reply = std::move(*attempt.reply);
    reply.latency_ms = std::chrono::duration<double, std::milli>(now - job.started).count();
    reply.attempts = job.attempts;
    settle(job, Outcome::success(std::move(reply)));
    return;
  }
  if (attempt.retryable && job.attempts <= config_.max_retries) {
    const double delay = retry_delay_s(config_, job.attempts - 1, job.jitter, attempt.retry_after);
    job.due = now + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(delay));
    return;
  }
  Failure f = std::move(attempt.failure);
  f.attempts = job.attempts;
  if (job.attempts > 1) f.message += " (after " + std::to_string(job.attempts) + " attempts)";
  settle(job, Outcome::failed(std::move(f)));
}

Attempt Driver::classify(Transfer& t, CURLcode code) const {
  long status_long = 0;
  curl_easy_getinfo(t.easy.get(), CURLINFO_RESPONSE_CODE, &status_long);
  const int status = static_cast<int>(status_long);
  const std::string detail = t.error[0] != '\0' ? std::string(t.error) : std::string(curl_easy_strerror(code));
  Attempt a;
  const auto fail = [&](const char* kind, const std::string& message, bool retryable) {
    a.failure = make_failure(kind, message, status);
    a.retryable = retryable;
    return a;
  };
  switch (code) {
    case CURLE_OK: break;
    case CURLE_FILESIZE_EXCEEDED:
    case CURLE_WRITE_ERROR:
      if (code == CURLE_FILESIZE_EXCEEDED || t.too_large)
        return fail("too_large",
                    "the reply from " + shown_url_ +
                        " is larger than max_reply_bytes = " + std::to_string(config_.max_reply_bytes) + " bytes",
                    false);
      return fail("connection", "cannot store the reply from " + shown_url_ + ": " + detail, false);
    case CURLE_OPERATION_TIMEDOUT:
      return fail("timeout",
                  "no complete reply from " + shown_url_ +
                      " within request_timeout_s = " + format_seconds(config_.request_timeout_s) +
                      " s (connect_timeout_s = " + format_seconds(config_.connect_timeout_s) + " s): " + detail,
                  true);
    case CURLE_COULDNT_RESOLVE_HOST:
    case CURLE_COULDNT_RESOLVE_PROXY:
    case CURLE_COULDNT_CONNECT:
    case CURLE_SEND_ERROR:
    case CURLE_RECV_ERROR:
    case CURLE_GOT_NOTHING:
    case CURLE_SSL_CONNECT_ERROR:
    case CURLE_HTTP2:
    case CURLE_HTTP2_STREAM: return fail("connection", "cannot reach " + shown_url_ + ": " + detail, true);
    case CURLE_PARTIAL_FILE:
      return fail("body",
                  "the reply from " + shown_url_ + " was truncated (" + std::to_string(t.body.size()) +
                      " bytes arrived, fewer than announced): " + detail,
                  false);
    default: return fail("connection", "request to " + shown_url_ + " failed: " + detail, false);
  }

  if (status >= 200 && status < 300) return parse_reply(t.body);
  const std::string body = excerpt(scrub_body(t.body, key_));
  const bool retryable = status == 429 || (status >= 500 && status < 600);
  if (status == 429 || status == 503) a.retry_after = t.retry_after;
  return fail("http",
              "HTTP " + std::to_string(status) + " from " + shown_url_ + ": " + (body.empty() ? "(empty body)" : body),
              retryable);
}

Attempt Driver::parse_reply(const std::string& body) const {
  Attempt a;
  ChatReply read = read_chat_reply(body, key_, config_.model);
  if (read.reply)
    a.reply = std::move(*read.reply);
  else
    a.failure = make_failure("body", "the reply from " + shown_url_ + " " + read.error, 200);
  return a;
}

// a URL for messages: credentials (user:password@) and the query (?api-key=...) removed
}  // namespace

std::string url_without_credentials(const std::string& url) {
  std::string out = url.substr(0, url.find_first_of("?#"));
  const auto scheme = out.find("://");
  const auto start = scheme == std::string::npos ? 0 : scheme + 3;
  const auto at = out.find('@', start);
  const auto slash = out.find('/', start);
  if (at != std::string::npos && (slash == std::string::npos || at < slash)) out.erase(start, at + 1 - start);
  return out;
}

ChatReply read_chat_reply(const std::string& body, const std::string& secret, const std::string& default_model) {
  ChatReply out;
  // dumped, copied and compared recursively below: the depth is bounded before anything is parsed
  if (json_too_deep_at(body) != std::string::npos) return out.error = "is " + json_too_deep_message(), out;
  const std::string shown = excerpt(scrub_body(body, secret));
  const json j = json::parse(body, nullptr, false);
  if (j.is_discarded()) return out.error = "is not JSON: " + (shown.empty() ? "(empty body)" : shown), out;
  if (!j.is_object() || !j.contains("choices") || !j["choices"].is_array())
    return out.error = "has no 'choices' list: " + shown, out;
  const json& choices = j["choices"];
  if (choices.empty()) return out.error = "has an empty 'choices' list: " + shown, out;
  const json& first = choices[0];
  if (!first.is_object() || !first.contains("message") || !first["message"].is_object() ||
      !first["message"].contains("content") || !first["message"]["content"].is_string())
    return out.error = "has no string choices[0].message.content: " + shown, out;

  Reply r;
  r.text = scrub(first["message"]["content"].get<std::string>(), secret);
  if (j.contains("usage") && j["usage"].is_object()) {
    const json& usage = j["usage"];
    const auto count = [&](const char* field) {
      return usage.contains(field) && usage[field].is_number_integer() ? usage[field].get<int>() : 0;
    };
    r.usage.prompt_tokens = count("prompt_tokens");
    r.usage.completion_tokens = count("completion_tokens");
  }
  r.model =
      j.contains("model") && j["model"].is_string() ? scrub(j["model"].get<std::string>(), secret) : default_model;
  if (j.contains("system_fingerprint") && j["system_fingerprint"].is_string())
    r.system_fingerprint = scrub(j["system_fingerprint"].get<std::string>(), secret);
  out.reply = std::move(r);
  return out;
}

OpenAiModel::OpenAiModel(OpenAiConfig config) : config_(std::move(config)) {
  const auto bad = [](const std::string& field, const std::string& why) {
    throw UserError("openai backend: field '" + field + "' " + why);
  };
  const auto positive = [&](const char* field, double v) {
    if (!(std::isfinite(v) && v > 0)) bad(field, "must be a positive number of seconds, got " + format_seconds(v));
  };
  const auto non_negative = [&](const char* field, double v) {
    if (!(std::isfinite(v) && v >= 0)) bad(field, "must be a number of seconds >= 0, got " + format_seconds(v));
  };
  const auto& url = config_.base_url;
  if (url.rfind("http://", 0) != 0 && url.rfind("https://", 0) != 0)
    bad("base_url", "must start with http:// or https://, got '" + excerpt(url_without_credentials(url)) + "'");
  if (config_.model.empty()) bad("model", "must not be empty");
  positive("connect_timeout_s", config_.connect_timeout_s);
  positive("request_timeout_s", config_.request_timeout_s);
  non_negative("backoff_initial_s", config_.backoff_initial_s);
  non_negative("backoff_max_s", config_.backoff_max_s);
  if (config_.max_retries < 0) bad("max_retries", "must be >= 0, got " + std::to_string(config_.max_retries));
  if (config_.max_in_flight < 1) bad("max_in_flight", "must be >= 1, got " + std::to_string(config_.max_in_flight));
  if (config_.max_reply_bytes < 1) bad("max_reply_bytes", "must be >= 1");

  // the route goes before any query or fragment: ".../v1?api-version=x" -> ".../v1/chat/completions?api-version=x"
  const auto tail = url.find_first_of("?#");
  url_ = url.substr(0, tail);
  while (!url_.empty() && url_.back() == '/') url_.pop_back();
  url_ += "/chat/completions";
  if (tail != std::string::npos) url_ += url.substr(tail);
  shown_url_ = url_without_credentials(url_);

  if (!config_.api_key_env.empty()) {
    if (const char* value = std::getenv(config_.api_key_env.c_str())) api_key_ = trim(value);
  }
  // a control character in the key would let it split the header: refuse, without showing it
  for (const char c : api_key_)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F)
      bad("api_key_env", "names a variable ('" + config_.api_key_env + "') whose key holds control characters");
  no_proxy_ = no_proxy_list();
  global_init();
}

Outcome OpenAiModel::complete(const Request& request) { return complete_all({request}).front(); }

std::vector<Outcome> OpenAiModel::complete_all(const std::vector<Request>& requests) {
  Driver driver(backend(), config_, url_, shown_url_, api_key_, no_proxy_);
  return driver.run(requests);
}

}  // namespace plga::lm
