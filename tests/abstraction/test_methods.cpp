#include <catch2/catch.hpp>

#include <sstream>

#include "abstraction/methods.hpp"
#include "config/participants.hpp"
#include "core/error.hpp"
#include "envs/demos.hpp"
#include "envs/registry.hpp"
#include "harness/train_eval.hpp"
#include "lm/oracle.hpp"
#include "lm/parsers.hpp"
#include "perception/observe.hpp"
#include "support.hpp"

using plga::Catalog;
using plga::Scenario;
using namespace plga::abstraction;
using Catch::Matchers::Contains;

namespace {

Scenario scenario(const std::string& name) {
  const Scenario s = Scenario::load(plga::test::source_dir() / "scenarios" / (name + ".yaml"), Catalog::standard());
  return plga::for_participant(s, plga::Participants::standard(), "");
}

struct Seen {
  std::vector<DemoView> demos;
  std::vector<plga::perception::Observation> all;  // demos then test states
};

Seen observe(const Scenario& s) {
  plga::render::Renderer renderer(Catalog::standard(), s.settings.render, s.settings.workspace);
  const auto env = plga::envs::make_env(s, Catalog::standard());
  Seen seen;
  for (const auto& scene : plga::envs::demo_scenes(s, 0)) {
    auto o = plga::perception::observe(renderer, scene, s.settings.workspace);
    seen.demos.push_back({env->oracle(scene), o.caption.features(), o.phrases, plga::perception::things_of(scene)});
    seen.all.push_back(std::move(o));
  }
  for (const auto& scene : plga::envs::test_scenes(s, 0))
    seen.all.push_back(plga::perception::observe(renderer, scene, s.settings.workspace));
  return seen;
}

// a model with fixed replies: a preference distribution, and "yes" to every abstraction question
class Scripted : public plga::lm::LanguageModel {
 public:
  explicit Scripted(std::string preferences) : preferences_(std::move(preferences)) {}
  std::string backend() const override { return "scripted"; }
  std::string model() const override { return "test"; }
  plga::lm::Outcome complete(const plga::lm::Request& request) override {
    const bool preference = !plga::lm::read_abstraction_question(request.messages.back().content);
    plga::lm::Reply r;
    r.text = preference ? preferences_ : "Final answer: yes";
    return plga::lm::Outcome::success(r);
  }

 private:
  std::string preferences_;
};

// a backend that never replies, or replies only to the yes/no questions
class Down : public plga::lm::LanguageModel {
 public:
  explicit Down(bool answers_questions = false) : answers_questions_(answers_questions) {}
  std::string backend() const override { return "down"; }
  std::string model() const override { return "test"; }
  plga::lm::Outcome complete(const plga::lm::Request& request) override {
    if (answers_questions_ && plga::lm::read_abstraction_question(request.messages.back().content)) {
      plga::lm::Reply r;
      r.text = "Final answer: yes";
      return plga::lm::Outcome::success(r);
    }
    return plga::lm::Outcome::failed({"connection", "connection refused by 127.0.0.1:9", 0, 1});
  }

 private:
  bool answers_questions_;
};

}  // namespace

TEST_CASE("entropy in bits and the epsilon gate of active PLGA") {
  REQUIRE(plga::lm::entropy_bits({0.8, 0.2}) == Approx(0.7219).margin(1e-4));
  REQUIRE(plga::lm::entropy_bits({0.8, 0.1, 0.1}) == Approx(0.9219).margin(1e-4));
  REQUIRE(plga::lm::entropy_bits({1.0 / 3, 1.0 / 3, 1.0 / 3}) == Approx(1.585).margin(1e-3));
  REQUIRE_FALSE(should_ask(0.72, 1.0));
  REQUIRE_FALSE(should_ask(1.0, 1.0));  // asks only above
  REQUIRE(should_ask(1.0001, 1.0));
}

