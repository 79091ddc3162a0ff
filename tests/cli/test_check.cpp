// The regression gate: references that break the rules of docs/results.md ("Reference files") are refused
// with exit status 2 naming the file and the field, and the cells of a run that a reference does not check
// fail the check unless --allow-unchecked. The run is fabricated as check reads it (summary.json), so no
// case trains anything; bench/quick.yaml against its committed reference is in test_run.cpp.
#include <catch2/catch.hpp>

#include <algorithm>
#include <utility>

#include <nlohmann/json.hpp>

#include "support.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
using nlohmann::json;
namespace fs = std::filesystem;

namespace {

using Run = plga::test::CliRun;
using plga::test::require_one_line;
using plga::test::run_cli;

// a finished run of three ripe cells (gcbc 0.2, lga 0.6, plga 0.8) and the reference the CLI writes from it
struct Gate {
  fs::path dir = plga::test::temp_dir("check");
  fs::path run = dir / "run";
  json good;
  int written = 0;

  Gate() {
    fs::create_directories(run);
    json cells = json::array();
    for (const auto& [method, mean] :
         std::vector<std::pair<std::string, double>>{{"gcbc", 0.2}, {"lga", 0.6}, {"plga", 0.8}})
      cells.push_back({{"scenario", "ripe"}, {"method", method}, {"mean", mean}, {"n", 1}, {"errors", 0}});
    write_summary({{"schema_version", 1},
                   {"experiment", "tiny"},
                   {"context",
                    {{"git_revisions", json::array({"abc"})},
                     {"hosts", json::array({"h"})},
                     {"language_models", json::array({"offline/m"})}}},
                   {"cells", cells}});
    const Run wrote = run_cli("check " + run.string() + " --write-reference " + (dir / "made.json").string());
    INFO(wrote.output);
    REQUIRE(wrote.status == 0);
    good = json::parse(plga::test::read_file(dir / "made.json"));
    REQUIRE(good["cells"].size() == 3);
  }
  void write_summary(const json& summary) const { plga::test::write_file(run / "summary.json", summary.dump()); }
  json summary() const { return json::parse(plga::test::read_file(run / "summary.json")); }
  // `good` with the value at `pointer` replaced
  json with(const std::string& pointer, const json& value) const {
    json r = good;
    r[json::json_pointer(pointer)] = value;
    return r;
  }
  // check the run against `reference`, written to a file of its own: the file's name and what the CLI did
  std::pair<std::string, Run> check(const json& reference, const std::string& flags = "") {
    const fs::path file = dir / ("ref" + std::to_string(written++) + ".json");
    plga::test::write_file(file, reference.dump());
    return {file.string(), run_cli("check " + run.string() + " --against " + file.string() + flags)};
  }
};

}  // namespace

TEST_CASE("check: a reference written from the run passes it, and names nothing") {
  Gate g;
  const auto [file, r] = g.check(g.good);
  REQUIRE(r.status == 0);
  REQUIRE(r.output == "check passed: " + g.run.string() + " matches " + file + "\n");
}

