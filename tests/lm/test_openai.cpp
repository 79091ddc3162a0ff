#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdlib>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "core/rng.hpp"
#include "lm/backends.hpp"
#include "lm/http_server.hpp"
#include "lm/openai.hpp"
#include "support.hpp"

using nlohmann::json;
using plga::lm::OpenAiConfig;
using plga::lm::OpenAiModel;
using plga::lm::Outcome;
using plga::lm::Request;
using plga::test::HttpRequest;
using plga::test::HttpResponse;
using plga::test::HttpServer;

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) { return std::chrono::duration<double>(Clock::now() - start).count(); }

Request question(const std::string& text) {
  Request r;
  r.messages = {{"system", "You are a robot."}, {"user", text}};
  r.max_tokens = 77;
  r.template_version = "abstraction-1";
  return r;
}

std::string completion(const std::string& text, const std::string& model = "test-model-0613",
                       const std::string& fingerprint = "fp_abc123") {
  return json{
      {"id", "chatcmpl-1"},
      {"object", "chat.completion"},
      {"model", model},
      {"system_fingerprint", fingerprint},
      {"choices",
       json::array(
           {{{"index", 0}, {"message", {{"role", "assistant"}, {"content", text}}}, {"finish_reason", "stop"}}})},
      {"usage", {{"prompt_tokens", 12}, {"completion_tokens", 3}, {"total_tokens", 15}}}}
      .dump();
}

HttpResponse ok(const std::string& text) { return HttpResponse{200, {}, completion(text)}; }

// fast retries and an unset key variable, so no test waits on default back-offs or sends a real key
OpenAiConfig local_config(const HttpServer& server) {
  OpenAiConfig c;
  c.base_url = server.url("/v1");
  c.model = "test-model";
  c.api_key_env = "PLGA_TEST_OPENAI_UNSET_KEY";
  c.connect_timeout_s = 5;
  c.request_timeout_s = 5;
  c.backoff_initial_s = 0.01;
  c.backoff_max_s = 0.05;
  return c;
}

std::string last_user_text(const HttpRequest& r) {
  return json::parse(r.body).at("messages").back().at("content").get<std::string>();
}

}  // namespace

TEST_CASE("openai: a normal reply is parsed and the request carries the question") {
  ::unsetenv("PLGA_TEST_OPENAI_UNSET_KEY");
  HttpServer server;
  server.push(ok("ripe tomatoes only"));
  server.push(ok("second"));
  OpenAiModel lm(local_config(server));
  REQUIRE(lm.backend() == "openai");
  REQUIRE(lm.model() == "test-model");

  Request seeded = question("bring me a tomato");
  seeded.seed = 5;
  const Outcome out = lm.complete(seeded);
  REQUIRE(out.ok());
  const auto& reply = *out.reply;
  CHECK(reply.text == "ripe tomatoes only");
  CHECK(reply.usage.prompt_tokens == 12);
  CHECK(reply.usage.completion_tokens == 3);
  CHECK(reply.system_fingerprint == "fp_abc123");
  CHECK(reply.model == "test-model-0613");
  CHECK(reply.attempts == 1);
  CHECK(reply.latency_ms > 0);
  CHECK_FALSE(reply.from_cache);

  REQUIRE(lm.complete(question("bring me a peach")).ok());
  const auto seen = server.requests();
  REQUIRE(seen.size() == 2);
  CHECK(seen[0].method == "POST");
  CHECK(seen[0].path == "/v1/chat/completions");
  CHECK(seen[0].header("content-type") == "application/json");
  CHECK_FALSE(seen[0].header("authorization").has_value());  // no key: nothing to send
  const json body = json::parse(seen[0].body);
  CHECK(body.at("model") == "test-model");
  CHECK(body.at("messages") == json::array({{{"role", "system"}, {"content", "You are a robot."}},
                                            {{"role", "user"}, {"content", "bring me a tomato"}}}));
  CHECK(body.at("temperature") == 0);
  CHECK(body.at("max_tokens") == 77);
  CHECK(body.at("seed") == 5);
  CHECK_FALSE(body.contains("template_version"));
  CHECK_FALSE(json::parse(seen[1].body).contains("seed"));  // only sent when set
}

