#include <catch2/catch.hpp>

#include <regex>

#include "config/scenario.hpp"
#include "core/error.hpp"
#include "support.hpp"

using Catch::Matchers::Contains;
using plga::Catalog;
using plga::Scenario;

namespace {

// a valid scenario, with `replace` substituted for `find` to make one thing wrong
std::string ripe_with(const std::string& find, const std::string& replace) {
  std::string text = plga::test::read_file(plga::test::ripe_yaml());
  const auto at = text.find(find);
  REQUIRE(at != std::string::npos);
  return text.replace(at, find.size(), replace);
}

Scenario load_text(const std::string& text) {
  const auto dir = plga::test::temp_dir("scenario");
  return Scenario::load(plga::test::write_file(dir / "bad.yaml", text), Catalog::standard());
}

}  // namespace

TEST_CASE("ripe loads with its contexts, counts and ground truth") {
  const Scenario s = Scenario::load(plga::test::ripe_yaml(), Catalog::standard());
  REQUIRE(s.family == "pick");
  REQUIRE(s.command == "bring me a tomato");
  REQUIRE(s.train.size() == 2);
  REQUIRE(s.test.size() == 1);
  REQUIRE(s.demos_per_context == 10);
  REQUIRE(s.test_states == 5);
  REQUIRE(s.relevant.matches("tomato", "red"));
  REQUIRE(s.relevant.matches("tomato", "dark red"));
  REQUIRE_FALSE(s.relevant.matches("tomato", "green"));
  REQUIRE(s.train[0].objects[3].types.size() == 4);
  REQUIRE(s.train[0].objects[3].slots == std::vector<int>{1, 2, 3, 4, 5});
}

TEST_CASE("scenario errors name file, line, column, field and what is allowed") {
  SECTION("unknown key, with a suggestion") {
    REQUIRE_THROWS_WITH(load_text(ripe_with("counts:", "cuonts:")),
                        Contains("bad.yaml:40:1: field 'cuonts': unknown key 'cuonts' (did you mean 'counts'?)") &&
                            Contains("allowed: name, family"));
  }
  SECTION("wrong type") {
    REQUIRE_THROWS_WITH(load_text(ripe_with("demos_per_context: 10", "demos_per_context: ten")),
                        Contains("bad.yaml:40:29: field 'counts.demos_per_context': expected an integer, got 'ten'"));
  }
  SECTION("unknown texture") {
    REQUIRE_THROWS_WITH(load_text(ripe_with("texture: red,", "texture: redd,")),
                        Contains("bad.yaml:20:") && Contains("texture 'redd' is not in the catalog") &&
                            Contains("did you mean 'red'?"));
  }
  SECTION("unknown object type") {
    REQUIRE_THROWS_WITH(load_text(ripe_with("type: [star,", "type: [stars,")),
                        Contains("field 'train[0].objects[3].type'") && Contains("object type 'stars'") &&
                            Contains("did you mean 'star'?"));
  }
  SECTION("unknown role") {
    REQUIRE_THROWS_WITH(load_text(ripe_with("role: other,", "role: bystander,")),
                        Contains("'bystander' is not allowed") && Contains("target, goal, other, distractor"));
  }
  SECTION("impossible layout: two objects pinned to one slot") {
    REQUIRE_THROWS_WITH(load_text(ripe_with("texture: green, slots: [3, 4]", "texture: green, slots: [5]")),
                        Contains("context 'ripe near': impossible layout") &&
                            Contains("bad.yaml:18:5: field 'train[0]'") &&
                            Contains("objects pinned to one slot: other (") && Contains("bad.yaml:22:9)"));
  }
  SECTION("slot out of range") {
    REQUIRE_THROWS_WITH(load_text(ripe_with("slots: [1, 2]}", "slots: [1, 9]}")),
                        Contains("slot 9 does not exist; slots are 1..5"));
  }
  SECTION("malformed YAML gives the line") {
    REQUIRE_THROWS_WITH(load_text(ripe_with("name: ripe", "name: [ripe")),
                        Contains("bad.yaml:") && Contains("malformed YAML"));
  }
  SECTION("a personalised key in a generic scenario") {
    REQUIRE_THROWS_WITH(load_text(ripe_with("counts:", "swap_textures: true\ncounts:")),
                        Contains("field 'swap_textures'") &&
                            Contains("'swap_textures' belongs to personalised scenarios (personal: true)"));
  }
  SECTION("missing required key") {
    REQUIRE_THROWS_WITH(load_text(ripe_with("command: bring me a tomato\n", "")),
                        Contains("missing required key 'command'"));
  }
  SECTION("missing file") {
    REQUIRE_THROWS_WITH(Scenario::load("/nonexistent/ripe.yaml", Catalog::standard()),
                        Contains("YAML file '/nonexistent/ripe.yaml' cannot be read"));
  }
  SECTION("settings overrides are strict too") {
    REQUIRE_THROWS_WITH(load_text(ripe_with("success:", "settings: {sim: {timestep: 0.004, gravty: 9}}\nsuccess:")),
                        Contains("field 'settings.sim.gravty': unknown key 'gravty' (did you mean 'gravity'?)"));
    REQUIRE_THROWS_WITH(load_text(ripe_with("success:", "settings: {render: {width: 0}}\nsuccess:")),
                        Contains("field 'settings.render.width': must be in 16..4096, got 0"));
  }
}

