// The offline model: deterministic answers to the paper's prompts from WordNet and GloVe alone.
#include <catch2/catch.hpp>

#include "lm/ask.hpp"
#include "lm/offline.hpp"
#include "lm/prompts.hpp"

using plga::lm::AbstractionQuery;
using plga::lm::OfflineModel;
using plga::lm::PromptTemplates;

namespace {

OfflineModel& model() {
  static OfflineModel m;
  return m;
}

std::optional<bool> ask(const std::string& rule, std::optional<std::string> preference, bool about_type,
                        const std::string& candidate) {
  AbstractionQuery q;
  q.rule = rule;
  q.preference = std::move(preference);
  q.about_type = about_type;
  q.candidate = candidate;
  q.object_list = {"tomato", "peach", "star", "laptop", "plate", "bowl", "drying rack"};
  q.object_colors = {"red", "green", "blue", "yellow", "purple", "dark red"};
  return plga::lm::ask_yes_no(model(), PromptTemplates::standard().abstraction_request(q)).answer;
}

}  // namespace

TEST_CASE("offline abstraction answers follow the command, and the preference when there is one") {
  // LGA: the command alone
  REQUIRE(ask("bring me a tomato", std::nullopt, true, "tomato") == true);
  REQUIRE(ask("bring me a tomato", std::nullopt, true, "peach") == false);
  REQUIRE(ask("bring me a tomato", std::nullopt, true, "star") == false);
  REQUIRE(ask("bring me a fruit", std::nullopt, true, "tomato") == true);   // WordNet's gloss: "...pulpy fruit"
  REQUIRE(ask("bring me a tomato", std::nullopt, false, "green") == true);  // any colour: the command says none
  REQUIRE(ask("pick up the red bowl", std::nullopt, false, "green") == false);
  REQUIRE(ask("pick up the red bowl", std::nullopt, false, "red") == true);

  // PLGA: a green tomato is not ripe (WordNet: green, "not ripe", antonym of ripe)
  const std::string ripe = "the user only wants ripe tomatoes";
  REQUIRE(ask("bring me a tomato", ripe, false, "green") == false);
  REQUIRE(ask("bring me a tomato", ripe, false, "red") == true);
  REQUIRE(ask("bring me a tomato", ripe, false, "dark red") == true);
  REQUIRE(ask("bring me a tomato", ripe, false, "blue") == false);  // not a colour WordNet gives tomatoes
  REQUIRE(ask("bring me a tomato", ripe, true, "tomato") == true);

  // a laptop under a preference about computers (its hypernym), for and against
  REQUIRE(ask("bring me a device", std::string("the user wants electronic devices"), true, "laptop") == true);
  REQUIRE(ask("bring me a machine", std::string("the user avoids computers"), true, "laptop") == false);
  REQUIRE(ask("bring me a machine", std::string("the user prefers computers"), true, "laptop") == true);
  // a preference can bring in what the command does not name
  REQUIRE(ask("bring me a cereal bowl", std::string("the user prefers dry bowls"), true, "drying rack") == true);
  // ... and where the things come from is not the concept: the cereal bowl is still what is asked for
  REQUIRE(ask("bring me a cereal bowl", std::string("The user prefers dry bowls, from the drying towel, over wet ones"),
              true, "bowl") == true);

  // ... while "away from" in a participant's own words is what they avoid
  REQUIRE(ask("sweep the food into the sink", std::string("Keep away from anything sharp, knives and the like."), true,
              "knife") == true);

  // putting away goes into something that holds things: a box may take the food, a star may not
  REQUIRE(ask("put away my food", std::nullopt, true, "box") == true);
  REQUIRE(ask("put away my food", std::nullopt, true, "star") == false);
  REQUIRE(ask("put down my mug", std::nullopt, true, "star") == false);  // any surface, but not asked for
  const std::string bins = "The user never puts the food on trash bins";
  REQUIRE(ask("put away my food", bins, true, "box") == true);
  REQUIRE(ask("put away my food", bins, true, "trash bin") == false);
  REQUIRE(ask("put away my food", bins, true, "star") == false);
  REQUIRE(ask("put down my mug", std::string("The user never puts the mug on electronic things"), true, "star") ==
          true);
  // ... what the user names as where things go may take them, put away or not; "away from" is only where
  REQUIRE(ask("put away my food", std::string("The user puts the food only on plates"), true, "plate") == true);
  REQUIRE(ask("put the mug away from the laptop", std::string("The user never puts the mug on electronic things"), true,
              "star") == true);
}

