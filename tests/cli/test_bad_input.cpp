// The bad-input suite: every way a hostile or careless user can feed plga-bench something it cannot use
// (files, YAML, flags, result directories, knowledge data) ends in one line naming the input and what is
// allowed, with exit status 2, and writes nothing (docs/reliability.md); the language-model and signal
// faults are in test_run.cpp, the loaders' own cases in config/, lm/ and harness/.
#include <catch2/catch.hpp>

#include <sys/stat.h>
#include <algorithm>

#include "core/hash.hpp"
#include "lm/http_server.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
namespace fs = std::filesystem;

namespace {

using Run = plga::test::CliRun;
using plga::test::require_one_line;
using plga::test::run_cli;

std::string ripe() { return plga::test::ripe_yaml().string(); }

}  // namespace

TEST_CASE("bad input: scenario files, flags and numbers end with one clear line and exit status 2") {
  const auto dir = plga::test::temp_dir("bad");
  SECTION("missing scenario file") {
    const Run r = run_cli("demos /nonexistent.yaml --out " + (dir / "o").string());
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("YAML file '/nonexistent.yaml' cannot be read"));
  }
  SECTION("malformed YAML") {
    plga::test::write_file(dir / "broken.yaml", "name: ripe\nfamily: [pick\n");
    const Run r = run_cli("render " + (dir / "broken.yaml").string() + " --out " + (dir / "o").string());
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("broken.yaml:") && Contains("malformed YAML"));
  }
  SECTION("unknown texture in the scenario, and nothing written") {
    std::string text = plga::test::read_file(plga::test::ripe_yaml());
    text.replace(text.find("texture: green,"), 15, "texture: grene,");
    plga::test::write_file(dir / "typo.yaml", text);
    const Run r = run_cli("demos " + (dir / "typo.yaml").string() + " --out " + (dir / "typo-out").string());
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("typo.yaml:21:") && Contains("texture 'grene' is not in the catalog") &&
                               Contains("did you mean 'green'?"));
    REQUIRE_FALSE(fs::exists(dir / "typo-out"));
  }
  SECTION("impossible layout") {
    std::string text = plga::test::read_file(plga::test::ripe_yaml());
    text.replace(text.find("slots: [3, 4]}"), 14, "slots: [5]}");
    plga::test::write_file(dir / "crowded.yaml", text);
    const Run r = run_cli("demos " + (dir / "crowded.yaml").string() + " --out " + (dir / "o").string());
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("impossible layout"));
  }
  SECTION("unwritable output directory") {
    plga::test::write_file(dir / "a-file", "x");
    const Run r = run_cli("demos " + ripe() + " --out " + (dir / "a-file" / "sub").string());
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("output directory '" + (dir / "a-file" / "sub").string() + "' cannot be created"));
  }
  SECTION("unknown option and bad seed") {
    const Run r = run_cli("render " + ripe() + " --sed 3 --out " + (dir / "o").string());
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("unknown option --sed (did you mean --seed?)"));
    const Run s = run_cli("render " + ripe() + " --seed -1 --out " + (dir / "o").string());
    require_one_line(s);
    REQUIRE_THAT(s.output, Contains("--seed must be a non-negative integer, got '-1'"));
  }
  SECTION("unknown command") {
    const Run r = run_cli("juggle");
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("unknown command 'juggle'"));
  }
  SECTION("numbers parsed whole and bounded where they enter, with one set of bounds") {
    const Run retries =
        run_cli("lm ask --backend openai --base-url http://127.0.0.1:9/v1 --retries 99999999999 --user hi");
    require_one_line(retries);
    REQUIRE_THAT(retries.output, Contains("--retries must be in 0..100, got '99999999999'"));
    const Run timeout = run_cli("lm ask --backend openai --base-url http://127.0.0.1:9/v1 --timeout 1e9 --user hi");
    require_one_line(timeout);
    REQUIRE_THAT(timeout.output, Contains("--timeout must be in (0, 3600] s, got '1e9'"));
    for (const std::string bad : {"0.2abc", "nan", "-0.1", "2"}) {
      const Run t = run_cli("check " + dir.string() + " --write-reference " + (dir / "ref.json").string() +
                            " --tolerance " + bad);
      require_one_line(t);
      REQUIRE_THAT(t.output, Contains("--tolerance must be a number in [0, 1], got '" + bad + "'"));
    }
    REQUIRE_FALSE(fs::exists(dir / "ref.json"));
    const auto x = plga::test::write_file(
        dir / "huge.yaml",
        "name: huge\nscenario_dir: " + (plga::test::source_dir() / "scenarios").string() +
            "\nseeds: 1\ntrain: {batch: 2147483647}\nruns:\n  - {scenarios: [ripe], methods: [lga]}\n");
    const Run batch = run_cli("run " + x.string() + " --out " + (dir / "huge-out").string());
    require_one_line(batch);
    REQUIRE_THAT(batch.output,
                 Contains("huge.yaml:4:8: field 'train'") && Contains("'batch' must be in 1..4096, got 2147483647"));
  }
}

