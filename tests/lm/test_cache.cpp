// The response cache and CachedModel: hits and misses, replay, kill -9 mid-write, concurrent writers, the
// cache CLI (stats, export, merge), batched misses and failures that are never stored.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>
#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <memory>
#include <set>
#include <thread>

#include <nlohmann/json.hpp>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "lm/cache.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
using plga::lm::CachedModel;
using plga::lm::CacheMode;
using plga::lm::Outcome;
using plga::lm::Request;
using plga::lm::ResponseCache;
namespace fs = std::filesystem;

namespace {

// what the test model saw; shared so it can be read after the model is handed to a CachedModel
struct CallLog {
  int calls = 0;
  std::vector<std::size_t> batches;  // sizes of complete_all calls
};

// a deterministic stand-in for a backend: answers "echo " + a hash of the last message, fails on "FAIL"
class EchoModel : public plga::lm::LanguageModel {
 public:
  explicit EchoModel(std::shared_ptr<CallLog> log, std::string model = "echo-1")
      : log_(std::move(log)), model_(std::move(model)) {}
  std::string backend() const override { return "test"; }
  std::string model() const override { return model_; }
  Outcome complete(const Request& request) override {
    ++log_->calls;
    const std::string& prompt = request.messages.back().content;
    if (prompt.find("FAIL") != std::string::npos)
      return Outcome::failed({"http", "HTTP 500 from the test model", 500, 3});
    plga::lm::Reply reply;
    reply.text = answer(prompt);
    reply.model = model_;
    reply.latency_ms = 12.5;
    reply.usage = {static_cast<int>(prompt.size()), 4};
    return Outcome::success(reply);
  }
  std::vector<Outcome> complete_all(const std::vector<Request>& requests) override {
    log_->batches.push_back(requests.size());
    return LanguageModel::complete_all(requests);
  }
  static std::string answer(const std::string& prompt) { return "echo " + plga::sha256_hex(prompt).substr(0, 16); }

 private:
  std::shared_ptr<CallLog> log_;
  std::string model_;
};

Request question(const std::string& text) {
  Request r;
  r.messages = {{"system", "You are a robot."}, {"user", text}};
  r.template_version = "test-1";
  return r;
}

std::string key_of(const std::string& text, const std::string& model = "echo-1") {
  return plga::lm::cache_key("test", model, question(text));
}

std::unique_ptr<CachedModel> cached(const fs::path& cache, std::shared_ptr<CallLog> log,
                                    CacheMode mode = CacheMode::read_write, const std::string& model = "echo-1") {
  return std::make_unique<CachedModel>(std::make_unique<EchoModel>(std::move(log), model), cache, mode);
}

std::vector<std::string> lines_of(const std::string& text) {
  std::vector<std::string> lines;
  std::size_t start = 0;
  for (std::size_t nl; (nl = text.find('\n', start)) != std::string::npos; start = nl + 1)
    lines.push_back(text.substr(start, nl - start));
  return lines;
}

void append_raw(const fs::path& file, const std::string& bytes) {
  std::ofstream(file, std::ios::binary | std::ios::app) << bytes;
}

using Run = plga::test::CliRun;
using plga::test::run_cli;

// fork a child that runs `body` and exits with its return value (or 99 on an exception); no Catch2 in it
template <class Body>
pid_t spawn(Body body) {
  std::fflush(stdout);
  std::fflush(stderr);
  const pid_t pid = ::fork();
  REQUIRE(pid >= 0);
  if (pid == 0) {
    int code = 99;
    try {
      code = body();
    } catch (...) {
    }
    ::_exit(code);
  }
  return pid;
}

int wait_exit(pid_t pid) {
  int raw = 0;
  REQUIRE(::waitpid(pid, &raw, 0) == pid);
  return WIFEXITED(raw) ? WEXITSTATUS(raw) : -1;
}

}  // namespace