TEST_CASE("openai: a bad configuration is refused with the field named") {
  OpenAiConfig c;
  c.base_url = "ftp://example.org/v1";
  REQUIRE_THROWS_WITH(OpenAiModel(c), Catch::Contains("base_url") && Catch::Contains("http://"));
  c = OpenAiConfig{};
  c.max_in_flight = 0;
  REQUIRE_THROWS_WITH(OpenAiModel(c), Catch::Contains("max_in_flight"));
  c = OpenAiConfig{};
  c.request_timeout_s = 0;
  REQUIRE_THROWS_AS(OpenAiModel(c), plga::UserError);
}

TEST_CASE("openai: 429 with Retry-After waits at least that long, then succeeds") {
  HttpServer server;
  server.push(HttpResponse{429, {{"Retry-After", "1"}}, R"({"error":{"message":"rate limited"}})"});
  server.push(ok("after the wait"));
  auto c = local_config(server);
  c.backoff_max_s = 5;
  OpenAiModel lm(c);
  const auto start = Clock::now();
  const Outcome out = lm.complete(question("q"));
  const double elapsed = seconds_since(start);
  REQUIRE(out.ok());
  CHECK(out.reply->text == "after the wait");
  CHECK(out.reply->attempts == 2);
  CHECK(server.request_count() == 2);
  CHECK(elapsed >= 0.95);
  CHECK(elapsed < 5.0);
  CHECK(out.reply->latency_ms >= 950);  // retry waits are part of the call's wall time

  SECTION("a Retry-After beyond backoff_max_s is capped") {
    server.push(HttpResponse{429, {{"Retry-After", "100"}}, "{}"});
    server.push(ok("capped"));
    c.backoff_max_s = 0.2;
    OpenAiModel capped(c);
    const auto t0 = Clock::now();
    const Outcome again = capped.complete(question("q"));
    REQUIRE(again.ok());
    CHECK(again.reply->attempts == 2);
    CHECK(seconds_since(t0) < 3.0);
  }
}

TEST_CASE("openai: 500 then 502 then success takes three attempts") {
  HttpServer server;
  server.push(HttpResponse{500, {}, "oops"});
  server.push(HttpResponse{502, {}, "bad gateway"});
  server.push(ok("third time"));
  OpenAiModel lm(local_config(server));
  const Outcome out = lm.complete(question("q"));
  REQUIRE(out.ok());
  CHECK(out.reply->text == "third time");
  CHECK(out.reply->attempts == 3);
  CHECK(server.request_count() == 3);
}

TEST_CASE("openai: a persistent 500 gives up after max_retries with the last status") {
  HttpServer server;
  server.set_default(HttpResponse{500, {}, R"({"error":"upstream exploded"})"});
  auto c = local_config(server);
  c.max_retries = 2;
  OpenAiModel lm(c);
  const Outcome out = lm.complete(question("q"));
  REQUIRE_FALSE(out.ok());
  CHECK(out.failure.kind == "http");
  CHECK(out.failure.http_status == 500);
  CHECK(out.failure.attempts == 3);
  CHECK(server.request_count() == 3);
  CHECK_THAT(out.failure.message, Catch::Contains("HTTP 500") && Catch::Contains("upstream exploded") &&
                                      Catch::Contains("after 3 attempts"));
}

TEST_CASE("openai: client errors fail at once with the status and a short excerpt of the body") {
  HttpServer server;
  const std::string long_body = R"({"error":"invalid api key )" + std::string(1000, 'y') + R"("})";
  server.push(HttpResponse{401, {}, long_body});
  server.push(HttpResponse{400, {}, R"({"error":"bad request"})"});
  server.push(HttpResponse{403, {}, R"({"error":"forbidden"})"});
  server.push(HttpResponse{404, {}, R"({"error":"no such model"})"});
  OpenAiModel lm(local_config(server));

  const Outcome unauthorized = lm.complete(question("q"));
  REQUIRE_FALSE(unauthorized.ok());
  CHECK(unauthorized.failure.kind == "http");
  CHECK(unauthorized.failure.http_status == 401);
  CHECK(unauthorized.failure.attempts == 1);
  CHECK_THAT(unauthorized.failure.message, Catch::Contains("401") && Catch::Contains("invalid api key"));
  CHECK(std::count(unauthorized.failure.message.begin(), unauthorized.failure.message.end(), 'y') <= 200);
  CHECK(server.request_count() == 1);

  const std::vector<std::pair<int, std::string>> others = {
      {400, "bad request"}, {403, "forbidden"}, {404, "no such model"}};
  for (const auto& [status, text] : others) {
    const Outcome out = lm.complete(question("q"));
    REQUIRE_FALSE(out.ok());
    CHECK(out.failure.kind == "http");
    CHECK(out.failure.http_status == status);
    CHECK(out.failure.attempts == 1);
    CHECK_THAT(out.failure.message, Catch::Contains(std::to_string(status)) && Catch::Contains(text));
  }
  CHECK(server.request_count() == 4);  // none was retried
}