TEST_CASE("defaults live in one place and are saved with the scenario") {
  const Scenario plain = Scenario::load(plga::test::ripe_yaml(), Catalog::standard());
  const auto saved = plga::to_json(plain);
  REQUIRE(saved["settings"]["sim"]["timestep"].get<double>() == Approx(1.0 / 240.0));
  REQUIRE(saved["settings"]["render"]["width"] == 256);
  REQUIRE(saved["settings"]["workspace"]["locations"].size() == 5);
  REQUIRE(saved["success"]["radius"].get<double>() == Approx(0.10));

  const Scenario tuned = load_text(ripe_with("success:", "settings: {sim: {move_speed: 0.8}}\nsuccess:"));
  REQUIRE(tuned.settings.sim.move_speed == 0.8);
  REQUIRE(plga::to_json(tuned)["settings"]["sim"]["move_speed"] == 0.8);
}

TEST_CASE("a key given twice is refused, naming both places") {
  REQUIRE_THROWS_WITH(
      load_text(ripe_with("success:", "counts: {test_states: 3}\nsuccess:")),
      Contains("bad.yaml:42:1: field 'counts': key 'counts' is given twice (first at") && Contains("bad.yaml:40:1)"));
}

namespace {
std::string scenario_text(const std::string& name) {
  return plga::test::read_file(plga::test::source_dir() / "scenarios" / (name + ".yaml"));
}
std::string with(std::string text, const std::string& find, const std::string& replace) {
  const auto at = text.find(find);
  REQUIRE(at != std::string::npos);
  return text.replace(at, find.size(), replace);
}
}  // namespace