TEST_CASE("a miss asks the model once, the hit and a reopened cache do not") {
  const auto dir = plga::test::temp_dir("cache-hit");
  const fs::path file = dir / "cache.jsonl";
  const std::string key = key_of("bring me a tomato");
  auto log = std::make_shared<CallLog>();
  {
    auto model = cached(file, log);
    REQUIRE(model->backend() == "test");
    REQUIRE(model->model() == "echo-1");
    const Outcome first = model->complete(question("bring me a tomato"));
    REQUIRE(first.ok());
    REQUIRE(log->calls == 1);
    REQUIRE_FALSE(first.reply->from_cache);
    REQUIRE(first.reply->text == EchoModel::answer("bring me a tomato"));
    REQUIRE(first.reply->latency_ms == 12.5);
    REQUIRE(first.reply->cache_key == key);

    const Outcome second = model->complete(question("bring me a tomato"));
    REQUIRE(second.ok());
    REQUIRE(log->calls == 1);
    REQUIRE(second.reply->from_cache);
    REQUIRE(second.reply->text == first.reply->text);
    REQUIRE(second.reply->latency_ms == 0.0);
    REQUIRE(second.reply->cache_key == key);
    REQUIRE(second.reply->usage.prompt_tokens == first.reply->usage.prompt_tokens);
    REQUIRE(model->counters().hits == 1);
    REQUIRE(model->counters().misses == 1);
    REQUIRE(model->counters().stored == 1);
  }

  // one line with exactly the documented fields, the request without secrets, the reply as not-from-cache
  const auto lines = lines_of(plga::test::read_file(file));
  REQUIRE(lines.size() == 1);
  const auto j = nlohmann::json::parse(lines[0]);
  std::set<std::string> fields;
  for (const auto& [name, value] : j.items()) fields.insert(name);
  REQUIRE(fields == std::set<std::string>{"backend", "key", "model", "reply", "request", "sha256"});
  REQUIRE(j["key"] == key);
  std::set<std::string> request_fields;  // messages and sampling only: no key, no URL, no header
  for (const auto& [name, value] : j["request"].items()) request_fields.insert(name);
  REQUIRE(request_fields == std::set<std::string>{"max_tokens", "messages", "seed", "temperature", "template_version"});
  REQUIRE(j["request"]["messages"][1]["content"] == "bring me a tomato");
  REQUIRE(j["reply"]["from_cache"] == false);
  REQUIRE(j["reply"]["cache_key"] == "");
  REQUIRE(plga::lm::parse_cache_line(lines[0]).has_value());
  // a flipped byte fails the checksum
  std::string flipped = lines[0];
  flipped[flipped.find("tomato")] = 'T';
  REQUIRE_FALSE(plga::lm::parse_cache_line(flipped).has_value());

  // persisted: a new CachedModel on the directory (cache.jsonl inside) hits without asking
  auto again_log = std::make_shared<CallLog>();
  auto again = cached(dir, again_log);
  const Outcome hit = again->complete(question("bring me a tomato"));
  REQUIRE(hit.ok());
  REQUIRE(hit.reply->from_cache);
  REQUIRE(hit.reply->text == EchoModel::answer("bring me a tomato"));
  REQUIRE(again_log->calls == 0);

  // the model name is part of the key
  auto other_log = std::make_shared<CallLog>();
  auto other = cached(file, other_log, CacheMode::read_write, "echo-2");
  REQUIRE_FALSE(other->complete(question("bring me a tomato")).reply->from_cache);
  REQUIRE(other_log->calls == 1);

  // a cache file replaced by rename (cache merge) under an open CachedModel is read again, not written blind
  const fs::path side = dir / "side.jsonl";
  cached(side, std::make_shared<CallLog>())->complete(question("bring me a peach"));
  plga::lm::merge_caches({side}, file);
  REQUIRE(again->complete(question("bring me a peach")).reply->from_cache);
  REQUIRE(again_log->calls == 0);
  REQUIRE_FALSE(again->complete(question("bring me a plum")).reply->from_cache);
  REQUIRE(again_log->calls == 1);
  REQUIRE(lines_of(plga::test::read_file(file)).size() == 2);  // peach, then plum appended to the new file
}