TEST_CASE("openai: a reply slower than request_timeout_s times out promptly") {
  HttpServer server;
  server.set_default(HttpResponse{200, {}, completion("too late"), 5.0});
  auto c = local_config(server);
  c.request_timeout_s = 0.3;
  c.max_retries = 0;
  OpenAiModel lm(c);
  const auto start = Clock::now();
  const Outcome out = lm.complete(question("q"));
  const double elapsed = seconds_since(start);
  REQUIRE_FALSE(out.ok());
  CHECK(out.failure.kind == "timeout");
  CHECK(out.failure.attempts == 1);
  CHECK_THAT(out.failure.message, Catch::Contains("request_timeout_s = 0.3 s"));
  CHECK(elapsed >= 0.25);
  CHECK(elapsed < 3.0);  // far below the server's 5 s: the timeout cut it
}

TEST_CASE("openai: malformed, empty and truncated bodies are body failures") {
  HttpServer server;
  OpenAiModel lm(local_config(server));
  const auto fails = [&](HttpResponse response) {
    server.push(std::move(response));
    const Outcome out = lm.complete(question("q"));
    REQUIRE_FALSE(out.ok());
    CHECK(out.failure.kind == "body");
    CHECK(out.failure.attempts == 1);
    return out.failure.message;
  };
  CHECK_THAT(fails(HttpResponse{200, {}, "{not json"}), Catch::Contains("not JSON") && Catch::Contains("{not json"));
  CHECK_THAT(fails(HttpResponse{200, {}, R"({"object":"chat.completion"})"}), Catch::Contains("no 'choices' list"));
  CHECK_THAT(fails(HttpResponse{200, {}, R"({"choices":[]})"}), Catch::Contains("empty 'choices' list"));
  CHECK_THAT(fails(HttpResponse{200, {}, R"({"choices":[{"message":{"role":"assistant"}}]})"}),
             Catch::Contains("choices[0].message.content"));
  HttpResponse truncated = ok("cut short");
  truncated.truncate = true;
  CHECK_THAT(fails(truncated), Catch::Contains("truncated"));
}

TEST_CASE("openai: a reply nested 200 000 deep is a body failure, not a crash, whatever its status") {
  ::setenv("PLGA_TEST_OPENAI_KEY", "sk-test-DEEP-789", 1);
  HttpServer server;
  auto c = local_config(server);
  c.api_key_env = "PLGA_TEST_OPENAI_KEY";
  OpenAiModel lm(c);
  ::unsetenv("PLGA_TEST_OPENAI_KEY");
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');  // 400 KB, under the bound
  const std::string limit = "is JSON nested deeper than 64 levels; allowed: at most 64";
  const auto fails = [&](HttpResponse response) {
    server.push(std::move(response));
    const Outcome out = lm.complete(question("q"));
    REQUIRE_FALSE(out.ok());
    CHECK(out.failure.attempts == 1);
    return out.failure;
  };
  SECTION("the whole body") {
    const auto f = fails(HttpResponse{200, {}, deep});
    CHECK(f.kind == "body");
    CHECK_THAT(f.message, Catch::Equals("the reply from " + server.url("/v1/chat/completions") + " " + limit));
  }
  SECTION("a valid completion with a deep extra field") {
    std::string body = completion("Final answer: yes");
    body.insert(1, "\"extra\":" + deep + ",");
    const auto f = fails(HttpResponse{200, {}, body});
    CHECK(f.kind == "body");
    CHECK_THAT(f.message, Catch::EndsWith(limit));
  }
  SECTION("an error status, whose body is then not shown: it could hide an escaped key") {
    const auto f = fails(HttpResponse{400, {}, R"({"key":"sk\u002dtest\u002dDEEP\u002d789","x":)" + deep + "}"});
    CHECK(f.kind == "http");
    CHECK_THAT(f.message,
               Catch::Contains("HTTP 400 from") && Catch::Contains("(a body nested deeper than 64 levels, not shown)"));
    CHECK(f.message.find("DEEP") == std::string::npos);
  }
  SECTION("64 levels are a reply like any other") {
    std::string body = completion("Final answer: yes");
    body.insert(1, "\"extra\":" + std::string(63, '[') + std::string(63, ']') + ",");
    server.push(HttpResponse{200, {}, body});
    const Outcome out = lm.complete(question("q"));
    REQUIRE(out.ok());
    CHECK(out.reply->text == "Final answer: yes");
  }
}

