#include <catch2/catch.hpp>

#include "lm/ask.hpp"
#include "lm/parsers.hpp"
#include "lm/prompts.hpp"

using Catch::Matchers::Contains;
using plga::lm::parse_final_answer;
using plga::lm::parse_preferences;

TEST_CASE("yes/no is read after Final answer, however it is dressed") {
  REQUIRE(parse_final_answer("Tomatoes are red when ripe.\nFinal answer: yes") == true);
  REQUIRE(parse_final_answer("Step 1: ...\nFinal Answer: Yes.") == true);
  REQUIRE(parse_final_answer("**Final answer:** **No**") == false);
  REQUIRE(parse_final_answer("final answer - NO, because a laptop is electronic.") == false);
  REQUIRE(parse_final_answer("### Final Answer\n\nyes") == true);
  REQUIRE(parse_final_answer("Final answer: \"no\"\n\nLet me know if you need more.") == false);
  // the last marker counts: reasoning may quote the format first
  REQUIRE(parse_final_answer("I must end with \"Final answer:\" and yes or no.\nFinal answer: no") == false);
  REQUIRE(parse_final_answer("Thinking it over...\nYes.") == true);
  // no answer line: unreadable
  REQUIRE_FALSE(parse_final_answer("A tomato could be green if unripe, but it depends.").has_value());
  REQUIRE_FALSE(parse_final_answer("Final answer: maybe").has_value());
  REQUIRE_FALSE(parse_final_answer("").has_value());
}

TEST_CASE("preference lists are found in prose and code fences") {
  SECTION("prose before the list") {
    const auto p = parse_preferences(
        "The user picks the red tomato each time. Possible preferences:\n"
        "[[\"User prefers ripe fruits and vegetables over unripe ones\", 0.8], [\"User avoids picking fruits with a "
        "star shape\", 0.2]]\nThese reflect...");
    REQUIRE(p);
    REQUIRE(p->items.size() == 2);
    REQUIRE(p->items[0].first == "User prefers ripe fruits and vegetables over unripe ones");
    REQUIRE(p->items[0].second == Approx(0.8));
    REQUIRE_FALSE(p->normalised);
  }
  SECTION("fenced JSON, scores that do not sum to 1") {
    const auto p = parse_preferences("```json\n[\n  [\"avoid hot objects\", 0.6],\n  [\"shortest path\", 0.6]\n]\n```");
    REQUIRE(p);
    REQUIRE(p->normalised);
    REQUIRE(p->raw_sum == Approx(1.2));
    REQUIRE(p->items[1].second == Approx(0.5));
  }
  SECTION("Python quotes and an apostrophe") {
    const auto p =
        parse_preferences("[['User's favourite is green apples', 0.4], ['bananas over apples', 0.4], ['yellow', 0.2]]");
    REQUIRE(p);
    REQUIRE(p->items[0].first == "User's favourite is green apples");
    REQUIRE(plga::lm::entropy_bits(p->scores()) == Approx(1.5219).margin(1e-3));
  }
  SECTION("bracketed words before the real list are skipped") {
    const auto p = parse_preferences("Scene [1] differs. [[\"ripe\", 1]]");
    REQUIRE(p);
    REQUIRE(p->items.size() == 1);
  }
  SECTION("nothing readable") {
    REQUIRE_FALSE(parse_preferences("I think the user likes ripe tomatoes.").has_value());
    REQUIRE_FALSE(parse_preferences("[[\"ripe\", -0.5]]").has_value());
    REQUIRE_FALSE(parse_preferences("[[\"ripe\", 0.5], [\"unfinished\"").has_value());
  }
}

TEST_CASE("entropy in bits matches the paper's figures") {
  REQUIRE(plga::lm::entropy_bits({0.8, 0.2}) == Approx(0.7219).margin(1e-4));
  REQUIRE(plga::lm::entropy_bits({0.8, 0.1, 0.1}) == Approx(0.9219).margin(1e-4));
  REQUIRE(plga::lm::entropy_bits({1.0 / 3, 1.0 / 3, 1.0 / 3}) == Approx(1.585).margin(1e-3));
  REQUIRE(plga::lm::entropy_bits({1.0, 0.0}) == 0.0);
}