TEST_CASE("replay serves hits and names the missing prompt; off passes through") {
  const auto dir = plga::test::temp_dir("cache-replay");
  const fs::path file = dir / "cache.jsonl";
  cached(file, std::make_shared<CallLog>())->complete(question("bring me a tomato"));
  const auto bytes_before = fs::file_size(file);

  auto log = std::make_shared<CallLog>();
  auto replay = cached(file, log, CacheMode::replay);
  const Outcome hit = replay->complete(question("bring me a tomato"));
  REQUIRE(hit.ok());
  REQUIRE(hit.reply->from_cache);

  const std::string long_prompt =
      "bring me a peach,\nbut only one that is ripe enough to eat today and not one of the hard green ones from "
      "the back of the shelf";
  const Outcome miss = replay->complete(question(long_prompt));
  REQUIRE_FALSE(miss.ok());
  REQUIRE(miss.failure.kind == "cache_miss");
  INFO(miss.failure.message);
  REQUIRE_THAT(miss.failure.message, Contains(key_of(long_prompt)));
  REQUIRE_THAT(miss.failure.message, Contains("\"bring me a peach, but only one that is ripe"));  // newline folded
  REQUIRE_THAT(miss.failure.message, Contains("..."));
  REQUIRE_FALSE(miss.failure.message.find("back of the shelf") != std::string::npos);  // cut at ~80 chars
  REQUIRE_THAT(miss.failure.message, Contains(file.string()));
  REQUIRE(log->calls == 0);
  REQUIRE(fs::file_size(file) == bytes_before);

  REQUIRE_THROWS_WITH(cached(dir / "none.jsonl", log, CacheMode::replay),
                      Contains("cache file '" + (dir / "none.jsonl").string() + "' does not exist"));
  REQUIRE_THROWS_WITH(plga::lm::parse_cache_mode("replya"), Contains("did you mean 'replay'?"));

  auto off = cached(dir / "never.jsonl", log, CacheMode::off);
  const Outcome passed = off->complete(question("bring me a tomato"));
  REQUIRE(passed.ok());
  REQUIRE_FALSE(passed.reply->from_cache);
  REQUIRE(passed.reply->cache_key.empty());
  REQUIRE(log->calls == 1);
  REQUIRE(off->cache() == nullptr);
  REQUIRE_FALSE(fs::exists(dir / "never.jsonl"));
}

TEST_CASE("a writer killed with SIGKILL loses nothing but its torn last line") {
  const auto dir = plga::test::temp_dir("cache-kill");
  const fs::path file = dir / "cache.jsonl";
  const pid_t child = spawn([&] {
    auto model = cached(file, std::make_shared<CallLog>());
    for (int i = 0;; ++i) model->complete(question("prompt " + std::to_string(i) + " " + std::string(300, 'x')));
    return 0;
  });
  // wait until it has written a few entries (slow under sanitizers), let it go on ~50 ms, kill it wherever it is
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(10);
  auto lines_written = [&] {
    const std::string text = plga::test::read_file(file);
    return std::count(text.begin(), text.end(), '\n');
  };
  while (lines_written() < 20 && std::chrono::steady_clock::now() < deadline)
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  std::this_thread::sleep_for(std::chrono::milliseconds(50));
  REQUIRE(::kill(child, SIGKILL) == 0);
  int raw = 0;
  REQUIRE(::waitpid(child, &raw, 0) == child);
  REQUIRE(WIFSIGNALED(raw));
  REQUIRE(WTERMSIG(raw) == SIGKILL);

  // and a half-written line at the end by hand, as a write cut short leaves it
  const std::string written = plga::test::read_file(file);
  const std::string first_line = written.substr(0, written.find('\n'));
  append_raw(file, first_line.substr(0, first_line.size() / 2));

  // what a reader should find: every line that ends in '\n' and is valid JSON
  std::set<std::string> expected;
  std::size_t complete_lines = 0;
  for (const auto& line : lines_of(plga::test::read_file(file))) {
    ++complete_lines;
    REQUIRE(nlohmann::json::accept(line));
    const auto parsed = plga::lm::parse_cache_line(line);
    REQUIRE(parsed.has_value());
    expected.insert(parsed->key);
  }
  REQUIRE(expected.size() >= 20);
  {
    const ResponseCache cache(file, ResponseCache::Access::read_only);
    REQUIRE(cache.entries() == complete_lines);
    REQUIRE(cache.size() == expected.size());
    REQUIRE(cache.torn_lines() == 1);
    REQUIRE(cache.invalid_lines() == 0);
    for (const auto& key : expected) REQUIRE(cache.find(key) != nullptr);
  }

  // the next append starts on a fresh line and is readable; the torn fragment is then one invalid line
  auto log = std::make_shared<CallLog>();
  REQUIRE_FALSE(cached(file, log)->complete(question("after the crash")).reply->from_cache);
  REQUIRE(log->calls == 1);
  const std::string after = plga::test::read_file(file);
  REQUIRE(after.back() == '\n');
  const auto lines = lines_of(after);
  REQUIRE(plga::lm::parse_cache_line(lines.back())->key == key_of("after the crash"));
  const ResponseCache reopened(file, ResponseCache::Access::read_only);
  REQUIRE(reopened.size() == expected.size() + 1);
  REQUIRE(reopened.torn_lines() == 0);
  REQUIRE(reopened.invalid_lines() == 1);
  REQUIRE(reopened.find(key_of("after the crash")) != nullptr);
  REQUIRE(cached(file, log)->complete(question("after the crash")).reply->from_cache);
  REQUIRE(log->calls == 1);
}