TEST_CASE("check: a reference outside the rules of docs/results.md is refused, naming the file and the field") {
  Gate g;
  struct Case {
    json reference;
    std::string message;
  };
  json twice = g.good;
  twice["cells"].push_back(g.good["cells"][1]);
  json unnamed = g.good;
  unnamed["cells"][2].erase("method");
  json unversioned = g.good;
  unversioned.erase("schema_version");
  for (const Case& c : std::vector<Case>{
           {g.with("/tolerance", 1e9), "field 'tolerance' is 1000000000.0; allowed: a number in [0, 1]"},
           {g.with("/tolerance", -1), "field 'tolerance' is -1; allowed: a number in [0, 1]"},
           {g.with("/tolerance", "0.1"), "field 'tolerance' is '0.1'; allowed: a number in [0, 1]"},
           {g.with("/cells", json::array()),
            "field 'cells' is []; allowed: a non-empty list of {scenario, method, success, n[, tolerance]}"},
           {twice, "field 'cells[3]' is ripe lga again (as cells[1]); allowed: each scenario x method once"},
           {g.with("/cells/0/tolerance", 2), "field 'cells[0].tolerance' is 2; allowed: a number in [0, 1]"},
           {g.with("/cells/1/success", 1.5), "field 'cells[1].success' is 1.5; allowed: a number in [0, 1]"},
           {g.with("/cells/0/n", 0), "field 'cells[0].n' is 0; allowed: a positive integer (the cell's items)"},
           {g.with("/cells/0/n", 1.5), "field 'cells[0].n' is 1.5; allowed: a positive integer"},
           {unnamed, "field 'cells[2].method' is missing; allowed: the method's name"},
           {g.with("/cells/0/scenario", 7), "field 'cells[0].scenario' is 7; allowed: the scenario's name"},
           {g.with("/overall/tolerance", -0.5), "field 'overall.tolerance' is -0.5; allowed: a number in [0, 1]"},
           {g.with("/overall", 0.4), "field 'overall' is 0.4; allowed: an object {success, tolerance}"},
           {g.with("/schema_version", 2), "field 'schema_version' is 2; allowed: 1"},
           {unversioned, "field 'schema_version' is missing; allowed: 1"},
           {g.with("/experiment", nullptr), "field 'experiment' is null; allowed: the experiment's name"},
       }) {
    const auto [file, r] = g.check(c.reference);
    INFO(c.reference.dump());
    require_one_line(r);
    REQUIRE_THAT(r.output, StartsWith("plga-bench: check: " + file + ": " + c.message));
  }
  const auto [file, r] = g.check(g.with("/experiment", "paper"));
  require_one_line(r);
  REQUIRE_THAT(r.output, Contains("check: " + file + " is a reference for experiment 'paper', but " + g.run.string() +
                                  " ran 'tiny'"));
}

TEST_CASE("check: a cell of the run the reference leaves out fails the check, or warns with --allow-unchecked") {
  Gate g;
  json partial = g.good;
  partial["cells"].erase(0);  // ripe gcbc
  const auto [file, r] = g.check(partial);
  REQUIRE(r.status == 1);
  REQUIRE(r.output == "check FAILED: 1 problem against " + file +
                          "\n  the reference does not check ripe gcbc (1 of the run's 3 cells); --allow-unchecked "
                          "makes this a warning\n");
  const auto [allowed_file, allowed] = g.check(partial, " --allow-unchecked");
  REQUIRE(allowed.status == 0);
  REQUIRE(allowed.output ==
          "warning: the reference does not check ripe gcbc (1 of the run's 3 cells)\n"
          "check passed: " +
              g.run.string() + " matches " + allowed_file + "\n");

  // a cell of the reference the run lacks fails as before, and the cell it replaced is named too
  json renamed = g.good;
  renamed["cells"][0]["method"] = "floor";
  const auto [renamed_file, missing] = g.check(renamed);
  REQUIRE(missing.status == 1);
  REQUIRE_THAT(missing.output, Contains("check FAILED: 2 problems") &&
                                   Contains("ripe floor: missing from the run (the reference expects success 0.20)") &&
                                   Contains("the reference does not check ripe gcbc"));

  // errored items fail the check in every cell of the run, checked or not
  json summary = g.summary();
  summary["cells"][0]["errors"] = 1;
  g.write_summary(summary);
  const auto [errored_file, failed] = g.check(partial, " --allow-unchecked");
  REQUIRE(failed.status == 1);
  REQUIRE_THAT(failed.output, Contains("ripe gcbc: 1 item(s) failed with an error (see records.jsonl)") &&
                                  Contains("warning: the reference does not check ripe gcbc"));
}

TEST_CASE("check: --allow-unchecked goes with --against only") {
  Gate g;
  const Run r =
      run_cli("check " + g.run.string() + " --write-reference " + (g.dir / "x.json").string() + " --allow-unchecked");
  require_one_line(r);
  REQUIRE_THAT(r.output, Contains("check: --allow-unchecked goes with --against"));
  REQUIRE_FALSE(fs::exists(g.dir / "x.json"));
}