TEST_CASE("bad scenarios of the new families and schema are refused at load, naming the field") {
  SECTION("ground truth naming an unknown feature") {
    REQUIRE_THROWS_WITH(
        load_text(with(scenario_text("hot"), "types: [food, sink, stove, pan]", "types: [food, sink, stoev, pan]")),
        Contains("field 'relevant.types'") && Contains("object type 'stoev' is not in the catalog") &&
            Contains("did you mean 'stove'?"));
    REQUIRE_THROWS_WITH(load_text(with(scenario_text("non-electronic"), "except: [iPad, laptop, phone]",
                                       "except: [iPad, labtop, phone]")),
                        Contains("field 'relevant.except'") && Contains("did you mean 'laptop'?"));
  }
  SECTION("a test distribution equal to the training distribution") {
    const std::string context =
        "    objects:\n"
        "      - {role: target, type: tomato, texture: red, slots: [1, 2]}\n"
        "      - {role: goal, type: square, texture: blue, slots: [5]}\n";
    REQUIRE_THROWS_WITH(
        load_text("name: same\nfamily: pick\ncommand: bring me a tomato\npreference: ripe\n"
                  "relevant: {types: [tomato], textures: [red]}\n"
                  "train:\n  - context: a\n" +
                  context + "test:\n  - context: b\n" + context),
        Contains("bad.yaml:12:3: field 'test'") && Contains("the test distribution equals the training distribution"));
  }
  SECTION("contexts that cannot be laid out") {
    const std::string slotted = plga::test::read_file(plga::test::source_dir() / "tests" / "data" / "hot.yaml");
    REQUIRE_THROWS_WITH(load_text(with(slotted, "{role: goal,       type: sink,  texture: metal,  slots: [2]}",
                                       "{role: goal,       type: sink,  texture: metal,  slots: [1]}")),
                        Contains("context 'hot stove in the way': impossible layout"));
    REQUIRE_THROWS_WITH(
        load_text(with(slotted, "[0.50, 0.01]", "[0.50, 0.20]")),
        Contains("context 'hot stove in the way': the target and the avoid may overlap at slots 1 and 3"));
  }
  SECTION("personal rules outside a personalised scenario, and its own keys") {
    REQUIRE_THROWS_WITH(
        load_text(with(scenario_text("ripe"), "{role: target,     type: tomato, texture: red,   slots: [1, 2]}",
                       "{role: target, type: their-choice, slots: [1, 2]}")),
        Contains("'their-choice' needs a personalised scenario"));
    REQUIRE_THROWS_WITH(
        load_text(with(scenario_text("favorite-food"), "{role: target,     type: their-choice,     slots: [1, 2]}",
                       "{role: target, type: preferred, slots: [1, 2]}")),
        Contains("field 'train[0].objects[0].type': 'preferred' is now 'their-choice'") &&
            Contains("or for role 'avoid' the thing they avoid"));
    REQUIRE_THROWS_WITH(load_text(with(scenario_text("favorite-food"), "language_relevant:",
                                       "relevant: {types: [apple], textures: all}\nlanguage_relevant:")),
                        Contains("field 'relevant'") && Contains("takes 'relevant' from each participant"));
    REQUIRE_THROWS_WITH(
        load_text(with(scenario_text("favorite-food"), "{role: target,     type: their-choice,     slots: [1, 2]}",
                       "{role: target, type: their-choice, texture: red, slots: [1, 2]}")),
        Contains("draws its texture from the pool; remove 'texture'"));
  }
  SECTION("stacking and clusters") {
    REQUIRE_THROWS_WITH(load_text(with(scenario_text("dry"), "texture: [red, blue, yellow], on: previous}",
                                       "texture: [red, blue, yellow], on: below}")),
                        Contains("expected 'previous'"));
    REQUIRE_THROWS_WITH(
        load_text(with(scenario_text("sweepable"), "slots: [1, 2, 3], count: 3}", "slots: [1, 2, 3], count: 40}")),
        Contains("field 'train[0].objects[0].count'") && Contains("must be in 1..12"));
  }
  SECTION("free placement") {
    const std::string hot = scenario_text("hot");
    REQUIRE_THROWS_WITH(
        load_text(with(hot, "area: {x: [0.40, 0.60], y: [0.24, 0.36]}}", "area: {x: [0.40, 0.90], y: [0.24, 0.36]}}")),
        Contains("field 'train[0].objects[0].area.x'") && Contains("within [0.25, 0.75]"));
    REQUIRE_THROWS_WITH(
        load_text(
            with(hot, "between: {objects: [1, 2], along: [0.4, 0.6]", "between: {objects: [1, 4], along: [0.4, 0.6]")),
        Contains("field 'train[0].objects[2].between.objects'") && Contains("listed before this one (1..2)"));
    REQUIRE_THROWS_WITH(load_text(with(hot, "texture: orange, area:", "texture: orange, slots: [1], area:")),
                        Contains("has no slot; remove 'slots'"));
  }
}