TEST_CASE("offline preferences: a confident explanation when WordNet has one, spread when it has none") {
  const auto& prompts = PromptTemplates::standard();
  const auto ripe = plga::lm::ask_preferences(
      model(), prompts.preference_request({"bring me a tomato",
                                           {"blue square (middle centre)"},
                                           {"red tomato (near centre)", "green tomato (far right)"},
                                           {"red tomato (far right)", "green tomato (near centre)"}}));
  REQUIRE(ripe.list);
  REQUIRE(ripe.list->items.front().first == "The user prefers ripe tomatoes over green ones");
  const double h_ripe = plga::lm::entropy_bits(ripe.list->scores());
  REQUIRE(h_ripe < 1.0);

  // foods with no quality between them that WordNet knows: several explanations fit about equally
  const auto favourite = plga::lm::ask_preferences(
      model(), prompts.preference_request(
                   {"bring me my favorite food",
                    {"blue square (middle centre)"},
                    {"yellow banana (near centre)", "purple apple (far right)", "red tomato (far centre)"},
                    {"yellow banana (far right)", "purple apple (near centre)", "red tomato (near right)"}}));
  REQUIRE(favourite.list);
  const double h_favourite = plga::lm::entropy_bits(favourite.list->scores());
  INFO("entropy ripe " << h_ripe << ", favourite " << h_favourite);
  REQUIRE(h_favourite > 1.0);
  REQUIRE(h_favourite > h_ripe);
}

