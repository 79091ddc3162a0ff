// Experiment files: strict loading, every refusal with its message, and the work items they expand into.
#include <catch2/catch.hpp>

#include <set>

#include "core/error.hpp"
#include "harness/experiment.hpp"
#include "harness/runner.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
using plga::harness::load_experiment;
namespace fs = std::filesystem;

namespace {

// an experiment file in a fresh directory, its scenarios from the repository
fs::path experiment_file(const std::string& body) {
  const fs::path dir = plga::test::temp_dir("experiment");
  return plga::test::write_file(
      dir / "x.yaml", "name: x\nscenario_dir: " + (plga::test::source_dir() / "scenarios").string() + "\n" + body);
}

std::string refusal(const std::string& body) {
  try {
    load_experiment(experiment_file(body));
  } catch (const plga::UserError& e) {
    return e.what();
  }
  return "(loaded)";
}

const std::string kRuns = "runs:\n  - {scenarios: [ripe], methods: [lga, plga]}\n";

}  // namespace

TEST_CASE("an experiment expands into items in a fixed order, participants included") {
  const auto x = load_experiment(
      experiment_file("seeds: 2\nruns:\n  - {scenarios: [ripe], methods: [plga, lga]}\n"
                      "  - {scenarios: [favorite-food], methods: [active-plga], participants: [p02, p01]}\n"));
  const auto items = x.items();
  std::vector<std::string> ids;
  for (const auto& i : items) ids.push_back(i.id());
  REQUIRE(ids == std::vector<std::string>{"ripe.plga.s0", "ripe.plga.s1", "ripe.lga.s0", "ripe.lga.s1",
                                          "favorite-food.p02.active-plga.s0", "favorite-food.p02.active-plga.s1",
                                          "favorite-food.p01.active-plga.s0", "favorite-food.p01.active-plga.s1"});
  for (std::size_t i = 0; i < items.size(); ++i) REQUIRE(items[i].index == i);
  REQUIRE(x.scenario_for(items[4]).participant == "p02");
  REQUIRE(x.train.epochs == 750);  // the paper's settings by default
  REQUIRE(x.lm.backend == "offline");
}

TEST_CASE("item configurations differ exactly where results can") {
  const auto a = load_experiment(experiment_file("seeds: [0, 1]\n" + kRuns));
  const auto b = load_experiment(experiment_file("seeds: [0, 1]\ntrain: {epochs: 10}\n" + kRuns));
  const auto c = load_experiment(
      experiment_file("seeds: [0, 1]\nworkers: 1\noverrides:\n  ripe: {counts: {test_states: 3}}\n" + kRuns));
  const auto item = a.items().front();
  REQUIRE(plga::harness::config_sha256(a, item) ==
          plga::harness::config_sha256(load_experiment(experiment_file("seeds: [0, 1]\nworkers: 2\n" + kRuns)), item));
  REQUIRE(plga::harness::config_sha256(a, item) != plga::harness::config_sha256(b, item));
  REQUIRE(plga::harness::config_sha256(a, item) != plga::harness::config_sha256(c, item));
  REQUIRE(c.runs.front().scenario.test_states == 3);
}

