// plga-bench run EXPERIMENT [--out DIR] [--workers N] [--seeds S] [--shard K/N] [--retry-failed]
// plga-bench merge DIR... --out DIR
// plga-bench check RUN_DIR --against REFERENCE [--allow-unchecked] | --write-reference FILE [--tolerance T]
#include <iomanip>
#include <iostream>

#include <unistd.h>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/io.hpp"
#include "harness/run_dir.hpp"
#include "harness/runner.hpp"
#include "results/results.hpp"

namespace plga::cli {
namespace fs = std::filesystem;

namespace {

constexpr std::string_view kResultsDirAllowed = "a results directory written by plga-bench run or merge";

void print_summary(const results::Aggregate& a, const fs::path& out) {
  std::cout << "success (mean +- SE over items):\n";
  for (const results::Cell& c : a.cells)
    std::cout << "  " << std::left << std::setw(18) << c.scenario << std::setw(13) << c.method << std::right
              << std::fixed << std::setprecision(2) << c.mean << " +- " << c.se << "  (n " << c.rates.size()
              << (c.errors ? ", " + std::to_string(c.errors) + " errors" : "") << ")\n";
  int failed = 0;
  for (const auto& r : a.records) failed += r.error.has_value();
  if (failed)
    std::cout << "warning: " << failed << " items failed with an error; they count as 0 success (see the report)\n";
  std::cout << "report: " << (out / "report.html").string() << " (and report.md, summary.csv, stats.csv, figures/)\n";
}

}  // namespace

int run_command(const std::vector<std::string>& argv) {
  const Args args("run", argv, {"out", "workers", "seeds", "shard"}, {"retry-failed"});
  harness::ExperimentOverrides overrides;
  if (auto s = args.get("seeds")) overrides.seeds = harness::parse_seeds(*s, "--seeds");
  if (args.get("workers")) {
    const auto w = args.get_u64("workers", 0);
    if (w < 1 || w > 256) throw UserError("--workers must be in 1..256, got " + std::to_string(w));
    overrides.workers = static_cast<int>(w);
  }
  const harness::Experiment experiment = harness::load_experiment(args.one_positional("experiment file"), overrides);
  harness::RunOptions options;
  options.out = args.get("out").value_or("results/runs/" + experiment.name);
  if (auto s = args.get("shard")) options.shard = harness::parse_shard(*s);
  options.retry_failed = args.has("retry-failed");
  // a person answering at the terminal needs it to themselves
  options.progress_bar = ::isatty(STDERR_FILENO) == 1 && experiment.human != abstraction::HumanKind::tty;
  const harness::RunOutcome r = harness::run_experiment(experiment, options, std::cerr);
  std::cerr << "ran " << r.ran << " items (" << r.failed << " failed) in " << std::fixed << std::setprecision(1)
            << r.wall_seconds << " s on " << r.workers << " workers; " << r.reused << " were already complete\n";
  if (!r.lm_unavailable.empty()) throw UserError(r.lm_unavailable);
  if (r.interrupted) {
    std::cerr << "interrupted: " << r.reused + r.ran << " of " << r.planned
              << " items are complete and kept; run the same command again to finish the rest\n";
    return 130;
  }
  if (!r.complete) {
    std::cout << "shard " << options.shard.text() << " complete in " << options.out.string()
              << "; when every shard has finished: plga-bench merge DIR... --out DIR\n";
    return 0;
  }
  const results::Aggregate a = results::aggregate(options.out);
  results::write_results(options.out, a);
  print_summary(a, options.out);
  return 0;
}

int merge_command(const std::vector<std::string>& argv) {
  const Args args("merge", argv, {"out"});
  std::vector<fs::path> inputs(args.positional().begin(), args.positional().end());
  const fs::path out = args.require("out");
  for (const fs::path& in : inputs)
    if (fs::is_directory(path_status(in, "merge: input", kResultsDirAllowed)))
      (void)path_status(in / "experiment.json", "merge: input file", kResultsDirAllowed);
  // held until the report is written: a run or another merge into OUT meanwhile is refused
  const harness::RunDirLock lock(out, {"merge", "", "", 1, 1});
  if (!lock.unsupported().empty())
    std::cerr << "warning: " << (out / ".lock").string() << " cannot be locked (" << lock.unsupported()
              << "): nothing keeps a run out of " << out.string() << " while this merge lasts\n";
  const std::size_t have = results::merge_results(inputs, out);
  const results::Aggregate a = results::aggregate(out);  // UserError naming what is missing
  results::write_results(out, a);
  std::cout << "merged " << inputs.size() << " directories: " << have << " items in " << out.string() << "\n";
  print_summary(a, out);
  return 0;
}

int check_command(const std::vector<std::string>& argv) {
  const Args args("check", argv, {"against", "write-reference", "tolerance"}, {"allow-unchecked"});
  const fs::path run = args.one_positional("results directory");
  if (fs::is_directory(path_status(run, "check: results directory", kResultsDirAllowed)))
    (void)path_status(run / "summary.json", "check: results file", kResultsDirAllowed);
  if (auto file = args.get("write-reference")) {
    if (args.get("against")) throw UserError("check: give --against or --write-reference, not both");
    if (args.has("allow-unchecked")) throw UserError("check: --allow-unchecked goes with --against");
    double tolerance = 0.21;
    if (auto t = args.get("tolerance")) {
      // parsed whole: "0.2abc" and "nan" are refused, not read as 0.2 or a comparison that never fails
      std::size_t used = 0;
      try {
        tolerance = std::stod(*t, &used);
      } catch (const std::exception&) {
        used = 0;
      }
      if (used != t->size() || !(tolerance >= 0.0 && tolerance <= 1.0))
        throw UserError("--tolerance must be a number in [0, 1], got '" + *t + "'");
    }
    write_json_atomic(*file, results::make_reference(run, tolerance));
    std::cout << "reference written to " << *file << " (tolerance " << tolerance << ")\n";
    return 0;
  }
  if (args.get("tolerance"))
    throw UserError("check: --tolerance goes with --write-reference (a reference states its own)");
  const fs::path reference = args.require("against");
  const results::CheckOutcome outcome = results::check_against(run, reference, args.has("allow-unchecked"));
  for (const auto& w : outcome.warnings) std::cout << "warning: " << w << "\n";
  const std::vector<std::string>& problems = outcome.problems;
  if (problems.empty()) {
    std::cout << "check passed: " << run.string() << " matches " << reference.string() << "\n";
    return 0;
  }
  std::cout << "check FAILED: " << problems.size() << " problem" << (problems.size() == 1 ? "" : "s") << " against "
            << reference.string() << "\n";
  for (const auto& p : problems) std::cout << "  " << p << "\n";
  return 1;
}

}  // namespace plga::cli