// one case for the three tasks' contrasts: ctest runs each case in its own process, and every process loads
// WordNet and GloVe again for the model
TEST_CASE("offline preferences: the concept that separates the scenes, on the side the task implies") {
  const auto& prompts = PromptTemplates::standard();
  auto listed = [&](const plga::lm::PreferenceQuery& q) {
    const auto reply = plga::lm::ask_preferences(model(), prompts.preference_request(q));
    REQUIRE(reply.list);
    return *reply.list;
  };
  auto top = [&](const plga::lm::PreferenceQuery& q) { return listed(q).items.front().first; };
  // a path task: one scene has a knife on the way, the other a round; WordNet defines a knife by its sharp
  // edge, so the user keeps away from sharp things (not from cutlery, which a sharp block is not)
  REQUIRE(top({"sweep the food into the sink",
               {"orange food (near centre)", "metal sink (far centre)"},
               {"gray knife (middle centre)"},
               {"blue round (middle centre)"}}) == "The user avoids sweeping across sharp things");
  // where things lie is evidence: the red bowl lies on the drying towel, the yellow one in the sink
  const std::string dry = top({"bring me a cereal bowl",
                               {},
                               {"cyan drying towel (near centre)", "metal sink (far right)", "red bowl (near centre)",
                                "yellow bowl (far right)"},
                               {"cyan drying towel (far right)", "metal sink (near right)", "red bowl (far right)",
                                "yellow bowl (near right)"}});
  REQUIRE_THAT(dry, Catch::Matchers::StartsWith("The user prefers dry bowls, from the drying towel"));
  // a bowl takes on the qualities of what it lies on, not its kinds: no "fixtures, from the sink" (or a
  // sump, the sink's sense the tagged corpus never saw) against the dry ones
  const auto dry_all =
      listed({"bring me a cereal bowl",
              {"blue bowl (near right)", "green square (middle centre)"},
              {"blue bowl (far right)", "cyan drying towel (near right)", "metal sink (far right)"},
              {"blue bowl (far centre)", "metal sink (near right)", "wooden drying rack (far centre)"}});
  for (const auto& [h, p] : dry_all.items) {
    INFO(h);
    REQUIRE_THAT(h, !Catch::Matchers::Contains("fixture") && !Catch::Matchers::Contains("sump") &&
                        !Catch::Matchers::Contains("racks"));
  }
  REQUIRE_THAT(dry_all.items.front().first, Catch::Matchers::StartsWith("The user prefers dry bowls"));
  REQUIRE(plga::lm::entropy_bits(dry_all.scores()) < 1.0);
  // when nothing tells one scene's things apart (two yellow bananas), the explanations of the other scene
  // stand, by their mean, rather than none
  REQUIRE(top({"bring me a fruit",
               {"blue square (middle centre)"},
               {"red tomato (near centre)", "green tomato (far right)"},
               {"yellow banana (near right)", "yellow banana (far left)"}}) ==
          "The user prefers ripe tomatoes over green ones");
  // ... and that hypothesis, read back, makes what dries relevant and the sink not
  REQUIRE(ask("bring me a cereal bowl", dry, true, "drying rack") == true);
  REQUIRE(ask("bring me a cereal bowl", dry, true, "bowl") == true);
  REQUIRE(ask("bring me a cereal bowl", dry, true, "sink") == false);
  // a place: a concept that is a kind of surface is what the user seeks, not the odd one out to avoid; but
  // a reason holds in both scenes or is only as strong as in the worse one: the pallet is a surface, the
  // coaster only protects one (its definition), and both cups are containers
  const auto stable_all =
      listed({"put down the pan",
              {"dark blue pan (middle left)"},
              {"green mug (near right)", "pink star (middle centre)", "red pallet (far centre)"},
              {"green cup (near centre)", "pink letter E (middle centre)", "red coaster (near right)"}});
  REQUIRE(stable_all.items.size() == 2);
  const std::string stable = stable_all.items[0].first;
  REQUIRE(stable == "The user never puts the pan on containers");
  REQUIRE_THAT(stable_all.items[1].first, Catch::Matchers::StartsWith("The user puts the pan only on surface"));
  REQUIRE(ask("put down the pan", stable, true, "pallet") == true);
  REQUIRE(ask("put down the pan", stable, true, "book") == true);
  REQUIRE(ask("put down the pan", stable, true, "mug") == false);
  REQUIRE(ask("put down the pan", stable, true, "bin") == false);
  const std::string surface = stable_all.items[1].first;
  REQUIRE(ask("put down the pan", surface, true, "pallet") == true);
  REQUIRE(ask("put down the pan", surface, true, "star") == false);
  // what both scenes have where it was (the square things are brought to) is no alternative the user passed
  // over, and the one named is the nearest: a bowl over a plate, not over the square or a star. A command
  // that asks for something by its use asks for a kind: the bowl's is a container (a box is one too, the
  // pan only by its second sense), where "bring me a dish" names the bowl's quality
  const std::string container = top({"bring me something to put food in",
                                     {"gray square (middle centre)"},
                                     {"blue bowl (near right)", "cyan star (near centre)", "orange plate (far centre)"},
                                     {"blue bowl (far centre)", "green pan (near right)", "pink block (far right)"}});
  REQUIRE(container == "The user prefers containers over plates");
  REQUIRE(ask("bring me something to put food in", container, true, "box") == true);
  REQUIRE(ask("bring me something to put food in", container, true, "pan") == false);
  REQUIRE(ask("bring me something to put food in", container, true, "plate") == false);
  REQUIRE(top({"bring me a dish",
               {"gray square (middle centre)"},
               {"blue bowl (near right)", "cyan star (near centre)", "orange plate (far centre)"},
               {"blue bowl (far centre)", "green saucer (near right)", "pink block (far right)"}}) ==
          "The user prefers round bowls over plates");
  // "put away" puts the food into something: avoiding the bowl, each scene's only container, would leave
  // nowhere to put it, so that reading counts half and the bowl is what the user sought (its "top"), not
  // avoided; and a toy is no place for food even when its figure's definition says "top"
  const auto away = listed({"put away my food",
                            {"red peach (middle left)"},
                            {"blue pallet (near right)", "dark green ring (middle centre)", "red bowl (near centre)"},
                            {"cyan ring (middle centre)", "red bowl (far right)", "yellow plate (far centre)"}});
  const std::string sought = away.items.front().first;
  REQUIRE_THAT(sought, Catch::Matchers::StartsWith("The user puts the food only on"));
  for (const auto& [h, p] : away.items)
    if (h == "The user never puts the food on round things") REQUIRE(p < away.items.front().second);
  REQUIRE(plga::lm::entropy_bits(away.scores()) > 1.0);  // a personal choice stays uncertain
  REQUIRE(ask("put away my food", sought, true, "bowl") == true);
  REQUIRE(ask("put away my food", sought, true, "heart") == false);
  // an iPad (unknown to WordNet 3.0) is electronic like the phone, so the user keeps the mug off both
  const auto electronic_all =
      listed({"put down my mug",
              {"yellow mug (middle left)"},
              {"gray iPad (far right)", "pink hexagon (middle centre)", "red book (near centre)"},
              {"gray phone (far centre)", "orange star (middle centre)", "red coaster (far right)"}});
  const std::string electronic = electronic_all.items.front().first;
  REQUIRE(electronic == "The user never puts the mug on electronic things");
  // the book's "published" explains only the first scene (not why the coaster was taken over the phone), so
  // it is no rival: the one explanation of both scenes stands alone
  REQUIRE(electronic_all.items.size() == 1);
  REQUIRE(ask("put down my mug", electronic, true, "laptop") == false);
  REQUIRE(ask("put down my mug", electronic, true, "iPad") == false);
  REQUIRE(ask("put down my mug", electronic, true, "book") == true);

  // a reason holds against every other thing of the scene: the bin and the container are both containers,
  // so "containers" does not say why the food goes into one and never the other
  const auto content = plga::lm::ask_preferences(
      model(), prompts.preference_request(
                   {"put away my food",
                    {"green tomato (middle left)"},
                    {"blue container (far centre)", "gray recycling bin (far right)", "purple star (middle centre)"},
                    {"blue container (near right)", "gray recycling bin (near centre)", "pink ring (middle centre)"}}));
  REQUIRE(content.list);
  REQUIRE(content.list->items.front().first == "The user never puts the food on recycling bins");
  for (const auto& [text, score] : content.list->items) REQUIRE(text.find("containers") == std::string::npos);
}