TEST_CASE("bad input: a free object with no room names the file, context, seed, scene and what it drew") {
  const auto dir = plga::test::temp_dir("no-room");
  const std::string block =
      "      - {role: distractor, type: block, texture: red, area: {x: [0.4375, 0.4375], y: [-0.0625, -0.0625]}}\n";
  SECTION("in the test: scenarios writes nothing, not even the files before it") {
    // the block may only stand on the goal (slot 5), so it never finds a place
    std::string text = plga::test::small_ripe_yaml("crowded");
    const std::string goal = "texture: blue,     slots: [5]}\n";
    REQUIRE(text.rfind(goal) != std::string::npos);
    text.insert(text.rfind(goal) + goal.size(), block);
    const auto file = plga::test::write_file(dir / "crowded.yaml", text);
    const Run r = run_cli("scenarios " + ripe() + " " + file.string() + " --seed 4 --out " + (dir / "o").string());
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("plga-bench: " + file.string() + ":") &&
                               Contains(": context 'dark red anywhere', seed 4, test state 0: no place found for the "
                                        "distractor (red block) in 200 draws that keeps it on the table and clear of "
                                        "the others; widen its area or its range"));
    REQUIRE_FALSE(fs::exists(dir / "o"));
  }
  SECTION("in training: the demonstration's number over all training contexts") {
    std::string text = plga::test::small_ripe_yaml("crowded");
    const std::string far = "  - context: ripe far\n", goal = "texture: blue,  slots: [5]}\n";
    REQUIRE(text.find(goal, text.find(far)) != std::string::npos);
    text.insert(text.find(goal, text.find(far)) + goal.size(), block);
    const auto file = plga::test::write_file(dir / "crowded-train.yaml", text);
    const Run r = run_cli("demos " + file.string() + " --seed 7 --out " + (dir / "d").string());
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains(": context 'ripe far', seed 7, train demonstration 1: no place found for the "
                                    "distractor (red block)"));
  }
  SECTION("two files of one name would share a contact sheet") {
    const Run r = run_cli("scenarios " + ripe() + " " + ripe() + " --out " + (dir / "o").string());
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("are both scenario 'ripe', and one contact sheet (images/scenarios/ripe.png) "
                                    "cannot show both"));
    REQUIRE_FALSE(fs::exists(dir / "o"));
  }
}