TEST_CASE("two processes writing at once leave whole lines and every key") {
  const auto dir = plga::test::temp_dir("cache-writers");
  const fs::path file = dir / "cache.jsonl";
  int start[2];
  REQUIRE(::pipe(start) == 0);
  // each writes 300 prompts of its own and, between them, the 50 shared ones; exits with how many shared
  // prompts it paid for
  auto writer = [&](const std::string& name) {
    return [&, name] {
      ::close(start[1]);
      char go = 0;
      if (::read(start[0], &go, 1) != 1) return 98;
      auto log = std::make_shared<CallLog>();
      auto model = cached(file, log);
      int shared = 0;
      for (int i = 0; i < 300; ++i) {
        if (!model->complete(question(name + " prompt " + std::to_string(i) + std::string(500, 'y'))).ok()) return 97;
        if (i % 6 == 0 && shared < 50)
          if (!model->complete(question("shared prompt " + std::to_string(shared++))).ok()) return 97;
      }
      return log->calls - 300;
    };
  };
  const pid_t a = spawn(writer("a"));
  const pid_t b = spawn(writer("b"));
  ::close(start[0]);
  REQUIRE(::write(start[1], "go", 2) == 2);
  ::close(start[1]);
  const int paid_a = wait_exit(a), paid_b = wait_exit(b);
  REQUIRE(paid_a >= 0);
  REQUIRE(paid_a <= 50);
  REQUIRE(paid_b >= 0);
  REQUIRE(paid_b <= 50);
  REQUIRE(paid_a + paid_b >= 50);

  const std::string text = plga::test::read_file(file);
  REQUIRE(text.back() == '\n');
  std::set<std::string> keys;
  const auto lines = lines_of(text);
  for (const auto& line : lines) {
    REQUIRE(nlohmann::json::accept(line));
    const auto parsed = plga::lm::parse_cache_line(line, true);
    REQUIRE(parsed.has_value());
    const std::string prompt = (*parsed->request)["messages"][1]["content"];
    REQUIRE(parsed->key == key_of(prompt));  // the key is the request's
    keys.insert(parsed->key);
  }
  // a shared prompt both paid for is still stored once: the second store sees the first under the lock
  REQUIRE(lines.size() == 650);
  REQUIRE(keys.size() == 650);
  for (const std::string name : {"a", "b"})
    for (int i = 0; i < 300; ++i)
      REQUIRE(keys.count(key_of(name + " prompt " + std::to_string(i) + std::string(500, 'y'))) == 1);
  for (int i = 0; i < 50; ++i) REQUIRE(keys.count(key_of("shared prompt " + std::to_string(i))) == 1);
}

