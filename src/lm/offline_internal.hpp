#pragma once
// What the offline model's two files share: the thresholds both weigh a thing's concepts by, and the
// command read once (offline.cpp answers the preference query, offline_abstraction.cpp the abstraction
// questions asked with a preference). Not installed: the model's interface is lm/offline.hpp.
#include <algorithm>
#include <string>
#include <utility>
#include <vector>

#include "lm/lexicon.hpp"

namespace plga::lm::internal {

// A profile weight at or above this means the thing carries the concept (a hypernym of its first sense
// is 0.9, of its second 0.225; a word of its first definition 0.6, a quality in it 0.9).
constexpr double kBears = 0.3;
// GloVe relatedness (hubness removed) above which a quality fits a thing: between pairs like ripe/tomato
// (0.44), hot/stove (0.25), sharp/knife (0.18) and hot/sink (0.07)
constexpr double kRelated = 0.15;

// What the command asks the robot to do, from its verb: the grammar of English commands.
enum class Task { pick, place, path };
Task task_of(const std::string& command);

bool contains(const std::vector<std::string>& v, const std::string& x);
std::string join(const std::vector<std::string>& words);

// The command, read once: its verb's task, its nouns (the things it asks for, or holds), the nouns of a
// purpose ("something to put food in": food) and its words.
struct Command {
  Task task = Task::pick;
  bool stores = false;  // "put away", "store", "stow": the thing goes into something that holds it
  std::vector<std::string> words, nouns, purpose;
  Command(const Lexicon& lex, const std::string& text) : task(task_of(text)), words(lex.content(text)) {
    const auto all = words_of(text);
    const auto away = std::find(all.begin(), all.end(), "away");  // "away from the laptop" is where, not how
    stores = task == Task::place && !all.empty() &&
             (all.front() == "store" || all.front() == "stow" ||
              (away != all.end() && (away + 1 == all.end() || *(away + 1) != "from")));
    bool in_purpose = false;
    for (std::size_t i = 1; i < all.size(); ++i) {
      if ((all[i] == "something" || all[i] == "anything") && i + 1 < all.size() && all[i + 1] == "to")
        in_purpose = true;
      const std::string w = lex.stem(all[i]);
      if (is_function_word(all[i]) || is_negation(all[i]) || !lex.is_noun(w)) continue;
      (in_purpose ? purpose : nouns).push_back(w);
    }
  }
  /// what the command asks for (or holds): a kind of its nouns, or a thing whose definition serves its purpose
  bool asks_for(const Lexicon& lex, const std::string& type) const {
    return lex.kind_of(type, nouns) || (!purpose.empty() && lex.serves(type, purpose));
  }
  /// where a place command may put its thing: anywhere, or into a container when it puts the thing away
  bool may_take(const Lexicon& lex, const std::string& type) const {
    return task == Task::place && (!stores || lex.kind_of(type, {"container"}));
  }
};

/// The abstraction question asked with a preference: whether the target may have `candidate` as its type
/// (`about_type`) or colour, and the sentence that says why.
std::pair<bool, std::string> relevant(const Lexicon& lex, const std::string& command_text,
                                      const std::string& preference, bool about_type, const std::string& candidate,
                                      const std::vector<std::string>& palette);

}  // namespace plga::lm::internal
