#include "harness/runner.hpp"

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <deque>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include <sched.h>
#include <unistd.h>

#include <opencv2/imgproc.hpp>

#include "abstraction/human.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/io.hpp"
#include "core/json.hpp"
#include "envs/demos.hpp"
#include "harness/external.hpp"
#include "harness/pool.hpp"
#include "harness/run_dir.hpp"
#include "harness/train_eval.hpp"
#include "render/image_io.hpp"
#include "render/sheets.hpp"

namespace plga::harness {
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

Shard parse_shard(const std::string& text) {
  const auto slash = text.find('/');
  try {
    if (slash != std::string::npos) {
      std::size_t a = 0, b = 0;
      const int k = std::stoi(text.substr(0, slash), &a), n = std::stoi(text.substr(slash + 1), &b);
      if (a == slash && b == text.size() - slash - 1 && n >= 1 && k >= 1 && k <= n) return {k, n};
    }
  } catch (const std::exception&) {
  }
  throw UserError("--shard '" + text + "' must be K/N with 1 <= K <= N (e.g. 2/8 runs the second of eight slices)");
}

std::string config_sha256(const Experiment& experiment, const WorkItem& item) {
  return sha256_hex(experiment.item_config(item).dump());
}

namespace {

// items that need the language model, all unanswered, after which a run stops early
constexpr int kLmProbeItems = 3;

volatile std::sig_atomic_t g_signals = 0;
extern "C" void on_stop_signal(int) { g_signals = g_signals + 1; }

// SIGINT and SIGTERM count into g_signals while a run lasts (the loop decides what they mean); the handlers
// before it come back however the run ends
struct StopSignals {
  struct sigaction old_int {
  }, old_term{};
  StopSignals() {
    g_signals = 0;
    struct sigaction stop {};
    stop.sa_handler = on_stop_signal;
    stop.sa_flags = SA_RESTART;  // poll() still returns EINTR; writes and waitpid resume
    ::sigaction(SIGINT, &stop, &old_int);
    ::sigaction(SIGTERM, &stop, &old_term);
    std::signal(SIGPIPE, SIG_IGN);
  }
  ~StopSignals() {
    ::sigaction(SIGINT, &old_int, nullptr);
    ::sigaction(SIGTERM, &old_term, nullptr);
  }
  StopSignals(const StopSignals&) = delete;
  StopSignals& operator=(const StopSignals&) = delete;
};

std::string clock_text(double seconds) {
  const long s = static_cast<long>(seconds + 0.5);
  std::ostringstream out;
  if (s >= 3600)
    out << s / 3600 << ":" << std::setw(2) << std::setfill('0') << (s / 60) % 60;
  else
    out << s / 60;
  out << ":" << std::setw(2) << std::setfill('0') << s % 60;
  return out.str();
}

nlohmann::json item_header(const Experiment& x, const WorkItem& item) {
  return {{"schema_version", kRecordSchemaVersion}, {"item", item.id()}, {"config_sha256", config_sha256(x, item)}};
}

void write_images(const fs::path& out, const WorkItem& item, const Scenario& s, const Trial& t) {
  const render::Camera camera{s.settings.workspace, t.rgb.cols, t.rgb.rows};
  cv::Mat input = t.input, big;
  if (input.channels() == 1) cv::cvtColor(input, input, cv::COLOR_GRAY2RGB);
  cv::resize(input, big, t.rgb.size(), 0, 0, cv::INTER_NEAREST);
  render::write_png(results_layout::image(out, item.id(), "obs"), t.rgb);
  render::write_png(results_layout::image(out, item.id(), "input"), big);
  render::write_png(results_layout::image(out, item.id(), "action"),
                    render::draw_action(t.rgb, camera, t.action, &t.executed, 1));
}

// where trained networks are shared: the run's own policies/ (removed when the run is complete), or the
// directory PLGA_POLICY_CACHE names, kept across runs (the tests share one); records are the same either way
fs::path policy_cache(const fs::path& out) {
  const char* dir = std::getenv("PLGA_POLICY_CACHE");
  return dir && *dir ? fs::path(dir) : results_layout::policies(out);
}

// a set PLGA_POLICY_CACHE must name a directory this run can make or use
void check_policy_cache() {
  const char* dir = std::getenv("PLGA_POLICY_CACHE");
  if (!dir || !*dir) return;
  const fs::file_status status = path_status(dir, "PLGA_POLICY_CACHE", "a directory, or unset");
  if (fs::exists(status) && !fs::is_directory(status))
    throw UserError(std::string("PLGA_POLICY_CACHE: '") + dir + "' is not a directory; allowed: a directory, or unset");
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw UserError(std::string("PLGA_POLICY_CACHE: cannot make the directory '") + dir + "': " + ec.message());
}

// a built-in method's item trains and tests its policy; an external one's executes its answers
TrainEvalResult execute_item(const Experiment& x, const WorkItem& item, const Scenario& s, const fs::path& out,
                             SeenMemo& memo) {
  if (!item.built_in) return evaluate_external(s, item.method, item.seed, x.answers_file(item));
  const lm::GroundTruth truth = ground_truth(s);
  const auto model = lm::make_model(x.lm, &truth);
  const auto human = abstraction::make_human(x.human, s, std::cin, std::cerr);  // stdout is the progress
  TrainEvalConfig config;
  config.method = *item.built_in;
  config.seed = item.seed;
  config.train = x.train;
  config.head = x.head;
  config.abstraction = x.abstraction;
  config.policy_cache = policy_cache(out);
  config.seen_memo = &memo;
  return train_eval(s, config, *model, human.get());
}

// one item, in a worker: the record is written last, so its presence means the item is complete
void run_item(const Experiment& x, const WorkItem& item, const fs::path& out, SeenMemo& memo) {
  const auto start = Clock::now();
  const nlohmann::json header = item_header(x, item);  // the configuration as the item starts
  nlohmann::json record, seconds = nlohmann::json::object();
  std::string renderer;
  bool policy_reused = false;
  try {
    const Scenario s = x.scenario_for(item);
    const TrainEvalResult r = execute_item(x, item, s, out, memo);
    record = r.record;
    seconds = r.timing;
    renderer = r.renderer;
    policy_reused = r.policy_reused;
    if (r.error.empty() && !r.tests.empty()) {
      try {  // pictures for the report's panels; a picture that cannot be written does not fail the item
        write_images(out, item, s, r.tests.front());
      } catch (const std::exception& e) {
        record["images_error"] = e.what();
      }
    }
  } catch (const std::exception& e) {  // the model or the human could not even be made: a recorded failure
    record = failed_record(item, e.what());
  }
  record.update(header);
  seconds["total"] = std::chrono::duration<double>(Clock::now() - start).count();
  write_json_atomic(results_layout::timing(out, item.id()), {{"item", item.id()},
                                                             {"seconds", seconds},
                                                             {"policy_reused", policy_reused},
                                                             {"renderer", renderer},
                                                             {"host", host_name()},
                                                             {"build", build_info()}});
  write_json_atomic(results_layout::record(out, item.id()), record);
}

// what a run directory's files and the answers files are, for a path the file system cannot resolve
constexpr std::string_view kRunFileAllowed = "a file plga-bench run writes (or none)";
constexpr std::string_view kAnswersAllowed = "a JSON file written by plga_bench.evaluate or plga_bench.run (or none)";

nlohmann::json read_json_or_null(const fs::path& file) {
  if (!path_exists(file, "record", kRunFileAllowed)) return nullptr;
  const std::string text = read_text_file(file, "record");
  if (json_too_deep_at(text) != std::string::npos) return nullptr;  // not a record of ours: it reruns
  nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
  if (j.is_discarded()) return nullptr;
  return j;
}

// refuse slicing OUT's items another way than before: shard 2/2 over a directory that shard 2/4 began runs
// a slice that overlaps the other shards' and misses some items (a job array resubmitted with another count)
void check_shard_count(const fs::path& out, const Shard& shard) {
  if (shard.whole() || !path_exists(out / "runs.jsonl", "run log", kRunFileAllowed)) return;
  std::istringstream lines(read_text_file(out / "runs.jsonl", "run log"));
  for (std::string line; std::getline(lines, line);) {
    if (json_too_deep_at(line) != std::string::npos) continue;  // not a line of ours, as a torn one
    const nlohmann::json run = nlohmann::json::parse(line, nullptr, false);
    if (!run.is_object() || !run.contains("shard") || !run["shard"].is_string()) continue;
    const std::string before = run["shard"];
    const auto slash = before.find('/');
    if (slash == std::string::npos || before.substr(slash + 1) == "1" ||
        before.substr(slash + 1) == std::to_string(shard.count))
      continue;
    throw UserError("--shard " + shard.text() + ": " + out.string() + " was run as shard " + before +
                    ", a slicing into " + before.substr(slash + 1) +
                    " parts; give the same N as before (e.g. --shard " + std::to_string(shard.index) + "/" +
                    before.substr(slash + 1) + "), or another --out");
  }
}

// refuse an OUT that holds another experiment, or records of these items made with other settings
void check_out_dir(const Experiment& x, const fs::path& out, const std::vector<WorkItem>& all) {
  const fs::path saved = out / "experiment.json";
  nlohmann::json before;
  if (path_exists(saved, "experiment file", kRunFileAllowed)) {
    const std::string text = read_text_file(saved, "experiment file");
    if (json_too_deep_at(text) == std::string::npos) before = nlohmann::json::parse(text, nullptr, false);
    if (before.is_null() || before.is_discarded() || !before.is_object() || !before.contains("name") ||
        !before["name"].is_string())
      throw UserError(saved.string() + " is not an experiment file written by plga-bench; give another --out");
    if (before["name"] != x.name)
      throw UserError(out.string() + " holds results of experiment '" + before["name"].get<std::string>() + "', not '" +
                      x.name + "'; give another --out, or remove it");
  }
  const nlohmann::json now = x.to_json();
  for (const WorkItem& item : all) {
    const nlohmann::json r = read_json_or_null(results_layout::record(out, item.id()));
    if (!r.is_object()) continue;  // rerun it
    const bool answers = !item.built_in && path_exists(x.answers_file(item), "answers file", kAnswersAllowed);
    if (r.contains("config_sha256") && r["config_sha256"] == config_sha256(x, item)) continue;
    std::string fields;
    for (const char* key : {"lm", "human", "train", "policy", "abstraction"})
      if (before.contains(key) && before[key] != now[key]) fields += std::string(fields.empty() ? "" : ", ") + key;
    for (const auto& run : now["runs"])
      for (const auto& old : before.value("runs", nlohmann::json::array()))
        if (old["scenario"] == run["scenario"] && old.value("scenario_sha256", "") != run.value("scenario_sha256", ""))
          fields += (fields.empty() ? "scenario " : ", scenario ") + run["scenario"].get<std::string>();
    if (!item.built_in && !answers)
      throw UserError(out.string() + " holds a record of " + item.id() + " made from the answers file " +
                      x.answers_file(item).string() + ", which is missing now; restore it, or give another --out");
    if (!item.built_in)
      throw UserError(out.string() + " holds a record of " + item.id() + " made from other answers (" +
                      x.answers_file(item).string() + " changed, or the scenario did); give another --out, or remove " +
                      results_layout::record(out, item.id()).string() + " to judge the new answers there");
    throw UserError(out.string() + " holds a record of " + item.id() + " made with different settings" +
                    (fields.empty()
                         ? std::string(" (the scenario, catalog, prompt, participant or vector files changed)")
                         : " (" + fields + " differ)") +
                    "; give another --out to keep both, or remove " + out.string());
  }
}

// an item needs running unless it has a readable record (without an error, when retrying failures)
bool needs_run(const fs::path& out, const WorkItem& item, bool retry_failed) {
  const nlohmann::json r = read_json_or_null(results_layout::record(out, item.id()));
  if (!r.is_object()) return true;
  return retry_failed && has_error(r);
}

class Progress {
 public:
  Progress(std::ostream& log, bool bar, std::size_t total, std::size_t reused)
      : log_(log), bar_(bar), total_(total), done_(reused), start_(Clock::now()) {}