TEST_CASE("with the oracle language model PLGA's relevant features are the ground truth on every scenario") {
  for (const auto& entry : std::filesystem::directory_iterator(plga::test::source_dir() / "scenarios")) {
    if (entry.path().extension() != ".yaml") continue;
    const Scenario s = scenario(entry.path().stem().string());
    const Seen seen = observe(s);
    const auto [types, textures] = plga::harness::terms_seen(seen.all);
    plga::lm::OracleModel oracle(plga::harness::ground_truth(s));
    const auto human = simulated_human(s, plga::Participants::standard());
    const AbstractionRecord r =
        abstract(Method::plga, s.command, seen.demos, types, textures, oracle, human.get(), Catalog::standard());
    INFO(s.name << ": " << r.note);
    REQUIRE(!r.pairs.empty());
    REQUIRE(r.inference);
    REQUIRE(r.inference->entropy_bits == Approx(0.0).margin(1e-9));
    for (const auto& o : seen.all)
      for (const auto& f : o.caption.features()) {
        INFO(s.name << ": " << f.texture << " " << f.type);
        REQUIRE(r.relevant.matches(f.type, f.texture) == s.relevant.matches(f.type, f.texture));
      }
    // and LGA's are the command-only ground truth
    for (const auto& o : seen.all)
      for (const auto& f : o.caption.features())
        REQUIRE(r.lga->features.matches(f.type, f.texture) == s.language_relevant.matches(f.type, f.texture));
  }
}

TEST_CASE("PLGA asks about the Delta pair whose scenes differ in what lies in the way, not in where") {
  // Sweep layouts vary, so two demonstrations of one context are Delta pairs too (the things lie elsewhere);
  // the pair queried is one whose scenes show different kinds of things: the hot stove against the cold
  // one, the knife against a blunt thing, the rug against the floor.
  for (const std::string name : {"hot", "sharp", "sweepable"}) {
    const Scenario s = scenario(name);
    const Seen seen = observe(s);
    const auto [types, textures] = plga::harness::terms_seen(seen.all);
    plga::lm::OracleModel oracle(plga::harness::ground_truth(s));
    const AbstractionRecord r =
        abstract(Method::plga, s.command, seen.demos, types, textures, oracle, nullptr, Catalog::standard());
    REQUIRE(r.inference);
    INFO(name << ": pair " << r.pairs.front().a << ", " << r.pairs.front().b);
    REQUIRE(r.pairs.size() > 1);
    // the two demonstrations come from the two training contexts (10 demonstrations each)
    REQUIRE((r.pairs.front().a < 10) != (r.pairs.front().b < 10));
    REQUIRE(r.pairs.front().unexplained >= 0.0);
  }
}

TEST_CASE("active PLGA asks the human exactly when the entropy is above epsilon, and counts the words") {
  const Scenario s = scenario("favorite-food");  // participant p01
  const Seen seen = observe(s);
  const auto [types, textures] = plga::harness::terms_seen(seen.all);
  const auto human = simulated_human(s, plga::Participants::standard());
  Scripted sure(R"([["The user prefers apples", 0.8], ["The user prefers bananas", 0.2]])");
  const auto quiet =
      abstract(Method::active_plga, s.command, seen.demos, types, textures, sure, human.get(), Catalog::standard());
  REQUIRE(quiet.inference->entropy_bits == Approx(0.7219).margin(1e-4));
  REQUIRE_FALSE(quiet.asked);
  REQUIRE(quiet.preference == "The user prefers apples");

  Scripted unsure(
      R"([["The user prefers apples", 0.4], ["The user prefers bananas", 0.4], ["The user prefers yellow fruit", 0.2]])");
  const auto asked =
      abstract(Method::active_plga, s.command, seen.demos, types, textures, unsure, human.get(), Catalog::standard());
  REQUIRE(asked.asked);
  REQUIRE(asked.answer == "Apples. The sour green ones most, but any apple will do.");
  REQUIRE(asked.preference == asked.answer);
  REQUIRE(asked.words_typed == 11);
  const auto json = to_json(asked);
  REQUIRE(json["asked_human"] == true);
  REQUIRE(json["inference"]["hypotheses"].size() == 3);

  // passive PLGA never asks, whatever the entropy
  const auto passive =
      abstract(Method::plga, s.command, seen.demos, types, textures, unsure, human.get(), Catalog::standard());
  REQUIRE_FALSE(passive.asked);
  REQUIRE(passive.preference == "The user prefers apples");
}