// one case, a section per subcommand: Catch runs the set-up (two models' entries, a duplicate, a garbage
// line, a torn tail) afresh for each section
TEST_CASE("plga-bench cache stats, export and merge") {
  const auto dir = plga::test::temp_dir("cache-cli");
  const fs::path a = dir / "a.jsonl", b = dir / "b.jsonl";
  {
    auto one = cached(a, std::make_shared<CallLog>());
    for (int i = 0; i < 5; ++i) one->complete(question("p" + std::to_string(i)));
    auto two = cached(a, std::make_shared<CallLog>(), CacheMode::read_write, "echo-2");
    for (int i = 0; i < 2; ++i) two->complete(question("p" + std::to_string(i)));
  }
  // a duplicate of the first entry, a garbage line and a torn tail
  const std::string a_text = plga::test::read_file(a);
  append_raw(a, a_text.substr(0, a_text.find('\n') + 1) + "not json\n" + "{\"key\":\"ab");

  SECTION("stats") {
    const Run r = run_cli("cache stats " + a.string() + " --json");
    INFO(r.output);
    REQUIRE(r.status == 0);
    const auto j = nlohmann::json::parse(r.output);
    REQUIRE(j["entries"] == 8);
    REQUIRE(j["distinct_keys"] == 7);
    REQUIRE(j["torn_lines"] == 1);
    REQUIRE(j["invalid_lines"] == 1);
    REQUIRE(j["bytes"] == fs::file_size(a));
    REQUIRE(j["models"] == nlohmann::json::parse(R"([
      {"backend": "test", "model": "echo-1", "entries": 6, "distinct_keys": 5},
      {"backend": "test", "model": "echo-2", "entries": 2, "distinct_keys": 2}])"));
    const Run table = run_cli("cache stats " + a.string());
    INFO(table.output);
    REQUIRE(table.status == 0);
    REQUIRE_THAT(table.output, Contains("distinct keys  7") && Contains("torn lines     1") &&
                                   Contains("invalid lines  1") && Contains("echo-2"));
  }

  SECTION("export keeps one valid line per key, sorted, the same every time") {
    const Run r = run_cli("cache export " + a.string() + " --out " + (dir / "clean.jsonl").string());
    INFO(r.output);
    REQUIRE(r.status == 0);
    REQUIRE_THAT(r.output, Contains("wrote 7 entries") && Contains("1 duplicate keys and 2 torn or invalid lines"));
    const std::string clean = plga::test::read_file(dir / "clean.jsonl");
    const auto lines = lines_of(clean);
    REQUIRE(lines.size() == 7);
    std::vector<std::string> keys;
    for (const auto& line : lines) {
      REQUIRE(plga::lm::parse_cache_line(line).has_value());
      REQUIRE(a_text.find(line + "\n") != std::string::npos);  // byte for byte as recorded
      keys.push_back(plga::lm::parse_cache_line(line)->key);
    }
    REQUIRE(std::is_sorted(keys.begin(), keys.end()));
    REQUIRE(std::set<std::string>(keys.begin(), keys.end()).size() == 7);
    REQUIRE(run_cli("cache export " + a.string() + " --out " + (dir / "again.jsonl").string()).status == 0);
    REQUIRE(plga::test::read_file(dir / "again.jsonl") == clean);
  }

  SECTION("merge: first occurrence wins, sorted") {
    // b: a different answer for a's first key, and two new prompts
    plga::lm::CacheEntry conflict{key_of("p0"), "test", "echo-1", question("p0"), {}};
    conflict.reply.text = "a different answer";
    plga::test::write_file(b, plga::lm::cache_line(conflict));
    {
      auto model = cached(b, std::make_shared<CallLog>());
      model->complete(question("p5"));
      model->complete(question("p6"));
    }
    const Run r = run_cli("cache merge " + (dir / "ab.jsonl").string() + " " + a.string() + " " + b.string());
    INFO(r.output);
    REQUIRE(r.status == 0);
    REQUIRE_THAT(r.output, Contains("wrote 9 entries"));
    const ResponseCache ab(dir / "ab.jsonl", ResponseCache::Access::read_only);
    REQUIRE(ab.size() == 9);
    REQUIRE(ab.entries() == 9);
    REQUIRE(ab.find(key_of("p0"))->text == EchoModel::answer("p0"));
    REQUIRE(ab.find(key_of("p6")) != nullptr);
    REQUIRE(ab.find(key_of("p1", "echo-2")) != nullptr);
    REQUIRE(run_cli("cache merge " + (dir / "ba.jsonl").string() + " " + b.string() + " " + a.string()).status == 0);
    const ResponseCache ba(dir / "ba.jsonl", ResponseCache::Access::read_only);
    REQUIRE(ba.find(key_of("p0"))->text == "a different answer");
    std::vector<std::string> keys;
    for (const auto& line : lines_of(plga::test::read_file(dir / "ba.jsonl")))
      keys.push_back(plga::lm::parse_cache_line(line)->key);
    REQUIRE(keys.size() == 9);
    REQUIRE(std::is_sorted(keys.begin(), keys.end()));
  }

  SECTION("bad input: exit status 2 and one line naming the file") {
    const std::string missing = (dir / "missing.jsonl").string();
    const std::string out = (dir / "x.jsonl").string();
    for (const std::string& args : {"cache stats " + missing, "cache export " + missing + " --out " + out,
                                    "cache merge " + out + " " + a.string() + " " + missing}) {
      const Run r = run_cli(args);
      INFO(args << "\n" << r.output);
      REQUIRE(r.status == 2);
      REQUIRE(r.output == "plga-bench: cache file '" + missing + "' does not exist\n");
    }
    REQUIRE_FALSE(fs::exists(dir / "x.jsonl"));
    plga::test::write_file(dir / "a-file", "x");
    const Run unwritable = run_cli("cache export " + a.string() + " --out " + (dir / "a-file" / "out.jsonl").string());
    REQUIRE(unwritable.status == 2);
    REQUIRE_THAT(unwritable.output, Contains("'" + (dir / "a-file").string() + "'"));
    const Run typo = run_cli("cache stat " + a.string());
    REQUIRE(typo.status == 2);
    REQUIRE_THAT(typo.output, Contains("unknown subcommand 'stat' (did you mean 'stats'?)"));
    const Run few = run_cli("cache merge " + (dir / "x.jsonl").string());
    REQUIRE(few.status == 2);
    REQUIRE_THAT(few.output, Contains("expected OUT and at least one IN file"));
  }
}

