#include "lm/offline_internal.hpp"

#include <algorithm>

namespace plga::lm::internal {
namespace {

// The abstraction questions asked with a preference: the preference read back, then the candidate type or
// colour weighed against its concept.
class Abstraction {
 public:
  explicit Abstraction(const Lexicon& lex) : lex_(lex) {}

  // May the target have this type or colour, given the command and the preference?
  std::pair<bool, std::string> relevant(const std::string& command_text, const std::string& preference, bool about_type,
                                        const std::string& candidate, const std::vector<std::string>& palette) const {
    const Command command(lex_, command_text);
    const Stated stated(lex_, command, preference);
    return about_type ? relevant_type(command, stated, command_text + " " + preference, candidate, palette)
                      : relevant_colour(command, stated, candidate, palette);
  }

 private:
  const Lexicon& lex_;

  // A preference read back: "The user prefers ripe tomatoes over green ones" has its concept in the main
  // clause (the content words the command does not already say), the foil after "over" (or "rather than",
  // "instead of", "not"), and is against its concept when the main clause says "avoid", "never", "not".
  struct Stated {
    // the command's word, or its plural ("bowls" is a game in WordNet, so it is not stemmed to "bowl")
    static bool said_by(const Command& command, const std::string& w) {
      return std::any_of(command.words.begin(), command.words.end(),
                         [&](const std::string& c) { return c == w || plural(c) == w; });
    }
    std::vector<std::string> concept_words, foils;
    bool against = false;
    Stated(const Lexicon& lex, const Command& command, const std::string& preference) {
      std::string main = " " + preference + " ", foil;
      for (const std::string sep : {" over ", " rather than ", " instead of ", ", not ", " but not "})
        if (const auto at = main.find(sep); at != std::string::npos) {
          foil = main.substr(at + sep.size());
          main = main.substr(0, at);
          break;
        }
      for (const auto& w : words_of(main)) against |= is_negation(w);
      // "dry bowls, from the drying towel, ...": where the things come from is not the concept
      if (const auto at = main.find(", from "); at != std::string::npos) {
        const auto end = main.find(',', at + 1);
        main = main.substr(0, at) + (end == std::string::npos ? std::string() : main.substr(end));
      }
      for (const auto& w : lex.content(main))
        if (!said_by(command, w) && !contains(concept_words, w)) concept_words.push_back(w);
      foils = lex.content(foil);
    }
  };