TEST_CASE("except leaves types out of `types: all` and, as a map, textures out of `textures: all`") {
  const std::string truth = "  types: [tomato]\n  textures: [red, dark red]";
  const auto& catalog = Catalog::standard();
  SECTION("textures") {
    const Scenario s = load_text(ripe_with(truth, "  types: [tomato]\n  textures: all\n  except: {textures: [green]}"));
    REQUIRE(s.relevant.matches("tomato", "red"));
    REQUIRE(s.relevant.matches("tomato", "dark red"));
    REQUIRE_FALSE(s.relevant.matches("tomato", "green"));
    REQUIRE_FALSE(s.relevant.all_textures);
    REQUIRE(s.relevant.textures.size() == catalog.textures().size() - 1);
  }
  SECTION("types and textures") {
    const Scenario s = load_text(
        ripe_with(truth, "  types: all\n  textures: all\n  except: {types: [knife], textures: [metal, gray]}"));
    REQUIRE(s.relevant.matches("tomato", "red"));
    REQUIRE_FALSE(s.relevant.matches("knife", "red"));
    REQUIRE_FALSE(s.relevant.matches("tomato", "metal"));
    REQUIRE(s.relevant.types.size() == catalog.types().size() - 1);
  }
  SECTION("a name or list still names types") {
    const Scenario s = load_text(ripe_with(truth, "  types: all\n  textures: [red]\n  except: knife"));
    REQUIRE_FALSE(s.relevant.matches("knife", "red"));
    REQUIRE(s.relevant.matches("tomato", "red"));
  }
  SECTION("an unknown texture, with a suggestion") {
    REQUIRE_THROWS_WITH(load_text(ripe_with(truth, "  types: [tomato]\n  textures: all\n  except: {textures: [gren]}")),
                        Contains("bad.yaml:13:22: field 'relevant.except.textures': texture 'gren' is not in the "
                                 "catalog (did you mean 'green'?)"));
  }
  SECTION("a name of the other kind says where it goes") {
    REQUIRE_THROWS_WITH(load_text(ripe_with(truth, "  types: all\n  textures: all\n  except: [green]")),
                        Contains("field 'relevant.except': 'green' is a texture, and this list names object types; "
                                 "leave textures out with 'except: {textures: [...]}'"));
    REQUIRE_THROWS_WITH(load_text(ripe_with(truth, "  types: all\n  textures: all\n  except: {textures: [knife]}")),
                        Contains("field 'relevant.except.textures': 'knife' is an object type, and this list names "
                                 "textures; put it under 'except: {types: [...]}'"));
  }
  SECTION("each list goes with its `all`, and the map's keys are strict") {
    REQUIRE_THROWS_WITH(
        load_text(ripe_with(truth, "  types: [tomato]\n  textures: [red]\n  except: {textures: [red]}")),
        Contains("field 'relevant.except.textures': 'except: {textures: ...}' goes with "
                 "'textures: all'"));
    REQUIRE_THROWS_WITH(load_text(ripe_with(truth, "  types: [tomato]\n  textures: all\n  except: [knife]")),
                        Contains("field 'relevant.except': 'except' goes with 'types: all'"));
    REQUIRE_THROWS_WITH(
        load_text(ripe_with(truth, "  types: all\n  textures: all\n  except: {colours: [red]}")),
        Contains("field 'relevant.except.colours': unknown key 'colours'") && Contains("allowed: types, textures"));
  }
}

TEST_CASE("a scenario name is a safe file name: no path, no dot, bounded") {
  for (const std::string& bad : std::vector<std::string>{"'../../..'", "''", "'favorite-food.p01'", "'a/b'", "'-x'",
                                                         "'" + std::string(300, 'a') + "'"}) {
    INFO(bad);
    REQUIRE_THROWS_WITH(load_text(ripe_with("name: ripe", "name: " + bad)),
                        Contains("bad.yaml:") && Contains("field 'name'") && Contains("is no name: it names files") &&
                            Contains("1 to 64 letters, digits, '-' or '_'"));
  }
  REQUIRE(load_text(ripe_with("name: ripe", "name: my_ripe-2")).name == "my_ripe-2");
}
