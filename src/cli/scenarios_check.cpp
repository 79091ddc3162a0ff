// plga-bench scenarios --check SCENARIO... [--participant P]: for seeds 0 to 9, every training demonstration
// and every test state of each file, the oracle executed in Bullet and judged by the scenario's success rule
// (what tests/envs/test_scenarios.cpp holds the repository's files to). Writes nothing. A personalised file
// is checked for every participant, or for --participant P.
#include <iostream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "config/participants.hpp"
#include "core/error.hpp"
#include "envs/demos.hpp"
#include "envs/registry.hpp"

namespace plga::cli {
namespace {

constexpr std::uint64_t kCheckSeeds = 10;

struct Tally {
  int demos = 0, tests = 0, successes = 0;
  std::vector<std::string> failures;  ///< "seed 3, test state 2 (context 'far'): why"
};

// the oracle on every demonstration and test state of seeds 0 to 9
Tally check_scenario(const Scenario& scenario, const Catalog& catalog) {
  const auto env = envs::make_env(scenario, catalog);
  Tally t;
  auto count = [&](bool success, const std::string& label, const Scene& scene, const std::string& outcome) {
    t.successes += success;
    if (!success) t.failures.push_back(label + " (context '" + scene.context + "'): " + outcome);
  };
  for (std::uint64_t seed = 0; seed < kCheckSeeds; ++seed) {
    for (const Demo& d : envs::make_demos(scenario, *env, seed)) {
      ++t.demos;
      count(d.success, envs::scene_label(seed, "train demonstration", d.index), d.scene, d.outcome);
    }
    const std::vector<Scene> tests = envs::test_scenes(scenario, seed);
    for (std::size_t i = 0; i < tests.size(); ++i) {
      ++t.tests;
      const envs::Episode e = env->execute(tests[i], env->oracle(tests[i]));
      count(e.success, envs::scene_label(seed, "test state", static_cast<int>(i)), tests[i], e.outcome);
    }
  }
  return t;
}

// the file as each participant plays it (a generic file: as it is)
std::vector<Scenario> as_played(const Scenario& scenario, const Args& args) {
  if (!scenario.personal) return {scenario};
  const Participants& people = Participants::standard();
  if (const auto who = args.get("participant")) return {for_participant(scenario, people, *who)};
  std::vector<Scenario> out;
  for (const auto& p : people.all()) out.push_back(for_participant(scenario, people, p.name));
  return out;
}

}  // namespace

int scenarios_check(const Args& args) {
  for (const char* flag : {"out", "seed"})
    if (args.get(flag))
      throw UserError(std::string("scenarios --check draws seeds 0-9 and writes nothing; remove --") + flag);
  const Catalog& catalog = Catalog::standard();
  int passed = 0, failed = 0, unusable = 0;
  for (const std::string& file : args.positional()) {
    bool clean = true;
    try {
      for (const Scenario& scenario : as_played(Scenario::load(file, catalog), args)) {
        const Tally t = check_scenario(scenario, catalog);
        std::cout << file << (scenario.personal ? ", participant " + scenario.participant : "") << ": "
                  << t.demos + t.tests << " states (" << t.demos << " train demonstrations, " << t.tests
                  << " test states; seeds 0-9), " << t.successes << " oracle successes, " << t.failures.size()
                  << " failures\n";
        for (const auto& f : t.failures) std::cout << "  FAILED " << f << "\n";
        std::cout << std::flush;
        clean = clean && t.failures.empty();
      }
    } catch (const UserError& e) {
      std::cout << file << ": cannot be checked: " << e.what() << "\n" << std::flush;
      ++unusable;
      continue;
    }
    ++(clean ? passed : failed);
  }
  std::cout << "scenarios --check: " << args.positional().size() << " file(s): " << passed << " passed, " << failed
            << " with oracle failures, " << unusable << " cannot be checked\n";
  return unusable > 0 ? 2 : failed > 0 ? 1 : 0;
}

}  // namespace plga::cli