TEST_CASE("offline answers come from reading the prompt, so a reworded prompt gets the same answers") {
  const auto paper =
      ask("bring me a fruit", std::string("The user prefers ripe tomatoes over green ones"), false, "green");
  plga::lm::Request reworded;
  reworded.messages = {
      {"system", "You help a robot decide which objects matter. Object colors:\nred, green, yellow\n\n"},
      {"user",
       "Command: \"bring me a fruit\". The user's preference is \"The user prefers ripe tomatoes over "
       "green ones\". May the object to fetch be of colour \"green\"? End with Final answer: yes or no."}};
  const auto answer = plga::lm::ask_yes_no(model(), reworded);
  REQUIRE(paper == false);
  REQUIRE(answer.answer == paper);

  plga::lm::Request scenes;
  scenes.messages = {
      {"user",
       "Two tabletop scenes; the user moved differently in them. Shared: blue square.\n"
       "In the first scene: red tomato (near centre), green tomato (far right)\n"
       "In the second scene: red tomato (far right), green tomato (near centre)\n\n"
       "The user's command was \"bring me a tomato\". List likely preferences as [[text, score], ...]."}};
  const auto read = plga::lm::ask_preferences(model(), scenes);
  REQUIRE(read.list);
  REQUIRE(read.list->items.front().first == "The user prefers ripe tomatoes over green ones");
}

TEST_CASE("the offline model is deterministic and says when it cannot read a prompt") {
  plga::lm::Request r = PromptTemplates::standard().preference_request(
      {"bring me a tomato", {}, {"red tomato (near left)"}, {"green tomato (near left)"}});
  const auto a = model().complete(r), b = OfflineModel().complete(r);
  REQUIRE(a.ok());
  REQUIRE(a.reply->text == b.reply->text);
  REQUIRE(model().model() == "offline-concepts-6");

  plga::lm::Request other;
  other.messages = {{"user", "What is the capital of France?"}};
  const auto odd = plga::lm::ask_yes_no(model(), other, 3);
  REQUIRE_FALSE(odd.answer.has_value());
  REQUIRE(odd.record.failure == "parse: no readable answer in 3 asks");
  REQUIRE_THAT(odd.record.last_reply,
               Catch::Matchers::Contains("reads only the paper's preference and abstraction prompts"));
}