TEST_CASE("openai: a reply over max_reply_bytes is refused as too_large") {
  HttpServer server;
  auto c = local_config(server);
  c.max_reply_bytes = 4 << 20;
  OpenAiModel lm(c);
  const std::string huge(10 << 20, 'x');

  SECTION("announced by Content-Length") { server.push(HttpResponse{200, {}, huge}); }
  SECTION("found while streaming, without Content-Length") {
    HttpResponse streamed{200, {}, huge};
    streamed.no_content_length = true;
    server.push(streamed);
  }
  const auto start = Clock::now();
  const Outcome out = lm.complete(question("q"));
  REQUIRE_FALSE(out.ok());
  CHECK(out.failure.kind == "too_large");
  CHECK(out.failure.attempts == 1);
  CHECK_THAT(out.failure.message, Catch::Contains("max_reply_bytes = 4194304"));
  CHECK(seconds_since(start) < 5.0);
}

TEST_CASE("openai: refused connections and unknown hosts are connection failures, quickly") {
  const int port = plga::test::closed_port();

  OpenAiConfig c;
  c.api_key_env = "PLGA_TEST_OPENAI_UNSET_KEY";
  c.connect_timeout_s = 2;
  c.request_timeout_s = 3;
  c.backoff_initial_s = 0.01;
  c.backoff_max_s = 0.05;

  SECTION("refused, and retried") {
    c.base_url = "http://127.0.0.1:" + std::to_string(port) + "/v1";
    c.max_retries = 1;
    const auto start = Clock::now();
    const Outcome out = OpenAiModel(c).complete(question("q"));
    REQUIRE_FALSE(out.ok());
    CHECK(out.failure.kind == "connection");
    CHECK(out.failure.attempts == 2);
    CHECK(out.failure.http_status == 0);
    CHECK_THAT(out.failure.message, Catch::Contains("127.0.0.1:" + std::to_string(port)));
    CHECK(seconds_since(start) < 5.0);
  }
  SECTION("DNS failure") {
    c.base_url = "http://nonexistent.invalid/v1";
    c.max_retries = 0;
    const auto start = Clock::now();
    const Outcome out = OpenAiModel(c).complete(question("q"));
    REQUIRE_FALSE(out.ok());
    CHECK(out.failure.kind == "connection");
    CHECK(out.failure.attempts == 1);
    CHECK_THAT(out.failure.message, Catch::Contains("nonexistent.invalid"));
    CHECK(seconds_since(start) < 5.0);
  }
}

