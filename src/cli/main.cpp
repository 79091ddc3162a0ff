// plga-bench: the command-line entry point. User errors end with one line on stderr and exit status 2.
#include <iostream>
#include <string>
#include <vector>

#include "abstraction/methods.hpp"
#include "cli/commands.hpp"
#include "core/error.hpp"
#include "core/io.hpp"
#include "lm/backends.hpp"

namespace {

// Every command: its name, its function and its usage lines. Dispatch, --help, COMMAND --help and the
// unknown-command message all read this one table.
struct Command {
  const char* name;
  int (*run)(const std::vector<std::string>& argv);
  const char* usage;
};

const std::vector<Command>& commands() {
  static const std::vector<Command> table = {
      {"run", plga::cli::run_command,
       R"(  plga-bench run EXPERIMENT [--out DIR] [--workers N] [--seeds N|A,B|A-B] [--shard K/N] [--retry-failed]
      an experiment file (bench/*.yaml): every scenario x method x seed (x participant) on N worker
      processes, resumable (rerun the same command after Ctrl-C or a kill); then records.jsonl,
      summary.csv/json, stats.csv, figures/ and report.md/html in DIR (default results/runs/NAME)
)"},
      {"merge", plga::cli::merge_command,
       R"(  plga-bench merge DIR... --out DIR
      join the directories of --shard runs into one, byte-identical to a single run, and report
)"},
      {"check", plga::cli::check_command,
       R"(  plga-bench check RUN_DIR --against REFERENCE [--allow-unchecked]
      exit 1, naming scenario and method, when a success rate is outside the reference's tolerance, a
      cell has errored items, or a cell of the run is not in the reference (--allow-unchecked: a warning)
  plga-bench check RUN_DIR --write-reference FILE [--tolerance T]
      make a reference from a finished run (default tolerance 0.21: one test trial in five)
)"},
      {"render", plga::cli::render_command,
       R"(  plga-bench render SCENARIO [--seed N] [--context NAME] [--features type:texture,...] [--participant P] --out DIR
      top-down RGB, segmentation, caption (feature set) and mask of one sampled scene
)"},
      {"demos", plga::cli::demos_command,
       R"(  plga-bench demos SCENARIO [--seed N] [--participant P] --out DIR
      oracle demonstrations executed in Bullet: demos.jsonl and contact_sheet.png
)"},
      {"export", plga::cli::export_command,
       R"(  plga-bench export SCENARIO --format hdf5 [--seed N] [--participant P] [--features relevant|language|all] --out FILE
      the demonstrations as robomimic-style HDF5: data/demo_i/obs/{rgb,segmentation,mask}, actions, rewards,
      dones, with the scenario's config and its SHA-256 as attributes (docs/python.md)
)"},
      {"scenarios", plga::cli::scenarios_command,
       R"(  plga-bench scenarios SCENARIO... [--seed N] --out DIR
      the scenario table (DIR/scenarios.md) and a contact sheet per scenario (DIR/images/scenarios/);
      every file is loaded and drawn first, and nothing is written when one fails
      personalised scenarios take --participant P (assets/participants/; default: the first)
  plga-bench scenarios --check SCENARIO... [--participant P]
      the oracle on every training demonstration and test state of seeds 0-9, executed in Bullet and
      judged by the success rule: per file the states, the successes and each failure; writes nothing;
      exit 1 when the oracle fails, 2 when a file cannot be loaded or drawn (personalised: every
      participant, or P)
)"},
      {"train-eval", plga::cli::train_eval_command,
       R"(  plga-bench train-eval SCENARIO --method @METHODS@ [--lm @BACKENDS@]
                     [--seed N] [--participant P] [--human simulated|tty] [--epochs N] --out DIR
      one work item: demonstrations, the method's abstraction, a policy trained on them, the test states
      executed; record.json, rollouts.png (observation and action beside the policy's input)
)"},
      {"catalog", plga::cli::catalog_command,
       R"(  plga-bench catalog --out DIR
      every object type and texture as the camera sees them (types.png, textures.png)
)"},
      {"lm", plga::cli::lm_command,
       R"(  plga-bench lm ask [--backend @BACKENDS@] --user TEXT [--system TEXT] [--scenario FILE] [backend flags]
      one prompt to a language model: the reply, its usage, and what the parsers read in it
  plga-bench lm eval SCENARIO... [--seed N] [--participant P] [--backend @BACKENDS@] [--json FILE] [backend flags]
      per scenario, what a sweep's PLGA item of seed N (default 0) asks: the top preference of its
      first Delta pair, its entropy in bits, precision, recall and F1 of the abstraction answers
      (PLGA: with the preference, against `relevant`; LGA: command only), the floor (LGA's
      answers against `relevant`) and whether PLGA's mask is exactly the relevant set
      backend flags: --model M --base-url URL --api-key-env NAME --timeout S --retries N
                     --cache PATH --cache-mode read_write|replay|off
)"},
      {"data", plga::cli::data_command,
       R"(  plga-bench data prepare
      convert the GloVe vectors fetched by scripts/setup.sh into data/glove-100d.bin (+ checksum)
)"},
      {"cache", plga::cli::cache_command,
       R"(  plga-bench cache stats PATH [--json]
      entries, distinct keys, torn and invalid lines, bytes and counts per backend/model of a response cache
  plga-bench cache export PATH --out FILE
      the valid entries of a cache, one per key, sorted by key
  plga-bench cache merge OUT IN...
      several caches into one (first entry for a key wins), sorted by key
)"},
  };
  return table;
}

const Command* find_command(const std::string& name) {
  for (const Command& c : commands())
    if (name == c.name) return &c;
  return nullptr;
}

// a command's usage lines with the method and backend lists of their tables (abstraction/methods.cpp,
// lm/backends.cpp) in place of @METHODS@ and @BACKENDS@
std::string usage_of(const Command& c) {
  std::string methods, backends, text = c.usage;
  for (const auto& m : plga::abstraction::methods())
    if (!m.bound) methods += std::string(methods.empty() ? "" : "|") + m.name;
  for (const auto& b : plga::lm::known_backends()) backends += (backends.empty() ? "" : "|") + b;
  for (const auto& [token, value] :
       {std::pair<std::string, std::string>{"@METHODS@", methods}, {"@BACKENDS@", backends}})
    for (std::size_t at; (at = text.find(token)) != std::string::npos;) text.replace(at, token.size(), value);
  return text;
}

std::string usage() {
  std::string text = "plga-bench: Preference-Conditioned Language-Guided Abstraction benchmark\n\nusage:\n";
  for (const Command& c : commands()) text += usage_of(c);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  const std::vector<std::string> args(argv + 1, argv + argc);
  if (args.empty() || args[0] == "--help" || args[0] == "-h" || args[0] == "help") {
    std::cout << usage();
    return args.empty() ? 2 : 0;
  }
  if (args[0] == "--version") {
    const auto build = plga::build_info();
    std::cout << "plga-bench " << build.value("version", "?") << " (git " << build.value("git_revision", "?") << ", "
              << build.value("build_type", "?") << ")\n";
    return 0;
  }
  const std::string name = args[0];
  const Command* command = find_command(name);
  const std::vector<std::string> rest(args.begin() + 1, args.end());
  for (const auto& a : rest)
    if ((a == "--help" || a == "-h") && command) {
      std::cout << "usage:\n" << usage_of(*command);
      return 0;
    }
  try {
    if (command) return command->run(rest);
    std::string known;
    for (const Command& c : commands()) known += std::string(known.empty() ? "" : ", ") + c.name;
    throw plga::UserError("unknown command '" + name + "'; commands: " + known + " (see plga-bench --help)");
  } catch (const plga::UserError& e) {
    std::cerr << "plga-bench: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "plga-bench: internal error: " << e.what() << "\n";
    return 1;
  }
}