TEST_CASE("bad experiments are refused before any work, naming the field and what is allowed") {
  CHECK_THAT(refusal("seeds: []\n" + kRuns),
             Contains("x.yaml:3:8: field 'seeds'") && Contains("the seed list is empty"));
  CHECK_THAT(refusal("seeds: 1\nruns:\n  - {scenarios: [rpie], methods: [plga]}\n"),
             Contains("scenario 'rpie' is not known") && Contains("did you mean 'ripe'") && Contains("favorite-food"));
  {
    const auto empty = plga::test::temp_dir("no-scenarios");
    fs::create_directories(empty / "scenarios");
    const auto x = plga::test::write_file(empty / "x.yaml", "name: x\nscenario_dir: scenarios\nseeds: 1\n" + kRuns);
    CHECK_THROWS_WITH(load_experiment(x), Contains("allowed: none (scenario_dir " + (empty / "scenarios").string() +
                                                   " holds no .yaml file), or a path"));
  }
  CHECK_THAT(refusal("seeds: 1\nruns:\n  - {scenarios: [ripe], methods: [plgaa]}\n"),
             Contains("field 'runs[0].methods[0]'") && Contains("'plgaa'") && Contains("active-plga"));
  CHECK_THAT(refusal("seeds: 1\nlm: {backend: gpt}\n" + kRuns), Contains("field 'lm.backend'") && Contains("openai"));
  CHECK_THAT(refusal("seeds: 1\nruns:\n  - {scenarios: [favorite-food], methods: [plga], participants: [p99]}\n"),
             Contains("'p99'") && Contains("p01"));
  CHECK_THAT(refusal("seeds: 1\nruns:\n  - {scenarios: [ripe], methods: [plga], participants: [p01]}\n"),
             Contains("'ripe' is generic"));
  CHECK_THAT(refusal("seeds: 1\nruns:\n  - {scenarios: [ripe, ripe], methods: [plga]}\n"),
             Contains("'ripe' is in two runs"));
  CHECK_THAT(refusal("seeds: 1\nruns:\n  - {scenarios: [ripe], methods: [plga, plga]}\n"),
             Contains("method 'plga' is listed twice"));
  CHECK_THAT(refusal("seeds: 1\nruns:\n  - {scenarios: [favorite-food], methods: [plga], participants: [p01, p01]}\n"),
             Contains("participant 'p01' is listed twice"));
  CHECK_THAT(refusal("seeds: [0, 0]\n" + kRuns), Contains("seed 0 is listed twice"));
  CHECK_THAT(refusal("seeds: 1\nhuman: tty\n" + kRuns), Contains("set workers: 1"));
  CHECK_THAT(refusal("seeds: 1\ntrain: {epochs: -1}\n" + kRuns), Contains("field 'train'") && Contains("epochs"));
  CHECK_THAT(refusal("seeds: 1\nlm: {backend: offline, model: gpt-4}\n" + kRuns),
             Contains("belongs to the openai backend"));
  CHECK_THAT(refusal("seeds: 1\noverrides:\n  hot: {counts: {test_states: 3}}\n" + kRuns), Contains("no run uses"));
  CHECK_THAT(refusal("seeds: 1\noverrides:\n  ripe: {command: hi}\n" + kRuns), Contains("unknown key 'command'"));
  CHECK_THAT(refusal("seeds: 1\nseed: 2\n" + kRuns), Contains("unknown key 'seed'") && Contains("seeds"));
  CHECK_THAT(refusal("seeds: 1\nruns: []\n"), Contains("at least one run"));
}

TEST_CASE("seed lists and shards from the command line") {
  using plga::harness::parse_seeds;
  REQUIRE(parse_seeds("3", "--seeds") == std::vector<std::uint64_t>{0, 1, 2});
  REQUIRE(parse_seeds("4,7", "--seeds") == std::vector<std::uint64_t>{4, 7});
  REQUIRE(parse_seeds("10-12", "--seeds") == std::vector<std::uint64_t>{10, 11, 12});
  REQUIRE_THROWS_WITH(parse_seeds("0", "--seeds"), Contains("--seeds: the seed list is empty"));
  REQUIRE_THROWS_WITH(parse_seeds("a", "--seeds"), Contains("'a' is not a non-negative integer"));
  const auto s = plga::harness::parse_shard("2/3");
  REQUIRE((s.index == 2 && s.count == 3));
  plga::harness::WorkItem item;
  item.index = 4;
  REQUIRE(s.has(item));
  REQUIRE_THROWS_WITH(plga::harness::parse_shard("4/3"), Contains("1 <= K <= N"));
  REQUIRE_THROWS_WITH(plga::harness::parse_shard("1"), Contains("K/N"));
}