TEST_CASE("openai: the API key goes only into the Authorization header") {
  const std::string key = "sk-test-SECRET-123";
  ::setenv("PLGA_TEST_OPENAI_KEY", key.c_str(), 1);
  HttpServer server;
  // a careless server that echoes the credentials back, in errors and in replies
  std::atomic<int> calls{0};
  server.set_handler([&](const HttpRequest& r) {
    const std::string auth = r.header("authorization").value_or("");
    if (calls++ == 0) return HttpResponse{401, {}, R"({"error":{"message":"Incorrect API key: )" + auth + R"("}})"};
    return HttpResponse{200, {}, completion("you sent " + auth, "model-" + auth, "fp-" + auth)};
  });
  auto c = local_config(server);
  c.api_key_env = "PLGA_TEST_OPENAI_KEY";
  OpenAiModel lm(c);
  ::unsetenv("PLGA_TEST_OPENAI_KEY");  // read at construction, not later: both requests below carry it

  const Outcome denied = lm.complete(question("q"));
  REQUIRE_FALSE(denied.ok());
  CHECK(denied.failure.kind == "http");
  CHECK(denied.failure.http_status == 401);
  CHECK_THAT(denied.failure.message, Catch::Contains("Incorrect API key: Bearer ***"));
  CHECK(denied.failure.message.find(key) == std::string::npos);
  CHECK(to_json(denied.failure).dump().find(key) == std::string::npos);

  const Outcome accepted = lm.complete(question("q"));
  REQUIRE(accepted.ok());
  CHECK(accepted.reply->text == "you sent Bearer ***");
  CHECK(to_json(*accepted.reply).dump().find(key) == std::string::npos);

  const auto seen = server.requests();
  REQUIRE(seen.size() == 2);
  for (const auto& r : seen) {
    CHECK(r.header("authorization") == "Bearer " + key);
    CHECK(r.head.find("Authorization: Bearer " + key + "\r\n") != std::string::npos);
    CHECK(r.body.find(key) == std::string::npos);
    CHECK(r.path.find(key) == std::string::npos);
  }
}

TEST_CASE("openai: complete_all overlaps requests, sends duplicates once and keeps the order") {
  HttpServer server;
  server.set_handler([](const HttpRequest& r) {
    return HttpResponse{200, {}, completion("answer to " + last_user_text(r)), 0.6};
  });
  auto c = local_config(server);
  c.max_in_flight = 2;
  OpenAiModel lm(c);
  const std::vector<std::string> texts = {"a", "b", "a", "c", "d", "b"};
  std::vector<Request> requests;
  for (const auto& t : texts) requests.push_back(question(t));

  const auto start = Clock::now();
  const auto results = lm.complete_all(requests);
  const double elapsed = seconds_since(start);
  REQUIRE(results.size() == texts.size());
  for (std::size_t i = 0; i < texts.size(); ++i) {
    REQUIRE(results[i].ok());
    CHECK(results[i].reply->text == "answer to " + texts[i]);
    CHECK(results[i].reply->attempts == 1);
  }
  CHECK(server.request_count() == 4);
  CHECK(server.max_concurrent() == 2);
  // four distinct requests two at a time: two rounds of 0.6 s, not four (2.4 s); max_concurrent shows the overlap
  CHECK(elapsed >= 1.15);
  CHECK(elapsed < 2.2);
}

TEST_CASE("openai: a retry waiting inside complete_all does not hold up the other requests") {
  HttpServer server;
  std::atomic<int> first_calls{0};
  server.set_handler([&](const HttpRequest& r) {
    const std::string text = last_user_text(r);
    if (text == "first" && first_calls++ == 0) return HttpResponse{429, {{"Retry-After", "1"}}, "{}"};
    return ok("answer to " + text);
  });
  auto c = local_config(server);
  c.max_in_flight = 1;
  c.backoff_max_s = 5;
  OpenAiModel lm(c);
  const auto start = Clock::now();
  const auto results = lm.complete_all({question("first"), question("second"), question("third")});
  const double elapsed = seconds_since(start);
  REQUIRE(results.size() == 3);
  REQUIRE(results[0].ok());
  CHECK(results[0].reply->attempts == 2);
  CHECK(results[0].reply->text == "answer to first");
  CHECK(results[2].reply->text == "answer to third");
  std::vector<std::string> order;
  for (const auto& r : server.requests()) order.push_back(last_user_text(r));
  // with one slot, the others went while "first" waited out its Retry-After
  CHECK(order == std::vector<std::string>{"first", "second", "third", "first"});
  CHECK(elapsed >= 0.95);
  CHECK(elapsed < 4.0);
}