TEST_CASE("bad input: what is not a regular, bounded UTF-8 file is refused before it is read") {
  const auto dir = plga::test::temp_dir("files");
  const std::string out = " --out " + (dir / "o").string();
  SECTION("a directory given as a file") {
    fs::create_directories(dir / "scenario.yaml");
    const Run r = run_cli("demos " + (dir / "scenario.yaml").string() + out);
    require_one_line(r);
    REQUIRE_THAT(r.output,
                 Contains("YAML file '" + (dir / "scenario.yaml").string() + "' is a directory; give a file"));
  }
  SECTION("a device that never ends, and a FIFO nobody writes to") {
    for (const std::string device : {"/dev/zero", "/dev/null"}) {
      const Run r = run_cli("scenarios " + device + out);
      require_one_line(r);
      REQUIRE_THAT(r.output, Contains("YAML file '" + device + "' is not a regular file"));
    }
    REQUIRE(::mkfifo((dir / "fifo.yaml").c_str(), 0600) == 0);
    const Run f = run_cli("render " + (dir / "fifo.yaml").string() + out);
    require_one_line(f);
    REQUIRE_THAT(f.output, Contains("fifo.yaml' is not a regular file (a device, FIFO or socket)"));
  }
  SECTION("a file far larger than any scenario") {
    const auto big = plga::test::write_file(dir / "big.yaml", "name: big\n# " + std::string(2 << 20, 'x') + "\n");
    const Run r = run_cli("scenarios " + big.string() + out);
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("big.yaml' is 2097165 bytes; at most 1048576 are allowed"));
  }
  SECTION("text that is not UTF-8, in any field, and in a flag") {
    std::string text = plga::test::read_file(plga::test::ripe_yaml());
    text.replace(text.find("command: bring me a tomato"), 26,
                 "command: bring me a tom\xC3"
                 "(ato");
    plga::test::write_file(dir / "latin.yaml", text);
    const Run r = run_cli("demos " + (dir / "latin.yaml").string() + out);
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("latin.yaml:8:24: byte 0xC3 is not UTF-8; YAML files must be UTF-8 text"));
    const Run flag = run_cli("lm ask --backend oracle --user 'caf\xE9'");
    require_one_line(flag);
    REQUIRE_THAT(flag.output, Contains("lm ask: argument 4 is not UTF-8 text"));
  }
  SECTION("names that would be paths are refused at load, nothing is written") {
    std::string text = plga::test::read_file(plga::test::ripe_yaml());
    text.replace(text.find("name: ripe"), 10, "name: ../../escape");
    plga::test::write_file(dir / "escape.yaml", text);
    const Run r = run_cli("demos " + (dir / "escape.yaml").string() + out);
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("field 'name': '../../escape' is no name"));
    REQUIRE_FALSE(fs::exists(dir / "o"));
  }
  REQUIRE_FALSE(fs::exists(dir / "o"));
}

TEST_CASE("bad input: a scenario whose slots allow too many layouts is refused at once, not enumerated") {
  const auto dir = plga::test::temp_dir("layouts");
  // 12 locations and 12 objects that may stand anywhere: 12! layouts
  std::string locations, objects;
  for (int i = 0; i < 12; ++i)
    locations += std::string(i ? ", " : "") + "[" + std::to_string(-0.25 + 0.1 * (i % 6)) + ", " +
                 std::to_string(i < 6 ? -0.15 : 0.15) + "]";
  objects +=
      "      - {role: target, type: tomato, texture: red, slots: any}\n      - {role: goal, type: square, texture: "
      "blue, slots: any}\n";
  for (int i = 0; i < 10; ++i) objects += "      - {role: distractor, type: block, texture: yellow, slots: any}\n";
  const auto file = plga::test::write_file(
      dir / "crowded.yaml",
      "name: crowded\nfamily: pick\ncommand: bring me a fruit\npreference: the user only wants ripe fruit\n"
      "relevant: {types: [tomato], textures: [red]}\nlanguage_relevant: {types: [tomato], textures: all}\n"
      "settings: {workspace: {locations: [" +
          locations +
          "]}}\n"
          "train:\n  - context: one\n    objects:\n" +
          objects + "test:\n  - context: one\n    objects:\n" + objects);
  const Run r = run_cli("scenarios " + file.string() + " --out " + (dir / "o").string());
  require_one_line(r);
  REQUIRE_THAT(
      r.output,
      Contains("crowded.yaml:9:5: field 'train[0]': context 'one': the objects' slots allow more than 100000 layouts"));
}