  std::pair<bool, std::string> relevant_type(const Command& command, const Stated& stated, const std::string& context,
                                             const std::string& candidate,
                                             const std::vector<std::string>& palette) const {
    const Lexicon::Profile& p = lex_.type_profile(candidate, context);
    const bool asked = command.asks_for(lex_, candidate);
    double carries = 0.0;
    std::string because;
    bool classes = false;  // the concept names a kind of thing, not a quality of what the command asks for
    for (const auto& c : stated.concept_words) {
      if (contains(palette, c) || lex_.is_colour(c)) continue;
      classes |= lex_.is_noun(c) && !lex_.is_adjective(c) && !lex_.kind_of(c, command.nouns) &&
                 std::none_of(command.nouns.begin(), command.nouns.end(),
                              [&](const std::string& n) { return lex_.kind_of(n, {c}); });
      if (double b = lex_.bears(p, c); b > carries) carries = b, because = c;
      // GloVe association is a soft signal for an adjective: a thing closely related to it counts as carrying
      // it (what kind a thing is, WordNet says)
      if (carries < kBears && lex_.is_adjective(c) && lex_.related(c, head_noun(candidate)) > 2 * kRelated)
        carries = kBears, because = c;
    }
    const bool carries_it = carries >= kBears;
    // the foil names it by its last word ("over plates"; "letter A" is named by "a", not by "letter")
    const auto name = words_of(candidate);
    const bool is_foil = (contains(stated.foils, lex_.stem(name.empty() ? candidate : name.back())) ||
                          contains(stated.foils, candidate)) &&
                         !carries_it;
    const std::string a = "A " + candidate;
    switch (command.task) {
      case Task::path:  // what the command moves, or moves to, and what lies in its way
        if (asked) return {true, a + " is what the command moves or moves to."};
        if (carries_it)
          return {true, a + " is " + because + ", which the user " +
                            (stated.against ? "keeps away from" : "cares about") + ", so its place matters."};
        return {false, "Neither the command nor the preference bears on a " + candidate + "."};
      case Task::place:  // what is held, and where it may go
        if (asked) return {true, a + " is what the command puts down."};
        // what the user names as where things go may take them, whatever the command's verb; a toy carries a
        // concept through the figure it is shaped as ("rounded sides curving in at the top"), which no one
        // puts things on
        if (!stated.against && carries_it && !is_foil && !lex_.is_shaped_toy(candidate))
          return {true, a + " is " + because + ", where the user puts things."};
        if (!command.may_take(lex_, candidate)) return {false, a + " is not something to put things away in."};
        if (stated.against)
          return carries_it ? std::pair{false, a + " is " + because + ", which the user avoids."}
                            : std::pair{true, a + " fits the command and the preference does not rule it out."};
        return {false, "The preference does not point to a " + candidate + "."};
      case Task::pick:
        if (stated.against)
          return asked && !carries_it
                     ? std::pair{true, a + " fits the command and the preference does not rule it out."}
                     : std::pair{false, carries_it ? a + " is " + because + ", which the user avoids."
                                                   : "The command does not ask for a " + candidate + "."};
        if (is_foil) return {false, "The user prefers something else over a " + candidate + "."};
        if (carries_it) return {true, a + " is " + because + ", which the user prefers."};
        if (asked && !classes) return {true, a + " is what the command asks for."};
        return {false, classes ? a + " is not " + join(stated.concept_words) + "."
                               : "The command does not ask for a " + candidate + "."};
    }
    return {false, ""};
  }

  std::pair<bool, std::string> relevant_colour(const Command& command, const Stated& stated,
                                               const std::string& candidate,
                                               const std::vector<std::string>& palette) const {
    const auto cw = words_of(candidate);
    for (const auto& w : stated.foils)
      if (contains(cw, w) && (contains(palette, w) || lex_.is_colour(w)))
        return {false, "The user prefers other colours over " + candidate + "."};
    std::vector<std::string> named;  // colours and materials the preference names
    for (const auto& c : stated.concept_words)
      if (contains(palette, c) || lex_.is_colour(c)) named.push_back(c);
    if (!named.empty()) {
      bool match = false;
      for (const auto& m : named) match |= contains(cw, m) || lex_.bears(lex_.texture_profile(candidate), m) >= kBears;
      return {stated.against ? !match : match,
              candidate + (match ? " is " : " is not ") + join(named) +
                  (stated.against ? ", which the user avoids." : ", which the user named.")};
    }
    for (const auto& q : stated.concept_words)
      if (lex_.is_adjective(q) && lex_.signalled_by_colour(q)) {
        for (const auto& o : lex_.opposites(q))
          if (contains(cw, o)) return {false, candidate + " means not " + q + "."};
        std::vector<std::string> things = command.nouns;  // such things: the command's, and the preference's
        for (const auto& c : stated.concept_words)
          if (lex_.is_noun(c)) things.push_back(c);
        const auto natural = lex_.natural_colours(things, palette);
        if (natural.empty()) return {true, "Nothing about the preference rules this colour out."};
        const bool yes = std::any_of(cw.begin(), cw.end(), [&](const std::string& w) { return natural.count(w) > 0; });
        return {yes, candidate + (yes ? " is " : " is not ") + "a colour such things have when " + q + "."};
      }
    return {true, "The preference is not about colour, so any colour may do."};
  }
};

}  // namespace

std::pair<bool, std::string> relevant(const Lexicon& lex, const std::string& command_text,
                                      const std::string& preference, bool about_type, const std::string& candidate,
                                      const std::vector<std::string>& palette) {
  return Abstraction(lex).relevant(command_text, preference, about_type, candidate, palette);
}

}  // namespace plga::lm::internal