TEST_CASE("the committed experiment files load, with the paper's shape") {
  const auto paper = load_experiment(plga::test::source_dir() / "bench" / "paper.yaml");
  REQUIRE(paper.items().size() == 9 * 5 * 3 + 3 * 7 * 3 * 12);  // the methods, each with its floor and ceiling
  REQUIRE(paper.seeds == std::vector<std::uint64_t>{0, 1, 2});
  REQUIRE(paper.lm.backend == "offline");
  const auto oracle = load_experiment(plga::test::source_dir() / "bench" / "paper-oracle.yaml");
  // the oracle sweep adds the outline floor (it asks no language model, so one sweep measures it for both)
  REQUIRE(oracle.items().size() == paper.items().size() + (9 + 3 * 12) * 3);
  REQUIRE(oracle.lm.backend == "oracle");
  const auto quick = load_experiment(plga::test::source_dir() / "bench" / "quick.yaml");
  REQUIRE(quick.items().size() == 9 * 3 + 3 * 5);
  // the same shape: every scenario and method of the paper's sweep (the bounds are bench/bounds.yaml's)
  std::set<std::string> a, b;
  for (const auto& i : paper.items())
    if (i.built_in && !plga::abstraction::is_bound(*i.built_in)) a.insert(i.scenario + "/" + i.method);
  for (const auto& i : quick.items()) b.insert(i.scenario + "/" + i.method);
  REQUIRE(a == b);
}

TEST_CASE("an external method is declared once and named in runs, its items pointing at answers files") {
  const auto x =
      load_experiment(experiment_file("seeds: 2\nexternal:\n  my-cnn: {answers: answers/cnn, description: a CNN}\n"
                                      "runs:\n  - {scenarios: [ripe], methods: [lga, my-cnn]}\n"));
  const auto items = x.items();
  REQUIRE(items.size() == 4);
  REQUIRE(items[2].id() == "ripe.my-cnn.s0");
  REQUIRE(items[2].method == "my-cnn");
  REQUIRE(!items[2].built_in);
  REQUIRE(items[0].built_in == plga::abstraction::Method::lga);
  REQUIRE(x.answers_file(items[2]) == x.file.parent_path() / "answers" / "cnn" / "ripe.my-cnn.s0.json");
  REQUIRE(x.to_json()["external"][0]["answers"] == "answers/cnn");  // as written: no machine's path in results
  // the answers decide the item's result: another file is another configuration
  const std::string missing = plga::harness::config_sha256(x, items[2]);
  fs::create_directories(x.answers_file(items[2]).parent_path());
  plga::test::write_file(x.answers_file(items[2]), "{}");
  REQUIRE(plga::harness::config_sha256(x, items[2]) != missing);
  REQUIRE(plga::harness::config_sha256(x, items[0]) != plga::harness::config_sha256(x, items[2]));
}

TEST_CASE("external methods are refused with the field and what is allowed") {
  REQUIRE_THAT(refusal("seeds: 1\nexternal:\n  My.CNN: {answers: a}\n" + kRuns),
               Contains("field 'external.My.CNN'") && Contains("a name is 1..64 of a-z, 0-9, '-' and '_'"));
  REQUIRE_THAT(refusal("seeds: 1\nexternal:\n  plga: {answers: a}\n" + kRuns),
               Contains("external method 'plga' has a built-in method's name") && Contains("active-plga"));
  REQUIRE_THAT(refusal("seeds: 1\nexternal:\n  cnn: {answer: a}\nruns:\n  - {scenarios: [ripe], methods: [cnn]}\n"),
               Contains("'answer'") && Contains("answers, description"));
  REQUIRE_THAT(refusal("seeds: 1\nexternal:\n  cnn: {answers: ''}\nruns:\n  - {scenarios: [ripe], methods: [cnn]}\n"),
               Contains("expected a directory of answers files"));
  REQUIRE_THAT(refusal("seeds: 1\nexternal:\n  cnn: {answers: a}\n" + kRuns),
               Contains("external method 'cnn' is in no run's methods"));
  REQUIRE_THAT(refusal("seeds: 1\nexternal:\n  cnn: {answers: a}\nruns:\n  - {scenarios: [ripe], methods: [cnm]}\n"),
               Contains("'cnm'") && Contains("cnn") && Contains("active-plga"));
  REQUIRE_THAT(
      refusal("seeds: 1\nexternal:\n  cnn: {answers: a}\nruns:\n  - {scenarios: [ripe], methods: [cnn, cnn]}\n"),
      Contains("method 'cnn' is listed twice"));
}