TEST_CASE("bad input: result directories that plga did not write are refused by merge and check") {
  const auto dir = plga::test::temp_dir("results");
  const auto shard = [&](const std::string& name, const std::string& experiment) {
    fs::create_directories(dir / name / "items");
    plga::test::write_file(dir / name / "experiment.json", experiment);
    return (dir / name).string();
  };
  const std::string out = " --out " + (dir / "merged").string();
  struct Case {
    std::string experiment, message;
  };
  // a well-formed head, to which each case adds its items and runs
  const std::string head =
      R"({"name": "x", "seeds": [0], "abstraction": {"epsilon": 1}, "lm": {}, "human": "simulated", )";
  const std::string a_run =
      R"({"scenario": "s", "family": "pick", "personal": false, "participants": [], "methods": ["plga"], )"
      R"("effective": {"counts": {"test_states": 5}}})";
  const std::string item = R"({"id": "s.plga.s0", "scenario": "s", "method": "plga", "seed": 0, "participant": ""})";
  for (const Case& c : std::vector<Case>{
           {"{truncated", "is not valid JSON (experiment)"},
           {"[]", "is not a file written by plga-bench run: it is not a JSON object"},
           {R"({"name": "x", "runs": []})", "has no array 'items'"},
           {R"({"name": "x", "items": {}, "runs": []})", "has no array 'items'"},
           {head + R"("items": [], "runs": [{"scenario": "s"}]})", "run s has no string 'family'"},
           {head + R"("items": [], "runs": [{"scenario": 3}]})", "a run has no string 'scenario'"},
           {head + R"("items": [{"id": "../../escape"}], "runs": []})",
            "item id '../../escape' is not a file name plga writes"},
           {head + R"("items": [)" + item + ", " + item + "], \"runs\": [" + a_run + "]}",
            "item id 's.plga.s0' is listed twice"},
           {head + R"("items": [)" + item + R"(], "runs": []})", "item s.plga.s0 belongs to no run"},
           {R"({"name": "x", "seeds": [], "abstraction": {"epsilon": 1}, "items": [], "runs": []})",
            "its seed list is empty"},
       }) {
    INFO(c.experiment);
    const Run r = run_cli("merge " + shard("bad", c.experiment) + out);
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains(c.message));
  }
  // a record whose head is right and whose tests are of the wrong type: the record reader names file and field
  const std::string forged = shard("forged", head + R"("items": [)" + item + "], \"runs\": [" + a_run + "]}");
  plga::test::write_file(dir / "forged" / "items" / "s.plga.s0.json",
                         R"({"scenario": "s", "method": "plga", "success_rate": 1, "tests": "all passed"})");
  const Run r = run_cli("merge " + forged + out);
  require_one_line(r);
  REQUIRE_THAT(r.output, Contains("s.plga.s0.json is not a file written by plga-bench run: has no array 'tests'"));
  plga::test::write_file(dir / "forged" / "items" / "s.plga.s0.json",
                         R"({"scenario": "s", "method": "plga", "success_rate": 1, "tests": [{"success": "yes"}]})");
  const Run test = run_cli("merge " + forged + out);
  require_one_line(test);
  REQUIRE_THAT(test.output,
               Contains("s.plga.s0.json is not a file written by plga-bench run: a test has no boolean 'success'"));
  plga::test::write_file(dir / "forged" / "items" / "s.plga.s0.json",
                         R"({"constants": {"straight": {}}, "scenario": "s", "method": "floor", "success_rate": 0, )"
                         R"("constant_order": ["straight"]})");
  const Run constants = run_cli("merge " + forged + out);
  require_one_line(constants);
  REQUIRE_THAT(
      constants.output,
      Contains(
          "s.plga.s0.json is not a file written by plga-bench run: constant straight has no number 'success_rate'"));
  REQUIRE_FALSE(fs::exists(dir / "escape"));

  plga::test::write_file(dir / "merged" / "summary.json", R"({"experiment": "x", "cells": 3})");
  plga::test::write_file(dir / "ref.json", R"({"schema_version": 1, "experiment": "x", "tolerance": 0.1, )"
                                           R"("cells": [{"scenario": "s", "method": "plga", "success": 1, "n": 1}]})");
  const Run check = run_cli("check " + (dir / "merged").string() + " --against " + (dir / "ref.json").string());
  require_one_line(check);
  REQUIRE_THAT(check.output,
               Contains("check: " + (dir / "ref.json").string() + " or " + (dir / "merged" / "summary.json").string() +
                        " is not in the shape plga-bench writes"));
  const Run device = run_cli("check " + (dir / "merged").string() + " --against /dev/zero");
  require_one_line(device);
  REQUIRE_THAT(device.output, Contains("reference '/dev/zero' is not a regular file"));
}