TEST_CASE("openai: retry delays grow, are capped, honour Retry-After and are deterministic in the seed") {
  OpenAiConfig c;
  c.backoff_initial_s = 1.0;
  c.backoff_max_s = 60.0;
  const auto delays = [&](std::uint64_t seed) {
    plga::Rng rng(seed);
    std::vector<double> out;
    for (int k = 0; k < 10; ++k) out.push_back(plga::lm::retry_delay_s(c, k, rng, std::nullopt));
    return out;
  };
  const auto a = delays(7);
  CHECK(a == delays(7));
  CHECK(a != delays(8));
  for (int k = 0; k < 10; ++k) {
    const double base = std::min(60.0, std::ldexp(1.0, k));
    CHECK(a[k] >= 0.5 * base);
    CHECK(a[k] <= base);
  }
  plga::Rng rng(1);
  CHECK(plga::lm::retry_delay_s(c, 0, rng, 5.0) >= 5.0);
  CHECK(plga::lm::retry_delay_s(c, 0, rng, 100.0) == 60.0);  // Retry-After capped at backoff_max_s
  CHECK(plga::lm::retry_delay_s(c, 2000, rng, std::nullopt) <= 60.0);
}

TEST_CASE("openai: credentials in the base URL never reach a message") {
  // nothing listens on port 9 of loopback: the failure message names the URL, without user:password or query
  plga::lm::OpenAiConfig c;
  c.base_url = "http://alice:hunter2@127.0.0.1:9/v1?api-key=sk-url-secret";
  c.max_retries = 0;
  c.connect_timeout_s = 2;
  plga::lm::OpenAiModel lm(c);
  const auto out = lm.complete(question("q"));
  REQUIRE_FALSE(out.ok());
  CHECK(out.failure.kind == "connection");
  CHECK_THAT(out.failure.message, Catch::Contains("cannot reach http://127.0.0.1:9/v1"));
  CHECK(out.failure.message.find("hunter2") == std::string::npos);
  CHECK(out.failure.message.find("sk-url-secret") == std::string::npos);
}

TEST_CASE("openai: a key echoed JSON-escaped is scrubbed after decoding, and the route goes before the query") {
  const std::string key = "sk-test-ESCAPED-456";
  ::setenv("PLGA_TEST_OPENAI_KEY", key.c_str(), 1);
  HttpServer server;
  // the key with its '-' written as \u002d: the raw body does not contain the key's bytes
  std::string escaped = key;
  for (std::size_t at; (at = escaped.find('-')) != std::string::npos;) escaped.replace(at, 1, "\\u002d");
  server.set_handler([&](const HttpRequest&) {
    return HttpResponse{400, {}, R"({"error":{"message":"bad key )" + escaped + R"("}})"};
  });
  auto c = local_config(server);
  c.api_key_env = "PLGA_TEST_OPENAI_KEY";
  c.base_url = server.url("/v1?api-version=2024-02-01");
  OpenAiModel lm(c);
  ::unsetenv("PLGA_TEST_OPENAI_KEY");
  const Outcome out = lm.complete(question("q"));
  REQUIRE_FALSE(out.ok());
  CHECK(out.failure.http_status == 400);
  INFO(out.failure.message);
  CHECK_THAT(out.failure.message, Catch::Contains("bad key ***"));
  CHECK(out.failure.message.find("ESCAPED") == std::string::npos);
  CHECK(out.failure.message.find("api-version") == std::string::npos);  // the shown URL has no query
  REQUIRE(server.requests().size() == 1);
  CHECK(server.requests()[0].path == "/v1/chat/completions?api-version=2024-02-01");
}

TEST_CASE("openai: a stored backend description carries no credentials from the URL") {
  plga::lm::BackendSpec spec;
  spec.backend = "openai";
  spec.model = "m";
  spec.base_url = "https://alice:hunter2@example.org/v1?api-key=sk-url-secret#x";
  const std::string stored = plga::lm::to_json(spec).dump();
  CHECK_THAT(stored, Catch::Contains("https://example.org/v1"));
  CHECK(stored.find("hunter2") == std::string::npos);
  CHECK(stored.find("sk-url-secret") == std::string::npos);
  CHECK(plga::lm::url_without_credentials("http://u:p@h:1/v1?k=v") == "http://h:1/v1");
}
