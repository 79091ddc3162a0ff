// plga-bench: the command-line entry point. User errors end with one line on stderr and exit status 2.
#include <iostream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/io.hpp"

namespace {

constexpr const char* kUsage = R"(plga-bench: Preference-Conditioned Language-Guided Abstraction benchmark

usage:
  plga-bench run EXPERIMENT [--out DIR] [--workers N] [--seeds N|A,B|A-B] [--shard K/N] [--retry-failed]
      an experiment file (bench/*.yaml): every scenario x method x seed (x participant) on N worker
      processes, resumable (rerun the same command after Ctrl-C or a kill); then records.jsonl,
      summary.csv/json, stats.csv, figures/ and report.md/html in DIR (default results/runs/NAME)
  plga-bench merge DIR... --out DIR
      join the directories of --shard runs into one, byte-identical to a single run, and report
  plga-bench check RUN_DIR --against REFERENCE
      exit 1, naming scenario and method, when a success rate is outside the reference's tolerance
  plga-bench check RUN_DIR --write-reference FILE [--tolerance T]
      make a reference from a finished run (default tolerance 0.21: one test trial in five)
  plga-bench render SCENARIO [--seed N] [--context NAME] [--features type:texture,...] [--participant P] --out DIR
      top-down RGB, segmentation, caption (feature set) and mask of one sampled scene
  plga-bench demos SCENARIO [--seed N] [--participant P] --out DIR
      oracle demonstrations executed in Bullet: demos.jsonl and contact_sheet.png
  plga-bench export SCENARIO --format hdf5 [--seed N] [--participant P] [--features relevant|language|all] --out FILE
      the demonstrations as robomimic-style HDF5: data/demo_i/obs/{rgb,segmentation,mask}, actions, rewards,
      dones, with the scenario's config and its SHA-256 as attributes (docs/python.md)
  plga-bench scenarios SCENARIO... [--seed N] --out DIR
      the scenario table (DIR/scenarios.md) and a contact sheet per scenario (DIR/images/scenarios/)
      personalised scenarios take --participant P (assets/participants/; default: the first)
  plga-bench train-eval SCENARIO --method gcbc|lga|plga|active-plga|active-lga [--lm offline|oracle|openai]
                     [--seed N] [--participant P] [--human simulated|tty] [--epochs N] --out DIR
      one work item: demonstrations, the method's abstraction, a policy trained on them, the test states
      executed; record.json, rollouts.png (observation and action beside the policy's input)
  plga-bench catalog --out DIR
      every object type and texture as the camera sees them (types.png, textures.png)
  plga-bench lm ask [--backend offline|oracle|openai] --user TEXT [--system TEXT] [--scenario FILE] [backend flags]
      one prompt to a language model: the reply, its usage, and what the parsers read in it
  plga-bench lm eval SCENARIO... [--seed N] [--participant P] [--backend offline|oracle|openai] [--json FILE] [backend flags]
      per scenario, what a sweep's PLGA item of seed N (default 0) asks: the top preference of its
      first Delta pair, its entropy in bits, precision, recall and F1 of the abstraction answers
      (PLGA: with the preference, against `relevant`; LGA: command only), the floor (LGA's
      answers against `relevant`) and whether PLGA's mask is exactly the relevant set
      backend flags: --model M --base-url URL --api-key-env NAME --timeout S --retries N
                     --cache PATH --cache-mode read_write|replay|off
  plga-bench data prepare
      convert the GloVe vectors fetched by scripts/setup.sh into data/glove-100d.bin (+ checksum)
  plga-bench cache stats PATH [--json]
      entries, distinct keys, torn and invalid lines, bytes and counts per backend/model of a response cache
  plga-bench cache export PATH --out FILE
      the valid entries of a cache, one per key, sorted by key
  plga-bench cache merge OUT IN...
      several caches into one (first entry for a key wins), sorted by key
)";

// the usage lines of one command: each "  plga-bench COMMAND" line of kUsage and the lines indented under it
std::string usage_of(const std::string& command) {
  const std::string text(kUsage), head = "  plga-bench " + command;
  std::string out;
  bool in = false;
  for (std::size_t at = 0, nl; at < text.size(); at = nl + 1) {
    nl = text.find('\n', at);
    if (nl == std::string::npos) nl = text.size();
    const std::string line = text.substr(at, nl - at);
    if (line.rfind("  plga-bench ", 0) == 0) in = line.rfind(head, 0) == 0 && (line.size() == head.size() || line[head.size()] == ' ');
    if (in) out += line + "\n";
  }
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << kUsage;
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    const auto build = plga::build_info();
    std::cout << "plga-bench " << build.value("version", "?") << " (git " << build.value("git_revision", "?") << ", "
              << build.value("build_type", "?") << ")\n";
    return 0;
  }
  const std::string command = args[0];
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  for (const auto& a : rest)
    if ((a == "--help" || a == "-h") && !usage_of(command).empty()) {
      std::cout << "usage:\n" << usage_of(command);
      return 0;
    }
  try {
    if (command == "render") return plga::cli::render_command(rest);
    if (command == "demos") return plga::cli::demos_command(rest);
    if (command == "export") return plga::cli::export_command(rest);
    if (command == "scenarios") return plga::cli::scenarios_command(rest);
    if (command == "train-eval") return plga::cli::train_eval_command(rest);
    if (command == "catalog") return plga::cli::catalog_command(rest);
    if (command == "cache") return plga::cli::cache_command(rest);
    if (command == "lm") return plga::cli::lm_command(rest);
    if (command == "data") return plga::cli::data_command(rest);
    if (command == "run") return plga::cli::run_command(rest);
    if (command == "merge") return plga::cli::merge_command(rest);
    if (command == "check") return plga::cli::check_command(rest);
    throw plga::UserError("unknown command '" + command +
                          "'; commands: run, merge, check, render, demos, export, scenarios, train-eval, catalog, lm, cache, data (see plga-bench --help)");
  } catch (const plga::UserError& e) {
    std::cerr << "plga-bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "plga-bench: internal error: " << e.what() << "\n";
    return 1;
  }
}