TEST_CASE("bad input: JSON nested 200 000 deep is refused where it enters, never a crash") {
  const auto dir = plga::test::temp_dir("deep");
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');  // 400 KB
  const std::string limit = ": JSON nested deeper than 64 levels; allowed: at most 64";
  SECTION("a language model's reply: a recorded failure of lm ask and lm eval") {
    plga::test::HttpServer server;
    server.set_default(plga::test::HttpResponse{200, {}, deep});
    const std::string backend = " --backend openai --base-url " + server.url("/v1") + " --retries 0";
    const Run ask = run_cli("lm ask" + backend + " --user hello");
    INFO(ask.output);
    REQUIRE(ask.status == 1);
    REQUIRE_THAT(ask.output, Contains("failed (body): the reply from " + server.url("/v1/chat/completions") +
                                      " is JSON nested deeper than 64 levels; allowed: at most 64"));
    const Run eval = run_cli("lm eval " + ripe() + backend + " --json " + (dir / "eval.json").string());
    INFO(eval.output);
    REQUIRE(eval.status == 1);
    REQUIRE_THAT(eval.output, Contains("question(s) got no answer"));
    const auto result = nlohmann::json::parse(plga::test::read_file(dir / "eval.json"))["results"][0];
    REQUIRE_THAT(result["preference_failure"].get<std::string>(), Contains("nested deeper than 64 levels"));
  }
  SECTION("an answers file: run refuses it before any work") {
    fs::create_directories(dir / "answers");
    const auto answers = plga::test::write_file(
        dir / "answers" / "ripe.mine.s0.json",
        R"({"method": "mine", "scenario": "ripe", "participant": "", "seed": 0, "tests": [{"answer": )" + deep + "}]}");
    const auto x = plga::test::write_file(
        dir / "deep.yaml", "name: deep\nscenario_dir: " + (plga::test::source_dir() / "scenarios").string() +
                               "\nseeds: 1\nexternal:\n  mine: {answers: answers}\n"
                               "runs:\n  - {scenarios: [ripe], methods: [mine]}\n");
    const Run r = run_cli("run " + x.string() + " --out " + (dir / "out").string());
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains(answers.string() + ":1:") && Contains(limit));
    REQUIRE_FALSE(fs::exists(dir / "out" / "items"));
  }
  SECTION("a run directory given to merge, a reference and a summary given to check") {
    fs::create_directories(dir / "shard" / "items");
    const auto experiment = plga::test::write_file(dir / "shard" / "experiment.json", deep);
    const Run merge = run_cli("merge " + (dir / "shard").string() + " --out " + (dir / "merged").string());
    require_one_line(merge);
    REQUIRE_THAT(merge.output, Contains("experiment '" + experiment.string() + "':1:65" + limit));
    plga::test::write_file(
        experiment,
        R"({"name": "x", "seeds": [0], "abstraction": {"epsilon": 1}, "lm": {}, "human": "simulated", )"
        R"("items": [{"id": "s.plga.s0", "scenario": "s", "method": "plga", "seed": 0, "participant": ""}], )"
        R"("runs": [{"scenario": "s", "family": "pick", "personal": false, "participants": [], )"
        R"("methods": ["plga"], "effective": {"counts": {"test_states": 5}}}]})");
    const auto record = plga::test::write_file(
        dir / "shard" / "items" / "s.plga.s0.json",
        R"({"scenario": "s", "method": "plga", "success_rate": 1, "tests": [], "extra": )" + deep + "}");
    const Run records = run_cli("merge " + (dir / "shard").string() + " --out " + (dir / "merged").string());
    require_one_line(records);
    REQUIRE_THAT(records.output, Contains("record '" + record.string() + "':1:") && Contains(limit));
    REQUIRE_FALSE(fs::exists(dir / "merged" / "items" / "s.plga.s0.json"));

    const auto reference = plga::test::write_file(dir / "ref.json", deep);
    plga::test::write_file(dir / "shard" / "summary.json", R"({"experiment": "x", "cells": []})");
    const Run ref = run_cli("check " + (dir / "shard").string() + " --against " + reference.string());
    require_one_line(ref);
    REQUIRE_THAT(ref.output, Contains("reference '" + reference.string() + "':1:65" + limit));
    plga::test::write_file(reference, R"({"schema_version": 1, "experiment": "x", "tolerance": 0.1, )"
                                      R"("cells": [{"scenario": "s", "method": "plga", "success": 1, "n": 1}]})");
    const auto summary = plga::test::write_file(dir / "shard" / "summary.json", "{\"cells\": " + deep + "}");
    const Run sum = run_cli("check " + (dir / "shard").string() + " --against " + reference.string());
    require_one_line(sum);
    REQUIRE_THAT(sum.output, Contains("summary '" + summary.string() + "':1:74" + limit));
  }
}