TEST_CASE("active LGA takes the ticked features and counts them; GCBC asks nothing") {
  const Scenario s = scenario("preferred-dish");
  const auto human = simulated_human(s, plga::Participants::standard());
  Scripted model("[]");
  const auto r =
      abstract(Method::active_lga, s.command, {}, {"bowl"}, {"red"}, model, human.get(), Catalog::standard());
  REQUIRE(r.asked);
  REQUIRE(r.relevant.types == std::vector<std::string>{"tomato", "peach", "bowl", "large bowl"});
  REQUIRE(r.features_ticked == 5);  // four types and "any texture"
  const auto g = abstract(Method::gcbc, s.command, {}, {"bowl"}, {"red"}, model, nullptr, Catalog::standard());
  REQUIRE_FALSE(g.lga);
  REQUIRE(g.pairs.empty());
}

TEST_CASE("with no Delta pair PLGA falls back to LGA and says so") {
  const Scenario s = scenario("ripe");
  Seen seen = observe(s);
  for (auto& d : seen.demos) d.action = seen.demos.front().action;  // every demonstration the same
  const auto [types, textures] = plga::harness::terms_seen(seen.all);
  plga::lm::OracleModel oracle(plga::harness::ground_truth(s));
  const auto r = abstract(Method::plga, s.command, seen.demos, types, textures, oracle, nullptr, Catalog::standard());
  REQUIRE(r.pairs.empty());
  REQUIRE_THAT(r.note, Contains("no Delta pair") && Contains("falls back to LGA"));
  REQUIRE_FALSE(r.plga);
  REQUIRE(r.relevant.types == r.lga->features.types);
}

TEST_CASE("an unknown method is refused with the allowed names") {
  REQUIRE_THROWS_WITH(parse_method("plag"), Contains("unknown method 'plag' (did you mean 'plga'?)") &&
                                                Contains("allowed: gcbc, lga, plga, active-plga, active-lga"));
}

TEST_CASE("a person at the terminal answers the preference and ticks features, re-asked on a typo") {
  std::istringstream in("I like green apples\nappel, banana\napple, banana\nall\n");
  std::ostringstream out;
  const auto human = tty_human(in, out);
  REQUIRE(human->preference("bring me my favorite food") == "I like green apples");
  const auto ticked = human->features("bring me my favorite food", {"apple", "banana", "tomato"}, {"red", "green"});
  REQUIRE(ticked.types == std::vector<std::string>{"apple", "banana"});
  REQUIRE(ticked.all_textures);
  REQUIRE(features_ticked(ticked) == 3);
  REQUIRE_THAT(out.str(), Contains("not among the choices: appel") && Contains("Choose from: apple, banana, tomato"));
  std::istringstream empty("");
  REQUIRE_THROWS_WITH(tty_human(empty, out)->preference("x"), Contains("--human tty: no answer on standard input"));
}

TEST_CASE("an abstraction the language model did not answer is an error, never a result") {
  const Scenario s = scenario("ripe");
  const Seen seen = observe(s);
  const auto [types, textures] = plga::harness::terms_seen(seen.all);
  Down down;
  REQUIRE_THROWS_MATCHES(
      abstract(Method::lga, s.command, seen.demos, types, textures, down, nullptr, Catalog::standard()),
      plga::LmUnavailable,
      Catch::Matchers::Message("language model unavailable: " + std::to_string(types.size() + textures.size()) +
                               " of " + std::to_string(types.size() + textures.size()) +
                               " LGA questions got no reply (first: connection: connection refused by 127.0.0.1:9); "
                               "rerun with --retry-failed once it answers"));
  Down half(true);  // the questions answered, the preference query refused
  REQUIRE_THROWS_WITH(
      abstract(Method::plga, s.command, seen.demos, types, textures, half, nullptr, Catalog::standard()),
      Catch::Matchers::StartsWith("language model unavailable: the preference query got no reply (connection:"));
  // GCBC asks nothing, so a down model does not touch it
  REQUIRE_NOTHROW(abstract(Method::gcbc, s.command, seen.demos, types, textures, down, nullptr, Catalog::standard()));
}