  void finished(const WorkItem& item, const nlohmann::json& record, double seconds) {
    ++done_;
    ++ran_;
    const bool failed = has_error(record);
    if (bar_) {
      if (failed) {
        clear();
        log_ << "failed: " << item.id() << ": " << record["error"].get<std::string>() << "\n";
      }
      return;
    }
    log_ << "[" << done_ << "/" << total_ << "] " << item.id() << " "
         << (failed ? "FAILED: " + record["error"].get<std::string>() : "success " + rate(record)) << " (" << std::fixed
         << std::setprecision(1) << seconds << " s)" << std::endl;
  }

  void draw(const std::vector<std::string>& running) {
    if (!bar_) return;
    const double elapsed = std::chrono::duration<double>(Clock::now() - start_).count();
    const std::size_t left = total_ - done_;
    std::string eta = "?";
    if (ran_ > 0) eta = clock_text(elapsed / static_cast<double>(ran_) * static_cast<double>(left));
    constexpr int width = 24;
    const int filled = total_ ? static_cast<int>(width * done_ / total_) : width;
    std::ostringstream text;
    text << "[" << std::string(static_cast<std::size_t>(filled), '#')
         << std::string(static_cast<std::size_t>(width - filled), '-') << "] " << done_ << "/" << total_ << "  elapsed "
         << clock_text(elapsed) << "  ETA " << eta;
    for (std::size_t i = 0; i < running.size(); ++i) text << (i ? ", " : "  running ") << running[i];
    std::string line = text.str();
    if (line.size() > 150) line = line.substr(0, 147) + "...";
    log_ << "\r\033[K" << line << std::flush;
    drawn_ = true;
  }