TEST_CASE("complete_all serves hits and sends all misses in one inner batch") {
  const auto dir = plga::test::temp_dir("cache-batch");
  auto log = std::make_shared<CallLog>();
  auto model = cached(dir / "cache.jsonl", log);
  REQUIRE(model->complete(question("p0")).ok());
  REQUIRE(model->complete(question("p2")).ok());
  REQUIRE(log->calls == 2);
  REQUIRE(log->batches.empty());  // a single request goes to complete()

  const std::vector<Request> batch = {question("p0"), question("p1"), question("p2"), question("p3"), question("p1")};
  const auto out = model->complete_all(batch);
  REQUIRE(out.size() == 5);
  REQUIRE(log->batches == std::vector<std::size_t>{2});  // p1 and p3, p1 once
  REQUIRE(log->calls == 4);
  for (std::size_t i = 0; i < out.size(); ++i) {
    INFO(i);
    REQUIRE(out[i].ok());
    REQUIRE(out[i].reply->text == EchoModel::answer(batch[i].messages.back().content));
    REQUIRE(out[i].reply->cache_key == key_of(batch[i].messages.back().content));
  }
  REQUIRE(out[0].reply->from_cache);
  REQUIRE_FALSE(out[1].reply->from_cache);
  REQUIRE(out[2].reply->from_cache);
  REQUIRE_FALSE(out[3].reply->from_cache);
  REQUIRE(out[4].reply->from_cache);  // answered by the first p1 of the batch
  REQUIRE(model->cache()->size() == 4);

  // all stored: the same batch again asks nothing
  const auto again = model->complete_all(batch);
  REQUIRE(log->calls == 4);
  REQUIRE(log->batches.size() == 1);
  for (const auto& o : again) REQUIRE(o.reply->from_cache);
}