namespace {
// a real LanguageModel whose replies follow a script, one per call
class Scripted : public plga::lm::LanguageModel {
 public:
  explicit Scripted(std::vector<std::string> replies) : replies_(std::move(replies)) {}
  std::string backend() const override { return "scripted"; }
  std::string model() const override { return "script"; }
  plga::lm::Outcome complete(const plga::lm::Request& r) override {
    seeds.push_back(r.seed.value_or(-1));
    if (calls >= replies_.size()) return plga::lm::Outcome::failed({"connection", "script ran out", 0, 1});
    plga::lm::Reply reply;
    reply.text = replies_[calls++];
    reply.usage = {10, 5};
    return plga::lm::Outcome::success(reply);
  }
  std::size_t calls = 0;
  std::vector<std::int64_t> seeds;

 private:
  std::vector<std::string> replies_;
};
}  // namespace

TEST_CASE("an unreadable reply is asked again with a new seed, at most 10 times") {
  Scripted model({"hmm", "let me think", "Final answer: yes"});
  const auto r = plga::lm::ask_yes_no(model, plga::lm::Request{});
  REQUIRE(r.answer == true);
  REQUIRE(r.record.asks == 3);
  REQUIRE(r.record.parse_failures == 2);
  REQUIRE(model.seeds == std::vector<std::int64_t>{-1, 1, 2});
  REQUIRE(r.record.usage.prompt_tokens == 30);

  Scripted stubborn(std::vector<std::string>(12, "no idea"));
  const auto give_up = plga::lm::ask_preferences(stubborn, plga::lm::Request{});
  REQUIRE_FALSE(give_up.list.has_value());
  REQUIRE(give_up.record.asks == 10);
  REQUIRE(give_up.record.failure == "parse: no readable answer in 10 asks");

  Scripted broken({});
  const auto failed = plga::lm::ask_yes_no(broken, plga::lm::Request{});
  REQUIRE(failed.record.asks == 1);
  REQUIRE_THAT(failed.record.failure, Contains("connection: script ran out"));
}

TEST_CASE("the paper's prompts are filled slot by slot and versioned") {
  const auto& t = plga::lm::PromptTemplates::standard();
  REQUIRE_THAT(t.version(), Catch::Matchers::StartsWith("paper-1+"));
  plga::lm::AbstractionQuery q;
  q.rule = "bring me a tomato";
  q.candidate = "green";
  q.about_type = false;
  q.object_list = {"tomato", "star"};
  q.object_colors = {"red", "green"};
  const auto lga = t.abstraction_request(q);
  REQUIRE(lga.messages.size() == 2);
  REQUIRE_THAT(lga.messages[0].content, Contains("Object types:\ntomato, star\nObject colors:\nred, green"));
  REQUIRE_THAT(lga.messages[1].content, Contains("The command is \"bring me a tomato\". In an instantiation") &&
                                            Contains("could the target object have object color \"green\"?") &&
                                            Contains("\"Final answer:\" followed by \"yes\" or \"no\"."));
  q.preference = "the user only wants ripe tomatoes";
  const auto plga_request = t.abstraction_request(q);
  REQUIRE_THAT(plga_request.messages[1].content, Contains("preference: \"the user only wants ripe tomatoes\""));
  REQUIRE(plga_request.template_version != lga.template_version);

  const auto pref = t.preference_request({"bring me a tomato", {"blue square"}, {"red tomato near"}, {}});
  REQUIRE_THAT(pref.messages[0].content, Contains("following features:\nblue square\n") &&
                                             Contains("First scene-\nred tomato near\nSecond scene-\n(none)\n") &&
                                             Contains("[[\"answer\", score], [\"answer\", score], ...]"));
  REQUIRE(pref.template_version == t.version() + "/preference");
}

TEST_CASE("preference lists: a reply nested 200 000 deep is read in one pass, and the lists in it still found") {
  const std::string deep = std::string(200000, '[') + std::string(200000, ']');
  REQUIRE_FALSE(parse_preferences(deep).has_value());
  REQUIRE_FALSE(parse_preferences(std::string(400000, '[')).has_value());
  const auto after = parse_preferences(deep + " [[\"ripe fruit\", 0.7], [\"red things\", 0.3]]");
  REQUIRE(after);
  REQUIRE(after->items.size() == 2);
  const auto inside = parse_preferences(std::string(100, '[') + "[\"ripe fruit\", 1]" + std::string(100, ']'));
  REQUIRE(inside);
  REQUIRE(inside->items[0].first == "ripe fruit");
  // brackets in a Python string deepen the scan, not the list its reading gives
  const auto quoted = parse_preferences("[['a [b] c', 0.5], ['d', 0.5]]");
  REQUIRE(quoted);
  REQUIRE(quoted->items[0].first == "a [b] c");
}