TEST_CASE("bad input: damaged knowledge data is refused with how to repair it, never a smaller lexicon") {
  const auto dir = plga::test::temp_dir("knowledge");
  SECTION("WordNet cut in half") {
    for (const char* f : {"data.noun", "data.adj", "index.noun", "index.adj", "index.verb"})
      fs::copy_file(fs::path("/usr/share/wordnet") / f, dir / f);
    const std::string text = plga::test::read_file(dir / "data.noun");
    plga::test::write_file(dir / "data.noun", text.substr(0, text.find('\n', text.size() / 2) + 1));
    const Run r = run_cli("lm eval " + ripe(), "PLGA_WORDNET=" + dir.string());
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("WordNet file '" + (dir / "data.noun").string() + "' is damaged") &&
                               Contains("apt-get install --reinstall wordnet-base"));
  }
  SECTION("forged vectors whose checksum matches") {
    const std::string forged = std::string("PLGAEMB1") + std::string("\xff\xff\xff\x00\x64\x00\x00\x00", 8) +
                               "\x03"
                               "cat";
    plga::test::write_file(dir / "glove-100d.bin", forged);
    plga::test::write_file(dir / "glove-100d.bin.sha256", plga::sha256_hex(forged) + "\n");
    const Run r = run_cli("lm eval " + ripe(), "PLGA_DATA=" + dir.string());
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("are not a plga embeddings file: the word list is cut short") &&
                               Contains("plga-bench data prepare"));
  }
}

TEST_CASE("bad input: a symlink loop where a path is expected is refused by name, never an internal error") {
  const auto dir = plga::test::temp_dir("loops");
  // a -> b -> a: every lookup through either ends in ELOOP
  const auto loop = [&](const fs::path& a, const fs::path& b) {
    fs::create_symlink(b, a);
    fs::create_symlink(a, b);
    return a;
  };
  const fs::path a = loop(dir / "a", dir / "b");
  const std::string looped = "': too many levels of symbolic links (a symlink loop?); allowed: ";
  const auto experiment = [&](const std::string& name, const std::string& extra, const std::string& methods) {
    return plga::test::write_file(dir / (name + ".yaml"), "name: " + name + "\n" + extra +
                                                              "lm: {backend: oracle}\nseeds: 1\ntrain: {epochs: 1}\n"
                                                              "runs:\n  - {scenarios: [ripe], methods: [" +
                                                              methods + "]}\n");
  };
  const std::string scenarios = "scenario_dir: " + (plga::test::source_dir() / "scenarios").string() + "\n";
  const auto refused = [&](const Run& r, const std::string& what, const fs::path& path) {
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains(what + " '" + path.string() + looped));
  };
  SECTION("--out") {
    refused(run_cli("run " + experiment("out", scenarios, "ceiling").string() + " --out " + a.string()),
            "output directory", a);
  }
  SECTION("scenario_dir") {
    const Run r =
        run_cli("run " + experiment("dir", "scenario_dir: a\n", "ceiling").string() + " --out " + (dir / "o").string());
    refused(r, "scenario_dir", dir / "a");
    REQUIRE_THAT(r.output, Contains("dir.yaml:2:") && Contains("field 'scenario_dir'"));
  }
  SECTION("an answers file") {
    fs::create_directories(dir / "answers");
    const fs::path file = loop(dir / "answers" / "ripe.mine.s0.json", dir / "answers" / "other.json");
    const Run r =
        run_cli("run " + experiment("answers", scenarios + "external:\n  mine: {answers: answers}\n", "mine").string() +
                " --out " + (dir / "o").string());
    refused(r, "answers file", file);
  }
  SECTION("the export path") {
    refused(run_cli("export " + ripe() + " --format hdf5 --out " + a.string()), "export: flag --out", a);
  }
  SECTION("the vectors and WordNet directories") {
    refused(run_cli("lm eval " + ripe(), "PLGA_DATA=" + a.string()), "embeddings", a / "glove-100d.bin");
    const Run r = run_cli("lm eval " + ripe(), "PLGA_WORDNET=" + a.string());
    require_one_line(r);
    REQUIRE_THAT(r.output, Contains("WordNet file '" + a.string() + "/") && Contains(looped));
  }
  SECTION("a merge input, and a run directory to check") {
    refused(run_cli("merge " + a.string() + " --out " + (dir / "o").string()), "merge: input", a);
    refused(run_cli("check " + a.string() + " --against " + ripe()), "check: results directory", a);
  }
  REQUIRE_FALSE(fs::exists(dir / "o"));
}