TEST_CASE("a failed inner outcome is returned as it is and never stored") {
  const auto dir = plga::test::temp_dir("cache-fail");
  const fs::path file = dir / "cache.jsonl";
  auto log = std::make_shared<CallLog>();
  auto model = cached(file, log);
  const Outcome failed = model->complete(question("FAIL please"));
  REQUIRE_FALSE(failed.ok());
  REQUIRE(failed.failure.kind == "http");
  REQUIRE(failed.failure.message == "HTTP 500 from the test model");
  REQUIRE(failed.failure.http_status == 500);
  REQUIRE(failed.failure.attempts == 3);
  REQUIRE(fs::file_size(file) == 0);
  REQUIRE_FALSE(model->complete(question("FAIL please")).ok());
  REQUIRE(log->calls == 2);  // asked again: nothing was stored

  const auto mixed = model->complete_all({question("fine"), question("FAIL again")});
  REQUIRE(mixed[0].ok());
  REQUIRE_FALSE(mixed[1].ok());
  REQUIRE(mixed[1].failure.kind == "http");
  const auto lines = lines_of(plga::test::read_file(file));
  REQUIRE(lines.size() == 1);
  REQUIRE(plga::lm::parse_cache_line(lines[0])->key == key_of("fine"));
}

TEST_CASE("cache: a line nested deeper than 64 levels is an invalid line, even with its checksum right") {
  Request request;
  request.messages = {{"user", "PROMPT"}};
  plga::lm::Reply reply;
  reply.text = "REPLY";
  const std::string line = plga::lm::cache_line({std::string(64, 'a'), "test", "m", request, reply});
  const std::string payload = line.substr(0, line.find(",\"sha256\":\"")) + "}";
  const auto signed_line = [](const std::string& text) {
    return text.substr(0, text.size() - 1) + ",\"sha256\":\"" + plga::sha256_hex(text) + "\"}";
  };
  REQUIRE(plga::lm::parse_cache_line(signed_line(payload), true).has_value());
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  const auto with = [&](const std::string& field) {
    std::string text = payload;
    const std::string quoted = "\"" + field + "\"";
    REQUIRE(text.find(quoted) != std::string::npos);
    return signed_line(text.replace(text.find(quoted), quoted.size(), deep));
  };
  // a deep request is refused where it is read, and a loaded cache, which skips requests, keeps the reply
  REQUIRE_FALSE(plga::lm::parse_cache_line(with("PROMPT"), true).has_value());
  REQUIRE(plga::lm::parse_cache_line(with("PROMPT"), false)->reply.text == "REPLY");
  REQUIRE_FALSE(plga::lm::parse_cache_line(with("REPLY"), false).has_value());
  REQUIRE_FALSE(plga::lm::parse_cache_line(with("REPLY"), true).has_value());
}

// hidden ([.]): run by hand with `test_lm "[perf]"` to time loading a 100k-entry cache
TEST_CASE("loading 100k entries", "[.][perf]") {
  const auto dir = plga::test::temp_dir("cache-perf");
  const fs::path file = dir / "cache.jsonl";
  {
    ResponseCache cache(file, ResponseCache::Access::read_write);
    std::vector<plga::lm::CacheEntry> entries;
    for (int i = 0; i < 100000; ++i) {
      const std::string prompt = "prompt " + std::to_string(i) + " " + std::string(1000, 'z');
      plga::lm::CacheEntry e{key_of(prompt), "test", "echo-1", question(prompt), {}};
      e.reply.text = EchoModel::answer(prompt);
      entries.push_back(std::move(e));
      if (entries.size() == 1000) {
        cache.store(entries);
        entries.clear();
      }
    }
  }
  const auto t0 = std::chrono::steady_clock::now();
  const ResponseCache cache(file, ResponseCache::Access::read_only);
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  WARN("loaded " << cache.size() << " entries (" << fs::file_size(file) / 1000000 << " MB) in " << seconds << " s");
  REQUIRE(cache.size() == 100000);
}
