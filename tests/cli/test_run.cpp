// plga-bench run, merge and check end to end: results that do not depend on workers, shards or
// interruptions, refusals before any work, and the regression gate on bench/quick.yaml.
#include <catch2/catch.hpp>

#include <fcntl.h>
#include <sys/file.h>

#include <csignal>
#include <numeric>
#include <set>
#include <sstream>
#include <thread>

#include <nlohmann/json.hpp>

#include "support.hpp"

using Catch::Matchers::Contains;
namespace fs = std::filesystem;
using plga::test::read_file;
using plga::test::run_cli;

namespace {

// small enough for a test: three families, two methods, two seeds, short training
fs::path tiny_experiment(const fs::path& dir, const std::string& name = "tiny", const std::string& extra = "") {
  return plga::test::write_file(
      dir / (name + ".yaml"),
      "name: " + name + "\nscenario_dir: " + (plga::test::source_dir() / "scenarios").string() +
          "\nseeds: 2\ntrain: {epochs: 20}\n" + extra +
          "runs:\n  - {scenarios: [ripe, hot, sweepable], methods: [lga, plga]}\n"
          "  - {scenarios: [favorite-food], methods: [active-plga], participants: [p01, p02]}\n");
}

// one item of ripe: the ceiling with the oracle model (quick, nothing to wait for), or, given a model, LGA
// asking it
fs::path one_item(const fs::path& dir, const std::string& name, const std::string& lm = "") {
  return plga::test::write_file(
      dir / (name + ".yaml"), "name: " + name + "\nscenario_dir: " + (plga::test::source_dir() / "scenarios").string() +
                                  "\nlm: " + (lm.empty() ? "{backend: oracle}" : lm) +
                                  "\nseeds: 1\nworkers: 1\ntrain: {epochs: 20}\nruns:\n"
                                  "  - {scenarios: [ripe], methods: [" +
                                  (lm.empty() ? "ceiling" : "lga") + "]}\n");
}

// the files that must be byte-identical however the items were scheduled
const std::vector<std::string> kDeterministic = {"records.jsonl",
                                                 "summary.csv",
                                                 "stats.csv",
                                                 "report.md",
                                                 "figures/success_generic.png",
                                                 "figures/entropy.png",
                                                 "figures/panel_ripe.png",
                                                 "figures/panel_sweepable.png"};

std::string without_context(const fs::path& dir, const std::string& file) {
  if (file != "report.md") return read_file(dir / file);
  const std::string text = read_file(dir / file);
  return text.substr(0, text.find("## Wall time per stage"));  // timing and context differ by design
}

// wait until `dir` holds at least `n` records; false if the process `pid` ended first or a minute passed
bool wait_for_records(const fs::path& dir, int n, pid_t pid);

int count_records(const fs::path& dir) {
  int n = 0;
  if (fs::exists(dir / "items"))
    for (const auto& e : fs::directory_iterator(dir / "items"))
      n += e.path().extension() == ".json" && e.path().string().find(".timing.") == std::string::npos;
  return n;
}

bool wait_for_records(const fs::path& dir, int n, pid_t pid) {
  for (int i = 0; i < 3000; ++i) {
    if (count_records(dir) >= n) return true;
    int status = 0;
    if (::waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  return false;
}

pid_t start_run(const fs::path& experiment, const fs::path& out, const char* workers) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execl(PLGA_CLI, PLGA_CLI, "run", experiment.c_str(), "--workers", workers, "--out", out.c_str(),
            static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

}  // namespace

TEST_CASE("run: results do not depend on the worker count, and shards merge into the same bytes", "[slow]") {
  const fs::path dir = plga::test::temp_dir("run-shards");
  const fs::path x = tiny_experiment(dir);
  const auto one = run_cli("run " + x.string() + " --workers 1 --out " + (dir / "one").string());
  INFO(one.output);
  REQUIRE(one.status == 0);
  REQUIRE_THAT(one.output, Contains("[16/16] favorite-food.p02.active-plga.s1") && Contains("report: "));
  const auto two = run_cli("run " + x.string() + " --workers 2 --out " + (dir / "two").string());
  REQUIRE(two.status == 0);
  const auto s1 = run_cli("run " + x.string() + " --shard 1/2 --out " + (dir / "s1").string());
  const auto s2 = run_cli("run " + x.string() + " --shard 2/2 --workers 1 --out " + (dir / "s2").string());
  INFO(s1.output << s2.output);
  REQUIRE(s1.status == 0);
  REQUIRE_THAT(s1.output, Contains("shard 1/2 complete") && Contains("plga-bench merge"));
  REQUIRE(count_records(dir / "s1") == 8);
  const auto merged =
      run_cli("merge " + (dir / "s1").string() + " " + (dir / "s2").string() + " --out " + (dir / "merged").string());
  INFO(merged.output);
  REQUIRE(merged.status == 0);
  REQUIRE_THAT(merged.output, Contains("16 items"));
  for (const auto& f : kDeterministic) {
    INFO(f);
    REQUIRE(fs::exists(dir / "one" / f));
    REQUIRE(without_context(dir / "two", f) == without_context(dir / "one", f));
    REQUIRE(without_context(dir / "merged", f) == without_context(dir / "one", f));
  }
  const auto summary = nlohmann::json::parse(read_file(dir / "one" / "summary.json"));
  REQUIRE(summary["schema_version"] == 1);
  REQUIRE(summary["context"]["items"] == 16);
  REQUIRE(summary["context"]["language_models"][0].get<std::string>().rfind("offline/", 0) == 0);
  REQUIRE(summary["cells"].size() == 7);
  const std::string html = read_file(dir / "merged" / "report.html");
  REQUIRE_THAT(html, Contains("data:image/png;base64,") && Contains("<h2>Claims</h2>"));
  REQUIRE_THAT(read_file(dir / "one" / "stats.csv"), Contains("generic: plga > lga,ripe,plga,lga,2,2,"));

  // merging half the shards is refused, naming what is missing
  const auto half = run_cli("merge " + (dir / "s1").string() + " --out " + (dir / "half").string());
  REQUIRE(half.status == 2);
  REQUIRE_THAT(half.output, Contains("is missing 8 of 16 items"));

  // a job array resubmitted with another task count would slice the items another way: refused
  const auto resliced = run_cli("run " + x.string() + " --shard 2/3 --out " + (dir / "s2").string());
  REQUIRE(resliced.status == 2);
  REQUIRE_THAT(resliced.output,
               Contains("--shard 2/3: " + (dir / "s2").string() + " was run as shard 2/2, a slicing into 2 parts") &&
                   Contains("--shard 2/2"));
  REQUIRE(run_cli("run " + x.string() + " --shard 2/2 --out " + (dir / "s2").string()).status ==
          0);  // resubmitted alike
}

TEST_CASE("run: an item that trains on an earlier item's inputs loads its policy, with a fresh training's record") {
  // with the oracle model PLGA's mask is the ceiling's: the same data, settings and seed, so the same network
  const fs::path dir = plga::test::temp_dir("run-reuse");
  auto experiment = [&](const std::string& name, const std::string& methods) {
    return plga::test::write_file(dir / (name + ".yaml"),
                                  "name: reuse\nscenario_dir: " + (plga::test::source_dir() / "scenarios").string() +
                                      "\nlm: {backend: oracle}\nseeds: 1\nworkers: 1\ntrain: {epochs: 20}\n"
                                      "runs:\n  - {scenarios: [ripe], methods: [" +
                                      methods + "]}\n");
  };
  const auto both =
      run_cli("run " + experiment("both", "plga, ceiling").string() + " --out " + (dir / "both").string());
  const auto alone = run_cli("run " + experiment("alone", "ceiling").string() + " --out " + (dir / "alone").string());
  INFO(both.output << alone.output);
  REQUIRE(both.status == 0);
  REQUIRE(alone.status == 0);
  auto timing = [&](const std::string& run) {
    return nlohmann::json::parse(read_file(dir / run / "items" / "ripe.ceiling.s0.timing.json"));
  };
  REQUIRE(timing("both")["policy_reused"] == true);
  REQUIRE(timing("alone")["policy_reused"] == false);
  REQUIRE(read_file(dir / "both" / "items" / "ripe.ceiling.s0.json") ==
          read_file(dir / "alone" / "items" / "ripe.ceiling.s0.json"));
  REQUIRE_THAT(read_file(dir / "both" / "report.md"), Contains("1 item loaded the policy an earlier item had trained"));
  REQUIRE_FALSE(fs::exists(dir / "both" / "policies"));  // the sweep is complete: nothing needs them
}

TEST_CASE("run: PLGA_POLICY_CACHE shares trained networks across runs, and must name a directory") {
  const fs::path dir = plga::test::temp_dir("run-policy-cache");
  const fs::path file = one_item(dir, "shared");
  const std::string cache = "PLGA_POLICY_CACHE=" + (dir / "policies").string();
  const auto first = run_cli("run " + file.string() + " --out " + (dir / "first").string(), cache);
  const auto second = run_cli("run " + file.string() + " --out " + (dir / "second").string(), cache);
  INFO(first.output << second.output);
  REQUIRE(first.status == 0);
  REQUIRE(second.status == 0);
  auto timing = [&](const std::string& run) {
    return nlohmann::json::parse(read_file(dir / run / "items" / "ripe.ceiling.s0.timing.json"));
  };
  REQUIRE(timing("first")["policy_reused"] == false);
  REQUIRE(timing("second")["policy_reused"] == true);  // kept after the first run completed
  REQUIRE(read_file(dir / "first" / "records.jsonl") == read_file(dir / "second" / "records.jsonl"));
  REQUIRE_FALSE(fs::exists(dir / "second" / "policies"));

  const auto refused =
      run_cli("run " + file.string() + " --out " + (dir / "third").string(), "PLGA_POLICY_CACHE=" + file.string());
  REQUIRE(refused.status == 2);
  REQUIRE_THAT(refused.output, Contains("PLGA_POLICY_CACHE: '" + file.string() +
                                        "' is not a directory; allowed: a directory, or unset"));
  REQUIRE_FALSE(fs::exists(dir / "third" / "items"));
}

TEST_CASE("run: a record or run log nested too deep to be ours is run again, never a crash") {
  const fs::path dir = plga::test::temp_dir("run-deep-record");
  const fs::path file = one_item(dir, "deep");
  const fs::path out = dir / "out";
  REQUIRE(run_cli("run " + file.string() + " --out " + out.string()).status == 0);
  const std::string record = read_file(out / "items" / "ripe.ceiling.s0.json");
  std::string deep(200000, '[');
  deep.append(200000, ']');
  plga::test::write_file(out / "items" / "ripe.ceiling.s0.json", deep);
  plga::test::write_file(out / "runs.jsonl", deep + "\n");
  const auto again = run_cli("run " + file.string() + " --out " + out.string() + " --shard 1/2");
  INFO(again.output);
  REQUIRE(again.status == 0);
  REQUIRE(read_file(out / "items" / "ripe.ceiling.s0.json") == record);
}

TEST_CASE("run: a rerun after Ctrl-C or kill -9 finishes the rest, and ends with the same bytes", "[slow]") {
  const fs::path dir = plga::test::temp_dir("run-resume");
  const fs::path x = tiny_experiment(dir);
  REQUIRE(run_cli("run " + x.string() + " --workers 1 --out " + (dir / "clean").string()).status == 0);

  for (int signal : {SIGINT, SIGKILL}) {
    const fs::path out = dir / ("stopped" + std::to_string(signal));
    const pid_t pid = start_run(x, out, "1");
    REQUIRE(wait_for_records(out, 2, pid));
    ::kill(pid, signal);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (signal == SIGINT)
      REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 130));
    else
      REQUIRE(WIFSIGNALED(status));
    const int kept = count_records(out);
    INFO("signal " << signal << ", records kept " << kept);
    REQUIRE(kept >= 2);
    REQUIRE(kept < 16);
    const auto rerun = run_cli("run " + x.string() + " --workers 2 --out " + out.string());
    INFO(rerun.output);
    REQUIRE(rerun.status == 0);
    REQUIRE_THAT(rerun.output, Contains(std::to_string(kept) + " already complete"));
    for (const auto& f : kDeterministic) REQUIRE(without_context(out, f) == without_context(dir / "clean", f));
  }
  // workers killed mid-item: their items are recorded failures, the run goes on; --retry-failed redoes them
  {
    const fs::path out = dir / "crashed";
    const pid_t pid = start_run(x, out, "2");
    REQUIRE(wait_for_records(out, 2, pid));
    // a moment after two records appeared both workers are inside their next items (each takes over 0.3 s);
    // right at that moment they may have written a record and not yet replied, which counts as finished
    std::this_thread::sleep_for(std::chrono::milliseconds(150));
    std::istringstream children(
        read_file("/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children"));
    int killed = 0;
    for (long worker; children >> worker; ++killed) ::kill(static_cast<pid_t>(worker), SIGKILL);
    INFO("workers killed: " << killed);
    int status = 0;
    ::waitpid(pid, &status, 0);
    REQUIRE((WIFEXITED(status) && WEXITSTATUS(status) == 0));
    REQUIRE(count_records(out) == 16);
    const std::string records = read_file(out / "records.jsonl");
    int died = 0;
    for (std::size_t at = 0; (at = records.find("the worker process died (signal 9 (Killed)) while running this item",
                                                at)) != std::string::npos;
         ++at)
      ++died;
    REQUIRE(died >= 1);
    REQUIRE_THAT(read_file(out / "report.md"),
                 Contains("Warning: " + std::to_string(died) + " items failed with an error"));
    const auto retried = run_cli("run " + x.string() + " --retry-failed --out " + out.string());
    INFO(retried.output);
    REQUIRE(retried.status == 0);
    REQUIRE_THAT(retried.output, Contains(std::to_string(16 - died) + " already complete") &&
                                     Contains(std::to_string(died) + " to run"));
    for (const auto& f : kDeterministic) REQUIRE(without_context(out, f) == without_context(dir / "clean", f));
  }
  // a third run has nothing left to do
  const auto again = run_cli("run " + x.string() + " --out " + (dir / "clean").string());
  REQUIRE(again.status == 0);
  REQUIRE_THAT(again.output, Contains("16 already complete") && Contains("0 to run"));
}

TEST_CASE("run: an output directory of another experiment or other settings is refused before any work", "[slow]") {
  const fs::path dir = plga::test::temp_dir("run-refuse");
  const fs::path out = dir / "out";
  REQUIRE(run_cli("run " + tiny_experiment(dir).string() + " --seeds 1 --out " + out.string()).status == 0);
  const auto other = run_cli("run " + tiny_experiment(dir, "other").string() + " --out " + out.string());
  REQUIRE(other.status == 2);
  REQUIRE_THAT(other.output, Contains("holds results of experiment 'tiny', not 'other'"));
  const auto changed = run_cli("run " + tiny_experiment(dir, "tiny", "abstraction: {epsilon: 0.5}\n").string() +
                               " --out " + out.string());
  REQUIRE(changed.status == 2);
  REQUIRE_THAT(changed.output,
               Contains("holds a record of ripe.lga.s0 made with different settings (abstraction differ)"));
  REQUIRE(count_records(out) == 8);  // nothing was touched
  // more seeds with the same settings extend the directory
  const auto more = run_cli("run " + tiny_experiment(dir).string() + " --out " + out.string());
  REQUIRE(more.status == 0);
  REQUIRE_THAT(more.output, Contains("8 already complete") && Contains("8 to run"));
  const auto bad = run_cli("run " + tiny_experiment(dir).string() + " --shard 3/2");
  REQUIRE(bad.status == 2);
  REQUIRE_THAT(bad.output, Contains("--shard '3/2' must be K/N"));
  const auto valued = run_cli("run " + tiny_experiment(dir).string() + " --retry-failed=yes");
  REQUIRE(valued.status == 2);
  REQUIRE_THAT(valued.output, Contains("run: --retry-failed takes no value"));
}

TEST_CASE("run: an item over item_timeout is stopped and recorded as failed, and the sweep goes on") {
  const fs::path dir = plga::test::temp_dir("run-timeout");
  const fs::path out = dir / "out";
  const auto r = run_cli("run " + tiny_experiment(dir, "tiny", "item_timeout: 0.05\n").string() + " --seeds 1 --out " +
                         out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  REQUIRE_THAT(r.output, Contains("ran 8 items (8 failed)") && Contains("warning: 8 items failed"));
  REQUIRE_THAT(read_file(out / "records.jsonl"),
               Contains("the item ran longer than item_timeout (0.05 s) and its worker was stopped"));
  REQUIRE_THAT(read_file(out / "report.md"), Contains("Warning: 8 items failed with an error"));
}

TEST_CASE("run: a language model that is down gives recorded failures, never results, and stops the sweep early") {
  // a real HTTP client against a port with no listener: every call is refused
  const int port = plga::test::closed_port();
  const auto dir = plga::test::temp_dir("run-lm-down");
  const fs::path out = dir / "out";
  const auto x = plga::test::write_file(
      dir / "down.yaml", "name: down\nscenario_dir: " + (plga::test::source_dir() / "scenarios").string() +
                             "\nseeds: 3\nworkers: 1\ntrain: {epochs: 5}\n"
                             "lm: {backend: openai, model: test-model, base_url: 'http://127.0.0.1:" +
                             std::to_string(port) +
                             "/v1', retries: 0, timeout: 2}\n"
                             "runs:\n  - {scenarios: [ripe, hot, sweepable], methods: [gcbc, lga, plga]}\n");
  const auto r = run_cli("run " + x.string() + " --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 2);
  CHECK_THAT(r.output, Contains("the language model answered none of the first 3 items that need it") &&
                           Contains("connection") && Contains("--retry-failed"));
  CHECK(count_records(out) < 27);  // stopped before spending the sweep
  int unavailable = 0;
  for (const auto& e : fs::directory_iterator(out / "items")) {
    if (e.path().string().find(".timing.") != std::string::npos) continue;
    const auto record = nlohmann::json::parse(read_file(e.path()));
    if (record["method"] == "gcbc") {
      CHECK(record["error"].is_null());  // GCBC asks no model
      continue;
    }
    INFO(record["item"]);
    REQUIRE(record["error"].is_string());
    CHECK_THAT(record["error"].get<std::string>(),
               Contains("language model unavailable: ") && Contains("got no reply"));
    CHECK(record["success_rate"] == 0.0);
    ++unavailable;
  }
  CHECK(unavailable == 3);
  // still down: --retry-failed tries the failed items again, and stops again
  const auto again = run_cli("run " + x.string() + " --retry-failed --out " + out.string());
  CHECK(again.status == 2);
  CHECK_THAT(again.output, Contains("answered none of the first 3 items"));
}

TEST_CASE("run: temporaries left by a killed writer are removed, a live process's are kept") {
  const auto dir = plga::test::temp_dir("run-stale");
  const fs::path out = dir / "out";
  fs::create_directories(out / "items");
  // no process has PID 2^31 - 1; this test's own PID is alive
  const fs::path stale = plga::test::write_file(out / "items" / "ripe.lga.s0.json.tmp2147483647", "");
  const fs::path live =
      plga::test::write_file(out / "items" / ("ripe.lga.s1.json.tmp" + std::to_string(::getpid())), "");
  const fs::path other = plga::test::write_file(out / "notes.tmp", "mine");  // not a temporary of ours
  const auto r = run_cli("run " + tiny_experiment(dir).string() + " --seeds 1 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  CHECK_FALSE(fs::exists(stale));
  CHECK(fs::exists(live));
  CHECK(fs::exists(other));
}

namespace {
// The reference committed for this CPU family; a family without one gets a warning, and the gate's own
// checks run against a reference written from this very run.
fs::path committed_or_own(const fs::path& out, const std::string& experiment) {
  const fs::path committed = plga::test::reference_for(experiment);
  if (fs::exists(committed)) return committed;
  const fs::path own = out.parent_path() / (experiment + "-own.json");
  WARN("no regression reference for CPU family " << plga::test::cpu_family() << " (" << committed.string()
                                                 << "); checked against this run's own. Commit one with: plga-bench "
                                                 << "check RUN --write-reference " << committed.string()
                                                 << " --tolerance 0.21");
  const auto wrote = run_cli("check " + out.string() + " --write-reference " + own.string() + " --tolerance 0.21");
  REQUIRE(wrote.status == 0);
  return own;
}
}  // namespace

TEST_CASE("bench/quick.yaml passes the regression gate against the committed reference", "[slow]") {
  const fs::path out = plga::test::temp_dir("quick") / "quick";
  const auto run =
      run_cli("run " + (plga::test::source_dir() / "bench" / "quick.yaml").string() + " --out " + out.string());
  INFO(run.output);
  REQUIRE(run.status == 0);
  const fs::path reference = committed_or_own(out, "quick");
  const auto check = run_cli("check " + out.string() + " --against " + reference.string());
  INFO(check.output);
  REQUIRE(check.status == 0);
  REQUIRE_THAT(check.output, Contains("check passed"));

  // the gate fails, naming scenario and method, when a rate moves out of the tolerance
  auto ref = nlohmann::json::parse(read_file(reference));
  ref["cells"][2]["success"] = ref["cells"][2]["success"].get<double>() > 0.5 ? 0.0 : 1.0;
  const fs::path moved = plga::test::write_file(out.parent_path() / "moved.json", ref.dump());
  const auto failed = run_cli("check " + out.string() + " --against " + moved.string());
  REQUIRE(failed.status == 1);
  REQUIRE_THAT(failed.output, Contains("check FAILED: 1 problem") && Contains("ripe plga: success"));
  ref["experiment"] = "paper";
  const auto wrong = run_cli("check " + out.string() + " --against " +
                             plga::test::write_file(out.parent_path() / "wrong.json", ref.dump()).string());
  REQUIRE(wrong.status == 2);
  REQUIRE_THAT(wrong.output, Contains("is a reference for experiment 'paper', but"));
}

TEST_CASE("bench/bounds.yaml (oracle LM): floors stay at chance, ceilings high, and the gate holds its reference",
          "[slow]") {
  const fs::path out = plga::test::temp_dir("bounds") / "bounds";
  const auto run =
      run_cli("run " + (plga::test::source_dir() / "bench" / "bounds.yaml").string() + " --out " + out.string());
  INFO(run.output);
  REQUIRE(run.status == 0);
  const auto summary = nlohmann::json::parse(read_file(out / "summary.json"));
  std::vector<double> outlines;
  for (const auto& c : summary["cells"]) {
    INFO(c["scenario"] << " " << c["method"] << ": " << c["mean"]);
    // one seed of 5 states: chance is 2 or 3 of 5
    if (c["method"] == "floor") CHECK(c["mean"].get<double>() <= 0.6 + 1e-9);
    if (c["method"] == "ceiling") CHECK(c["mean"].get<double>() >= 0.8 - 1e-9);
    if (c["method"] == "outline") outlines.push_back(c["mean"].get<double>());
  }
  // the learned outline floor is a coin where outlines tie, and 5 of 5 heads happen: its mean is the test
  REQUIRE(outlines.size() == 14);
  CHECK(std::accumulate(outlines.begin(), outlines.end(), 0.0) / double(outlines.size()) <= 0.55);
  const fs::path reference = committed_or_own(out, "bounds");
  const auto check = run_cli("check " + out.string() + " --against " + reference.string());
  INFO(check.output);
  REQUIRE(check.status == 0);
  REQUIRE_THAT(check.output, Contains("check passed"));
}

namespace {

std::vector<std::string> listing(const fs::path& dir) {
  std::vector<std::string> names;
  for (const auto& e : fs::recursive_directory_iterator(dir)) names.push_back(fs::relative(e.path(), dir).string());
  std::sort(names.begin(), names.end());
  return names;
}
}  // namespace

TEST_CASE("run: a directory another run holds is refused at once and untouched, and free when it ends") {
  const fs::path dir = plga::test::temp_dir("run-lock");
  const fs::path out = dir / "out", x = one_item(dir, "mine");
  fs::create_directories(out);
  // a live run, as this process plays it: the lock on OUT/.lock and its line
  const int fd = ::open((out / ".lock").c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  REQUIRE(fd >= 0);
  REQUIRE(::flock(fd, LOCK_EX | LOCK_NB) == 0);
  const std::string holder = R"({"pid": 4242, "host": "node7", "started": "2030-01-02T03:04:05Z", "command": "run", )"
                             R"("experiment": "other", "experiment_sha256": "", "shard": 1, "shards": 1})"
                             "\n";
  REQUIRE(::write(fd, holder.data(), holder.size()) == static_cast<ssize_t>(holder.size()));
  const std::string busy = "plga-bench: " + out.string() +
                           " is in use by another plga-bench run (pid 4242 on node7, started 2030-01-02T03:04:05Z); "
                           "wait for it or choose another --out\n";
  for (const std::string& command :
       {"run " + x.string() + " --out " + out.string(), "run " + x.string() + " --shard 2/3 --out " + out.string(),
        "merge " + out.string() + " --out " + out.string()}) {
    INFO(command);
    const auto r = run_cli(command);
    REQUIRE(r.status == 2);
    REQUIRE(r.output == busy);
    REQUIRE(listing(out) == std::vector<std::string>{".lock"});  // nothing written
    REQUIRE(read_file(out / ".lock") == holder);
  }
  // the holder ends; its line stays, as a killed process leaves it, and blocks nothing
  ::close(fd);
  const auto after = run_cli("run " + x.string() + " --out " + out.string());
  INFO(after.output);
  REQUIRE(after.status == 0);
  REQUIRE(count_records(out) == 1);
  REQUIRE_FALSE(fs::exists(out / ".lock"));  // a run that ends removes its lock file
}

TEST_CASE("run: a killed run's lock goes with it, and its workers never hold it", "[slow]") {
  // a server that takes connections and never answers: the run's item waits for its model
  const int server = ::socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  socklen_t len = sizeof addr;
  REQUIRE(::bind(server, reinterpret_cast<sockaddr*>(&addr), sizeof addr) == 0);
  REQUIRE(::getsockname(server, reinterpret_cast<sockaddr*>(&addr), &len) == 0);
  REQUIRE(::listen(server, 16) == 0);
  const fs::path dir = plga::test::temp_dir("run-lock-kill");
  const fs::path out = dir / "out";
  const std::string silent =
      "{backend: openai, model: m, base_url: 'http://127.0.0.1:" + std::to_string(ntohs(addr.sin_port)) +
      "/v1', retries: 0, timeout: 120}";
  const pid_t pid = start_run(one_item(dir, "held", silent), out, "1");
  bool locked = false;
  for (int i = 0; i < 3000 && !locked; ++i) {
    locked = read_file(out / ".lock").find("\"pid\":" + std::to_string(pid) + ",") != std::string::npos;
    if (!locked) std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  REQUIRE(locked);
  const auto other = run_cli("run " + one_item(dir, "other").string() + " --out " + out.string());
  INFO(other.output);
  REQUIRE(other.status == 2);
  REQUIRE_THAT(other.output,
               Contains(out.string() + " is in use by another plga-bench run (pid " + std::to_string(pid) + " on ") &&
                   Contains("; wait for it or choose another --out"));
  // the worker closed its copy of the lock's descriptor
  const std::string children = "/proc/" + std::to_string(pid) + "/task/" + std::to_string(pid) + "/children";
  for (int i = 0; i < 500 && read_file(children).empty(); ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  std::istringstream workers(read_file(children));
  int seen = 0;
  for (long worker; workers >> worker; ++seen) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator("/proc/" + std::to_string(worker) + "/fd", ec))
      CHECK_FALSE(fs::equivalent(e.path(), out / ".lock", ec));
  }
  CHECK(seen == 1);
  ::kill(pid, SIGKILL);
  int status = 0;
  ::waitpid(pid, &status, 0);
  ::close(server);
  REQUIRE(fs::exists(out / ".lock"));  // left behind, and no one holds it
  // the same experiment, now with a model that answers: nothing stands in its way
  const auto rerun = run_cli("run " + one_item(dir, "held").string() + " --out " + out.string());
  INFO(rerun.output);
  REQUIRE(rerun.status == 0);
  REQUIRE_FALSE(fs::exists(out / ".lock"));
}

TEST_CASE("run: two experiments started together into one directory: one runs, the other is refused", "[slow]") {
  const fs::path dir = plga::test::temp_dir("run-lock-race");
  const fs::path out = dir / "out";
  const pid_t a = start_run(one_item(dir, "first"), out, "1");
  const pid_t b = start_run(one_item(dir, "second"), out, "1");
  int sa = 0, sb = 0;
  ::waitpid(a, &sa, 0);
  ::waitpid(b, &sb, 0);
  REQUIRE((WIFEXITED(sa) && WIFEXITED(sb)));
  const std::set<int> statuses = {WEXITSTATUS(sa), WEXITSTATUS(sb)};
  REQUIRE(statuses == std::set<int>{0, 2});  // in use, or (when the first was done) another experiment's
  const std::string winner = WEXITSTATUS(sa) == 0 ? "first" : "second";
  REQUIRE(nlohmann::json::parse(read_file(out / "experiment.json"))["name"] == winner);
  REQUIRE(count_records(out) == 1);
  REQUIRE(fs::exists(out / "items" / "ripe.ceiling.s0.json"));
  const std::string loser = winner == "first" ? "second" : "first";
  REQUIRE_THAT(read_file(out / "runs.jsonl"),
               Contains("\"experiment\":\"" + winner + "\"") && !Contains("\"experiment\":\"" + loser + "\""));
}