  void clear() {
    if (bar_ && drawn_) log_ << "\r\033[K" << std::flush;
    drawn_ = false;
  }

 private:
  static std::string rate(const nlohmann::json& record) {
    std::ostringstream s;
    s << std::fixed << std::setprecision(2) << record.value("success_rate", 0.0);
    return s.str();
  }
  std::ostream& log_;
  bool bar_;
  std::size_t total_, done_, ran_ = 0;
  Clock::time_point start_;
  bool drawn_ = false;
};

// the CPUs this process may use (Slurm and containers restrict them), not all the machine has
int core_count() {
  cpu_set_t set;
  CPU_ZERO(&set);
  if (::sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return CPU_COUNT(&set);
  const long n = ::sysconf(_SC_NPROCESSORS_ONLN);
  return n > 0 ? static_cast<int>(n) : 1;
}

// refuse, before any work, external items whose answers files are missing or do not fit them (a file that
// changes after this check fails its item instead)
void check_answers(const Experiment& x, const std::vector<WorkItem>& all, const std::deque<std::size_t>& queue) {
  std::size_t missing = 0, external = 0;
  std::string first_missing;
  for (std::size_t index : queue) {
    const WorkItem& item = all[index];
    if (item.built_in) continue;
    ++external;
    const fs::path file = x.answers_file(item);
    if (!path_exists(file, "answers file", kAnswersAllowed)) {
      if (missing++ == 0) first_missing = file.string();
      continue;
    }
    const Scenario s = x.scenario_for(item);
    (void)read_answers(file, s, item.method, item.seed, envs::test_scenes(s, item.seed).size());
  }
  if (missing)
    throw UserError(std::to_string(missing) + " of the " + std::to_string(external) +
                    " external items to run have no answers file (first: " + first_missing +
                    "); write them with plga_bench.evaluate(..., out=DIR) for each item, or let plga_bench.run(..., " +
                    "policies={NAME: policy}) write them");
}

}  // namespace

// The life of a sweep in order: plan and refuse before any work, start the workers (pool.cpp), hand out
// items until done or stopped, record deaths, log the invocation. Long because the stop rules (signals, an
// unavailable language model, item timeouts) share its state.
RunOutcome run_experiment(const Experiment& x, const RunOptions& options, std::ostream& log) {
  const auto start = Clock::now();
  const fs::path out = options.out;
  const std::vector<WorkItem> all = x.items();
  const nlohmann::json effective = x.to_json();
  RunOutcome result;
  // before any check of OUT: what another run writes there meanwhile would not be checked
  result.lock = std::make_shared<const RunDirLock>(
      out, RunDirUse{"run", x.name, sha256_hex(effective.dump()), options.shard.index, options.shard.count});
  if (!result.lock->unsupported().empty())
    log << "warning: " << (out / ".lock").string() << " cannot be locked (" << result.lock->unsupported()
        << "): nothing keeps another run out of " << out.string() << " while this one lasts" << std::endl;
  check_out_dir(x, out, all);
  check_shard_count(out, options.shard);
  std::deque<std::size_t> queue;
  for (const WorkItem& item : all) {
    if (!options.shard.has(item)) continue;
    ++result.planned;
    if (needs_run(out, item, options.retry_failed))
      queue.push_back(item.index);
    else
      ++result.reused;
  }
  check_answers(x, all, queue);
  check_policy_cache();
  ensure_output_dir(out);
  remove_stale_temporaries(out);  // what a run killed mid-write (or a full disk) left behind
  ensure_output_dir(out / "items");
  ensure_output_dir(out / "images");
  write_json_atomic(out / "experiment.json", effective);
  // make the language model once before any work: a bad endpoint, a missing replay cache or missing data
  // is refused here, and the offline model's lexicon, loaded now, is shared by every forked worker
  // (an experiment of external methods only needs none)
  for (const WorkItem& item : all)
    if (item.built_in && abstraction::uses_lm(*item.built_in)) {
      const lm::GroundTruth truth = ground_truth(x.scenario_for(item));
      (void)lm::make_model(x.lm, &truth);
      break;
    }
  const int wanted = x.workers > 0 ? x.workers : core_count();
  result.workers = std::max(1, std::min<int>(wanted, static_cast<int>(std::max<std::size_t>(queue.size(), 1))));
  log << "experiment " << x.name << (options.shard.whole() ? "" : " shard " + options.shard.text()) << ": "
      << result.planned << " items, " << result.reused << " already complete in " << out.string() << ", "
      << queue.size() << " to run on " << result.workers << " worker" << (result.workers == 1 ? "" : "s") << std::endl;

  const StopSignals signals;

  // each worker runs its items (the other methods of a scenario and seed reuse its demonstrations and test
  // states, in its own copy of the memo); a failure to write a record ends the worker, whose death records it
  SeenMemo memo;
  WorkerPool pool(
      [&](std::size_t index) {
        try {
          run_item(x, all.at(index), out, memo);
        } catch (const std::exception& e) {  // e.g. the disk is full: say why, then let the parent record it
          std::cerr << "\nplga-bench worker: " << all.at(index).id() << ": " << e.what() << std::endl;
          throw;
        }
      },
      log);
  if (result.lock->fd() >= 0) pool.close_in_workers(result.lock->fd());
  if (!queue.empty())
    for (int i = 0; i < result.workers; ++i) pool.spawn();

  Progress progress(log, options.progress_bar, result.planned, result.reused);
  bool stopping = false, abandoned = false;
  // a language model that answers none of the first items that need it would only fill the sweep with
  // recorded failures: stop early and say why
  int lm_answered = 0, lm_unavailable = 0;
  std::string lm_why;
  auto finish = [&](std::size_t index, double seconds) {
    const WorkItem& item = all[index];
    const nlohmann::json record =
        nlohmann::json::parse(read_text_file(results_layout::record(out, item.id()), "record"));
    ++result.ran;
    if (has_error(record)) ++result.failed;
    progress.finished(item, record, seconds);
    if (!item.built_in || !abstraction::uses_lm(*item.built_in)) return;
    const std::string error = has_error(record) ? record["error"].get<std::string>() : "";
    if (error.rfind(kLmUnavailable, 0) != 0) {
      ++lm_answered;
    } else if (++lm_unavailable == 1) {
      lm_why = error.substr(kLmUnavailable.size());
    }
    if (lm_answered == 0 && lm_unavailable == kLmProbeItems && !stopping) {
      stopping = true;
      result.lm_unavailable = "the language model answered none of the first " + std::to_string(kLmProbeItems) +
                              " items that need it (" + lm_why + "); stopped before spending the sweep. Check the " +
                              "experiment's lm settings, then rerun the same command with --retry-failed";
      progress.clear();
      log << "stopping: " << result.lm_unavailable << std::endl;
    }
  };
  // a worker that died: its item becomes a recorded failure (unless we are stopping)
  auto died = [&](const WorkerPool::Event& e) {
    const WorkItem& item = all[e.index];
    if (!needs_run(out, item, false)) return finish(e.index, e.seconds);  // it wrote its record, then died
    if (stopping) return;
    std::ostringstream limit;
    limit << x.item_timeout_s;
    nlohmann::json record = failed_record(
        item, (e.timed_out ? "the item ran longer than item_timeout (" + limit.str() + " s) and its worker was stopped"
                           : "the worker process died (" + e.why + ") while running this item") +
                  "; rerun with --retry-failed to try it again");
    record.update(item_header(x, item));
    write_json_atomic(results_layout::record(out, item.id()), record);
    finish(e.index, e.seconds);
  };

  for (;;) {
    if (g_signals >= 1 && !stopping) {
      stopping = true;
      progress.clear();
      log << "stopping: no new items; waiting for the running ones (Ctrl-C again abandons them)" << std::endl;
    }
    if (g_signals >= 2) {
      abandoned = true;
      pool.kill_all();
      break;
    }
    if (!stopping && !queue.empty()) pool.replace_dead();
    if (!stopping) pool.feed(queue);
    std::vector<std::string> running;
    for (std::size_t index : pool.running()) running.push_back(all[index].id());
    if (running.empty() && (queue.empty() || stopping)) break;
    pool.kill_overdue(x.item_timeout_s);  // its death below records why
    progress.draw(running);
    for (const WorkerPool::Event& e : pool.wait(500)) e.died ? died(e) : finish(e.index, e.seconds);
  }
  progress.clear();
  pool.close_all();

  result.interrupted = (stopping || abandoned) && result.lm_unavailable.empty();
  result.wall_seconds = std::chrono::duration<double>(Clock::now() - start).count();
  result.complete =
      std::none_of(all.begin(), all.end(), [&](const WorkItem& item) { return needs_run(out, item, false); });
  if (result.complete) {  // every item has its record: no one needs the shared policies any more
    std::error_code ignored;
    fs::remove_all(results_layout::policies(out), ignored);
  }
  std::ofstream(out / "runs.jsonl", std::ios::app) << nlohmann::json{{"experiment", x.name},
                                                                     {"shard", options.shard.text()},
                                                                     {"workers", result.workers},
                                                                     {"ran", result.ran},
                                                                     {"reused", result.reused},
                                                                     {"failed", result.failed},
                                                                     {"interrupted", result.interrupted},
                                                                     {"wall_seconds", result.wall_seconds},
                                                                     {"host", host_name()},
                                                                     {"build", build_info()}}
                                                          .dump()
                                                   << "\n";
  return result;
}

}  // namespace plga::harness
