// The plga-bench executable end to end: outputs, determinism across runs and LP_NUM_THREADS (bad input:
// test_bad_input.cpp).
#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

#include "core/rng.hpp"
#include "render/image_io.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
using Catch::Matchers::StartsWith;
namespace fs = std::filesystem;

namespace {

using Run = plga::test::CliRun;

Run run(const std::string& args, const std::string& env = "") { return plga::test::run_cli(args, env); }

std::uint64_t file_hash(const fs::path& p) { return plga::fnv1a64(plga::test::read_file(p)); }

std::string ripe() { return plga::test::ripe_yaml().string(); }

}  // namespace

TEST_CASE("lm eval measures a backend: the oracle upper bound is perfect on ripe") {
  const auto out = plga::test::temp_dir("lm-eval");
  const Run r = run("lm eval " + ripe() + " --backend oracle --json " + (out / "eval.json").string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  REQUIRE_THAT(r.output, Contains("the user only wants ripe tomatoes") && Contains("1.00") && Contains("0.00"));
  const auto report = nlohmann::json::parse(plga::test::read_file(out / "eval.json"));
  const auto& ripe_result = report["results"][0];
  REQUIRE(ripe_result["model"] == "ground-truth-upper-bound:ripe");
  REQUIRE(ripe_result["plga"]["f1"] == 1.0);
  REQUIRE(ripe_result["lga"]["f1"] == 1.0);
  REQUIRE(ripe_result["entropy_bits"] == 0.0);
  // LGA keeps every tomato colour, PLGA only the ripe ones
  for (const auto& a : ripe_result["answers"])
    if (a["candidate"] == "green") {
      REQUIRE(a["lga"]["answer"] == true);
      REQUIRE(a["plga"]["answer"] == false);
    }
}

TEST_CASE("the held-out scenarios of the offline model load, make their demonstrations and are measured") {
  // tests/heldout: written before the offline model was tuned and never tuned on (tests/heldout/README.md)
  std::string files;
  int count = 0;
  for (const auto& e : fs::directory_iterator(plga::test::source_dir() / "tests" / "heldout"))
    if (e.path().extension() == ".yaml") {
      // appended piecewise: g++ 12's -Wrestrict misfires on `" " + path` for some source-dir lengths
      files.append(" ").append(e.path().string());
      ++count;
    }
  REQUIRE(count >= 6);
  const auto out = plga::test::temp_dir("lm-eval-heldout");
  const Run r = run("lm eval" + files + " --json " + (out / "eval.json").string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  REQUIRE_THAT(r.output, Contains("lm eval: " + std::to_string(count) + " scenarios: mean PLGA F1"));
  const auto report = nlohmann::json::parse(plga::test::read_file(out / "eval.json"));
  for (const auto& result : report["results"]) {
    INFO(result["scenario"]);
    REQUIRE(result.contains("top_preference"));  // a Delta pair was found and the model answered
    REQUIRE(result["plga"]["f1"].is_number());
  }
}

TEST_CASE("lm eval with a backend that never answers scores nothing as perfect and exits non-zero") {
  const auto out = plga::test::temp_dir("lm-eval-down");
  const Run r = run("lm eval " + ripe() + " --backend openai --base-url http://127.0.0.1:9/v1 --retries 0 --json " +
                    (out / "eval.json").string());
  INFO(r.output);
  REQUIRE(r.status == 1);
  REQUIRE_THAT(r.output, Contains("question(s) got no answer"));
  const auto result = nlohmann::json::parse(plga::test::read_file(out / "eval.json"))["results"][0];
  REQUIRE(result["plga"]["f1"].is_null());  // no preference found, so no PLGA question was asked
  REQUIRE(result["lga"]["f1"] == 0.0);
  REQUIRE_THAT(result["preference_failure"].get<std::string>(), Contains("connection"));
  REQUIRE_THAT(result["answers"][0]["lga"]["failure"].get<std::string>(), Contains("connection"));
}

TEST_CASE("lm ask and lm eval refuse bad backends clearly") {
  const Run unknown = run("lm eval " + ripe() + " --backend opneai");
  REQUIRE(unknown.status == 2);
  REQUIRE_THAT(unknown.output, Contains("--backend 'opneai' is not known (did you mean 'openai'?)"));
  const Run no_scenario = run("lm ask --backend oracle --user hello");
  REQUIRE(no_scenario.status == 2);
  REQUIRE_THAT(no_scenario.output, Contains("give --scenario FILE"));
  // nothing listens on port 9 of loopback: a recorded connection failure, not a crash
  const Run refused = run("lm ask --backend openai --base-url http://127.0.0.1:9/v1 --retries 0 --user hello");
  REQUIRE(refused.status == 1);
  REQUIRE_THAT(refused.output, Contains("failed (connection)"));
}

TEST_CASE("render writes the image, segmentation, caption, masks and config") {
  const auto out = plga::test::temp_dir("render");
  const Run r = run("render " + ripe() + " --seed 3 --out " + out.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  for (const char* name : {"rgb.png", "segmentation.png", "segmentation_view.png", "mask.png", "mask_36x72.png",
                           "caption.json", "scene.json", "config.json"})
    REQUIRE(fs::exists(out / name));
  const cv::Mat rgb = plga::render::read_png(out / "rgb.png");
  REQUIRE(rgb.rows == 128);
  REQUIRE(rgb.cols == 256);
  REQUIRE(plga::render::read_png(out / "mask_36x72.png").cols == 72);
  const auto caption = nlohmann::json::parse(plga::test::read_file(out / "caption.json"));
  REQUIRE(caption["objects"].size() == 4);
  const auto config = nlohmann::json::parse(plga::test::read_file(out / "config.json"));
  REQUIRE(config["seed"] == 3);
  REQUIRE_THAT(config["renderer"].get<std::string>(), Contains("llvmpipe"));
  REQUIRE(config["scenario"]["settings"]["sim"]["timestep"].get<double>() > 0);
  // the default mask shows the ground-truth features present: here the ripe tomato only
  const auto scene = nlohmann::json::parse(plga::test::read_file(out / "scene.json"));
  REQUIRE(scene["mask_features"] == nlohmann::json::parse(R"([["tomato","red"]])"));
}

TEST_CASE("render takes a feature set for the mask") {
  const auto out = plga::test::temp_dir("render-features");
  const Run r =
      run("render " + ripe() + " --seed 3 --features tomato:red,tomato:green,square:blue --out " + out.string());
  REQUIRE(r.status == 0);
  const auto scene = nlohmann::json::parse(plga::test::read_file(out / "scene.json"));
  REQUIRE(scene["mask_features"].size() == 3);
  const Run bad = run("render " + ripe() + " --features tomato:redd --out " + out.string());
  REQUIRE(bad.status == 2);
  REQUIRE_THAT(bad.output, Contains("texture 'redd' is not in the catalog (did you mean 'red'?)"));
}

TEST_CASE("images are byte-identical across runs and LP_NUM_THREADS settings") {
  const auto a = plga::test::temp_dir("lp0"), b = plga::test::temp_dir("lp4");
  REQUIRE(run("render " + ripe() + " --seed 5 --context 'dark red anywhere' --out " + a.string(), "LP_NUM_THREADS=0")
              .status == 0);
  REQUIRE(run("render " + ripe() + " --seed 5 --context 'dark red anywhere' --out " + b.string(), "LP_NUM_THREADS=4")
              .status == 0);
  for (const char* name : {"rgb.png", "segmentation.png", "mask.png", "mask_36x72.png", "caption.json"}) {
    INFO(name);
    REQUIRE(file_hash(a / name) == file_hash(b / name));
  }
}

TEST_CASE("demos writes 20 records and a contact sheet, identically twice") {
  const auto a = plga::test::temp_dir("demos-a"), b = plga::test::temp_dir("demos-b");
  const Run r = run("demos " + ripe() + " --out " + a.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  REQUIRE_THAT(r.output, Contains("20/20 succeeded"));
  REQUIRE(run("demos " + ripe() + " --out " + b.string(), "LP_NUM_THREADS=3").status == 0);
  const std::string records = plga::test::read_file(a / "demos.jsonl");
  REQUIRE(std::count(records.begin(), records.end(), '\n') == 20);
  const auto first = nlohmann::json::parse(records.substr(0, records.find('\n')));
  REQUIRE(first["success"] == true);
  REQUIRE(first["trajectory"]["effector_xyz"].size() > 50);
  REQUIRE(first["action"]["waypoints_xy_yaw"].size() == 2);
  REQUIRE(file_hash(a / "demos.jsonl") == file_hash(b / "demos.jsonl"));
  REQUIRE(file_hash(a / "contact_sheet.png") == file_hash(b / "contact_sheet.png"));
  const cv::Mat sheet = plga::render::read_png(a / "contact_sheet.png");
  REQUIRE(sheet.cols > 5 * 512);
}

TEST_CASE("docs/scenarios.md is what `plga-bench scenarios` generates, and demos work in every family", "[slow]") {
  // the documented invocation, from the source tree: the header names `scenarios/*.yaml`
  const auto dir = plga::test::temp_dir("scenario-docs");
  const Run r = plga::test::run_cli_in(plga::test::source_dir(), "scenarios scenarios/*.yaml --out " + dir.string());
  INFO(r.output);
  REQUIRE(r.status == 0);
  std::string generated = plga::test::read_file(dir / "scenarios.md");
  REQUIRE(generated == plga::test::read_file(plga::test::source_dir() / "docs" / "scenarios.md"));
  REQUIRE(std::filesystem::file_size(dir / "images" / "scenarios" / "sweepable.png") > 10000);
  for (const char* name : {"hot", "stable", "preferred-dish"}) {
    const Run demos = run("demos " + (plga::test::source_dir() / "scenarios" / (std::string(name) + ".yaml")).string() +
                          " --participant p03 --out " + (dir / name).string());
    INFO(demos.output);
    if (std::string(name) == "preferred-dish") {
      REQUIRE(demos.status == 0);
      REQUIRE_THAT(demos.output, Contains("20/20 succeeded"));
    } else {
      REQUIRE(demos.status == 2);
      REQUIRE_THAT(demos.output, Contains("is not personalised; it takes no participant (got 'p03')"));
    }
  }
}

TEST_CASE("render and demos are byte-identical for a seed in the place and sweep families too", "[slow]") {
  for (const char* name : {"stable", "sweepable", "object-to-avoid"}) {
    const std::string file = (plga::test::source_dir() / "scenarios" / (std::string(name) + ".yaml")).string();
    const auto a = plga::test::temp_dir("same-a"), b = plga::test::temp_dir("same-b");
    for (const auto& dir : {a, b}) {
      REQUIRE(run("render " + file + " --seed 2 --out " + (dir / "render").string()).status == 0);
      REQUIRE(run("demos " + file + " --seed 2 --out " + (dir / "demos").string()).status == 0);
    }
    for (const char* out : {"render/rgb.png", "render/segmentation.png", "render/mask_36x72.png", "demos/demos.jsonl",
                            "demos/contact_sheet.png"}) {
      INFO(name << " " << out);
      REQUIRE(file_hash(a / out) == file_hash(b / out));
    }
  }
}

TEST_CASE("scenarios names the files it was given in the table's header") {
  const auto dir = plga::test::temp_dir("scenarios-header");
  for (const std::string name : {"a", "b", "c"})  // c is in the directory and not given
    plga::test::write_file(dir / (name + ".yaml"), plga::test::small_ripe_yaml("ripe-" + name));
  const Run r = plga::test::run_cli_in(dir, "scenarios a.yaml b.yaml --seed 2 --out table");
  INFO(r.output);
  REQUIRE(r.status == 0);
  const std::string md = plga::test::read_file(dir / "table" / "scenarios.md");
  REQUIRE_THAT(md, Contains("Generated by `plga-bench scenarios` from `a.yaml b.yaml` with `--seed 2`; do not edit "
                            "by hand.\n") &&
                       Contains("and the test states of seed 2, with the oracle's action"));
  REQUIRE_THAT(md, Contains("| [ripe-a](images/scenarios/ripe-a.png) |") && !Contains("ripe-c"));
  REQUIRE(fs::exists(dir / "table" / "images" / "scenarios" / "ripe-b.png"));
}

namespace {
// a test context the oracle cannot solve: a block stands on the goal, so another object is always there
const std::string kBlockedGoal =
    "test:\n"
    "  - context: blocked goal\n"
    "    objects:\n"
    "      - {role: target, type: tomato, texture: dark red, slots: [1, 2, 3, 4]}\n"
    "      - {role: other, type: tomato, texture: green, slots: [1, 2, 3, 4]}\n"
    "      - {role: goal, type: square, texture: blue, slots: [5]}\n"
    "      - {role: distractor, type: block, texture: red, on: previous}\n";
// a test context that cannot be drawn: its free block may only stand where the goal is
const std::string kCrowdedGoal =
    "test:\n"
    "  - context: crowded goal\n"
    "    objects:\n"
    "      - {role: target, type: tomato, texture: dark red, slots: [1, 2, 3, 4]}\n"
    "      - {role: other, type: tomato, texture: green, slots: [1, 2, 3, 4]}\n"
    "      - {role: goal, type: square, texture: blue, slots: [5]}\n"
    "      - {role: distractor, type: block, texture: red, area: {x: [0.4375, 0.4375], y: [-0.0625, -0.0625]}}\n";
}  // namespace

TEST_CASE("scenarios --check runs the oracle on every state of seeds 0-9 of scenarios/ripe.yaml", "[slow]") {
  const Run r = plga::test::run_cli_in(plga::test::source_dir(), "scenarios --check scenarios/ripe.yaml");
  INFO(r.output);
  REQUIRE(r.status == 0);
  REQUIRE_THAT(r.output, Contains("scenarios/ripe.yaml: 250 states (200 train demonstrations, 50 test states; seeds "
                                  "0-9), 250 oracle successes, 0 failures\n") &&
                             Contains("scenarios --check: 1 file(s): 1 passed, 0 with oracle failures, 0 cannot be "
                                      "checked\n") &&
                             !Contains("FAILED"));
}

TEST_CASE(
    "scenarios --check names each failure's seed, split, state and context; exit 1, or 2 for a file it cannot "
    "check") {
  const auto dir = plga::test::temp_dir("check");
  const std::string blocked =
      plga::test::write_file(dir / "blocked.yaml", plga::test::small_ripe_yaml("blocked", kBlockedGoal)).string();
  const std::string crowded =
      plga::test::write_file(dir / "crowded.yaml", plga::test::small_ripe_yaml("crowded", kCrowdedGoal)).string();
  const Run r = run("scenarios --check " + blocked);
  INFO(r.output);
  REQUIRE(r.status == 1);
  REQUIRE_THAT(r.output, Contains(blocked + ": 30 states (20 train demonstrations, 10 test states; seeds 0-9), ") &&
                             Contains("\n  FAILED seed 3, test state 0 (context 'blocked goal'): ") &&
                             Contains("0 passed, 1 with oracle failures, 0 cannot be checked\n"));
  // a file whose scenes cannot be drawn is reported, and the next file is checked all the same
  const Run both = run("scenarios --check " + crowded + " " + blocked);
  INFO(both.output);
  REQUIRE(both.status == 2);
  REQUIRE_THAT(both.output, Contains(crowded + ": cannot be checked: " + crowded + ":") &&
                                Contains(": context 'crowded goal', seed 0, test state 0: no place found for the "
                                         "distractor (red block) in 200 draws") &&
                                Contains("FAILED seed 9, test state 0 (context 'blocked goal')") &&
                                Contains("0 passed, 1 with oracle failures, 1 cannot be checked\n"));
  const Run out = run("scenarios --check " + blocked + " --out " + (dir / "out").string());
  REQUIRE(out.status == 2);
  REQUIRE_THAT(out.output, Contains("scenarios --check draws seeds 0-9 and writes nothing; remove --out"));
  REQUIRE_FALSE(fs::exists(dir / "out"));
}

TEST_CASE("every command prints its own usage with --help, and --version names the build") {
  for (const std::string command : {"run", "merge", "check", "render", "demos", "export", "scenarios", "train-eval",
                                    "catalog", "lm", "cache", "data"}) {
    const Run r = run(command + " --help");
    INFO(command << ": " << r.output);
    CHECK(r.status == 0);
    CHECK_THAT(r.output, StartsWith("usage:\n  plga-bench " + command + " "));
    CHECK(r.output.find("needs a value") == std::string::npos);
  }
  // only the command's own lines: run's help does not list merge
  CHECK(run("run --help").output.find("plga-bench merge") == std::string::npos);
  CHECK(run("cache -h").output.find("plga-bench cache merge OUT IN...") != std::string::npos);
  const Run v = run("--version");
  CHECK(v.status == 0);
  CHECK_THAT(v.output, StartsWith("plga-bench 0.") && Contains("(git "));
}
