#include "lm/offline.hpp"

#include "lm/prompts.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include <nlohmann/json.hpp>

namespace plga::lm {
namespace {

// English function words and the words people use to state a preference: grammar, not domain knowledge
const std::set<std::string>& function_words() {
  static const std::set<std::string> words = {
      "a", "an", "the", "me", "my", "i", "to", "in", "into", "on", "onto", "of", "and", "or", "with", "for", "from",
      "some", "something", "any", "anything", "it", "its", "that", "this", "these", "those", "is", "are", "be",
      "down", "up", "away", "over", "off", "out", "user", "users", "person", "they", "them", "their", "prefers",
      "prefer", "preference", "likes", "like", "wants", "want", "only", "always", "ones", "one", "objects",
      "object", "things", "thing", "over", "than", "more", "most", "less", "very", "both", "all", "each", "by",
      "at", "as", "who", "which", "when", "where", "while", "because", "so", "just", "also", "rather"};
  return words;
}

// words that turn a preference against its concept
const std::set<std::string>& negations() {
  static const std::set<std::string> words = {"avoid", "avoids", "not", "never", "no", "non", "dislike",
                                              "dislikes", "hate", "hates", "without", "except", "nothing"};
  return words;
}

std::vector<std::string> words_of(const std::string& text) {
  std::vector<std::string> out;
  std::string w;
  for (char c : text + " ") {
    if (std::isalpha(static_cast<unsigned char>(c))) {
      w += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    } else if (!w.empty()) {
      out.push_back(w);
      w.clear();
    }
  }
  return out;
}

std::string singular(const WordNet& wn, const std::string& w) {
  if (!wn.senses(w, WordNet::Pos::noun).empty() || w.size() < 4) return w;
  for (const std::string& tail : {std::string("es"), std::string("s")})
    if (w.size() > tail.size() && w.compare(w.size() - tail.size(), tail.size(), tail) == 0) {
      const std::string stem = w.substr(0, w.size() - tail.size());
      if (!wn.senses(stem, WordNet::Pos::noun).empty()) return stem;
    }
  return w;
}

// English plural of a noun phrase's last word: grammar, as an English speaker writes it
std::string plural(const std::string& noun) {
  auto ends = [&](const std::string& t) { return noun.size() >= t.size() && noun.compare(noun.size() - t.size(), t.size(), t) == 0; };
  const bool consonant_before = noun.size() >= 2 && std::string("aeiou").find(noun[noun.size() - 2]) == std::string::npos;
  if (ends("s") || ends("x") || ends("z") || ends("ch") || ends("sh") || (ends("o") && consonant_before)) return noun + "es";
  if (ends("y") && consonant_before) return noun.substr(0, noun.size() - 1) + "ies";
  return noun + "s";
}

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  if (text.find("(none)") != std::string::npos) return out;
  std::string item;
  int depth = 0;
  for (char c : text + ",") {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == ',' && depth == 0) {
      const auto b = item.find_first_not_of(" \n"), e = item.find_last_not_of(" \n");
      if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
      item.clear();
    } else {
      item += c;
    }
  }
  return out;
}

std::string between(const std::string& text, const std::string& from, const std::string& to) {
  const auto a = text.find(from);
  if (a == std::string::npos) return "";
  const auto b = text.find(to, a + from.size());
  return text.substr(a + from.size(), b == std::string::npos ? std::string::npos : b - a - from.size());
}

// relatedness above which a word counts as about a concept (GloVe cosine, hubness removed): set between
// pairs like hot/stove (0.25), electronics/laptop (0.21), sharp/knife (0.18) and hot/sink (0.07)
constexpr double kRelated = 0.15;

}  // namespace

struct OfflineModel::Knowledge {
  const WordNet& wn;
  const Embeddings& emb;
  mutable std::map<std::string, double> hub;   // mean similarity of a word to the background

  std::vector<std::string> background_words;  // frequent generic words: what "related to everything" means

  Knowledge(const WordNet& w, const Embeddings& e) : wn(w), emb(e), background_words(make_background(e)) {}

  // GloVe cosine minus how similar each word is to everything (colours and common words are "hubs"
  // that look close to every word), so that only specific relatedness remains
  double related(const std::string& a, const std::string& b) const {
    const auto s = emb.similarity(a, b);
    if (!s) return 0.0;
    return *s - 0.5 * (hubness(a) + hubness(b));
  }
  double hubness(const std::string& w) const {
    if (auto it = hub.find(w); it != hub.end()) return it->second;
    double sum = 0.0;
    int n = 0;
    for (const auto& r : background_words) {
      if (auto s = emb.similarity(w, r)) sum += *s, ++n;
    }
    return hub[w] = n ? sum / n : 0.0;
  }
  static std::vector<std::string> make_background(const Embeddings& emb) {
    std::vector<std::string> out;
      for (const char* w : {"time", "year", "people", "way", "day", "man", "thing", "woman", "life", "child",
                            "world", "school", "state", "family", "student", "group", "country", "problem", "hand",
                            "part", "place", "case", "week", "company", "system", "program", "question", "work",
                            "government", "number", "night", "point", "home", "water", "room", "mother", "area",
                            "money", "story", "fact", "month", "lot", "right", "study", "book", "eye", "job", "word",
                            "business", "issue", "side", "kind", "head", "house", "service", "friend", "father",
                            "power", "hour", "game", "line", "end", "member", "law", "car", "city", "community",
                            "name", "president", "team", "minute", "idea", "kid", "body", "information", "back",
                            "parent", "face", "others", "level", "office", "door", "health", "person", "art", "war",
                            "history", "party", "result", "change", "morning", "reason", "research", "girl", "guy",
                            "moment", "air", "teacher", "force", "education", "good", "new", "first", "last", "long",
                            "great", "little", "own", "other", "old", "big", "high", "different", "small", "large",
                            "next", "early", "young", "important", "few", "public", "bad", "same", "able"})
      if (emb.vector(w)) out.push_back(w);
    return out;
  }

  // is this a kind of (or the same as) one of the command's nouns, by WordNet's hypernyms or by the
  // definition of one of its two commonest senses ("tomato: ... pulpy fruit eaten as a vegetable")?
  bool kind_of(const std::string& candidate, const std::vector<std::string>& nouns) const {
    const auto cw = words_of(candidate);
    const std::string head = cw.empty() ? candidate : cw.back();
    for (const auto& n : nouns) {
      if (candidate == n || head == n) return true;
      if (wn.is_a(candidate, n) || wn.is_a(head, n)) return true;
      const auto& senses = wn.senses(candidate, WordNet::Pos::noun).empty() ? wn.senses(head, WordNet::Pos::noun)
                                                                              : wn.senses(candidate, WordNet::Pos::noun);
      for (std::size_t i = 0; i < senses.size() && i < 2; ++i) {
        const auto gloss = words_of(wn.synset(senses[i]).gloss);
        if (std::find(gloss.begin(), gloss.end(), n) != gloss.end()) return true;
      }
    }
    return false;
  }

  // a hypernym of the candidate is named after the concept: a phone is "electronic equipment"
  bool kind_named(const std::string& candidate, const std::string& quality) const {
    if (quality.size() < 5) return false;
    const std::string stem = quality.substr(0, quality.size() - 1);
    for (auto s : wn.senses(candidate, WordNet::Pos::noun))
      for (auto a : wn.ancestors(s))
        for (const auto& w : wn.synset(a).words)
          for (const auto& part : words_of(w))
            if (part.compare(0, stem.size(), stem) == 0) return true;
    return false;
  }

  // colour words named in the gloss of a noun's senses: its natural colours ("red or yellow pulpy fruit")
  std::set<std::string> natural_colours(const std::vector<std::string>& nouns, const std::vector<std::string>& palette) const {
    std::set<std::string> out;
    for (const auto& n : nouns)
      for (auto s : wn.senses(n, WordNet::Pos::noun))
        for (const auto& w : words_of(wn.synset(s).gloss))
          for (const auto& colour : palette)
            if (w == colour) out.insert(colour);
    return out;
  }

  // an adjective sense of the word is the opposite of the concept ("green": not ripe)
  bool opposes(const std::string& word, const std::string& quality) const {
    for (auto s : wn.senses(word, WordNet::Pos::adjective))
      for (auto a : wn.synset(s).antonyms)
        for (const auto& w : wn.synset(a).words)
          if (w == quality) return true;
    return false;
  }
  // the concepts a word is the opposite of: "green" -> {"ripe"}
  std::vector<std::string> opposites(const std::string& word) const {
    std::vector<std::string> out;
    for (auto s : wn.senses(word, WordNet::Pos::adjective))
      for (auto a : wn.synset(s).antonyms)
        for (const auto& w : wn.synset(a).words)
          if (std::find(out.begin(), out.end(), w) == out.end() && w.find(' ') == std::string::npos) out.push_back(w);
    return out;
  }

  bool is_colour(const std::string& word) const {
    for (auto s : wn.senses(word, WordNet::Pos::adjective)) {
      const auto& g = wn.synset(s).gloss;
      if (g.find("color") != std::string::npos || g.find("colour") != std::string::npos) return true;
    }
    return false;
  }

  std::vector<std::string> content(const std::string& text) const {
    std::vector<std::string> out;
    for (const auto& w : words_of(text))
      if (!function_words().count(w) && !negations().count(w)) out.push_back(singular(wn, w));
    return out;
  }
};

OfflineModel::OfflineModel() : OfflineModel(WordNet::standard(), Embeddings::standard()) {}
OfflineModel::OfflineModel(const WordNet& wordnet, const Embeddings& embeddings)
    : k_(std::make_unique<Knowledge>(wordnet, embeddings)) {}
OfflineModel::~OfflineModel() = default;

Outcome OfflineModel::complete(const Request& request) {
  std::string system, user;
  for (const auto& m : request.messages) (m.role == "system" ? system : user) += m.content + "\n";
  Reply reply;
  reply.model = model();
  const Knowledge& k = *k_;

  // the abstraction query: "The command is "R". [The user has the following preference: "P".] ... could the
  // target object have object type|color "C"?"
  if (const auto q = read_abstraction_question(user)) {
    const std::string& rule = q->rule;
    const std::string& candidate = q->candidate;
    const bool about_type = q->about_type;
    const bool with_preference = q->preference.has_value();
    const std::vector<std::string> palette = split_list(between(system, "Object colors:\n", "\n\n") + "");
    std::vector<std::string> rule_words = k.content(rule);
    std::vector<std::string> nouns;  // the command's object nouns: every content word after the verb
    for (std::size_t i = 1; i < rule_words.size(); ++i)
      if (!k.wn.senses(rule_words[i], WordNet::Pos::noun).empty()) nouns.push_back(rule_words[i]);
    std::vector<std::string> concepts;
    bool against = false;
    if (with_preference) {
      for (const auto& w : words_of(*q->preference)) against |= negations().count(w) > 0;
      for (const auto& w : k.content(*q->preference))
        if (std::find(nouns.begin(), nouns.end(), w) == nouns.end() && std::find(rule_words.begin(), rule_words.end(), w) == rule_words.end())
          concepts.push_back(w);
    }

    bool yes = false;
    std::string why;
    if (about_type) {
      const bool kind = k.kind_of(candidate, nouns);
      double assoc = -1.0;
      std::string best_concept;
      for (const auto& c : concepts) {
        for (const auto& w : words_of(candidate))
          if (double r = k.related(c, w); r > assoc) assoc = r, best_concept = c;
        if (k.kind_named(candidate, c)) assoc = 1.0, best_concept = c;
      }
      const bool associated = assoc > kRelated;
      if (!with_preference) {
        yes = kind;
        why = kind ? "A " + candidate + " is what the command asks for." : "The command does not ask for a " + candidate + ".";
      } else if (against) {
        yes = kind && !associated;
        why = associated ? "A " + candidate + " is " + best_concept + "-related, which the user avoids."
                         : (kind ? "A " + candidate + " fits the command and the preference does not rule it out."
                                 : "The command does not ask for a " + candidate + ".");
      } else {
        yes = kind || associated;
        why = kind ? "A " + candidate + " is what the command asks for."
                   : associated ? "A " + candidate + " relates to " + best_concept + ", which the user cares about."
                                : "Neither the command nor the preference points to a " + candidate + ".";
      }
    } else {
      const auto cw = words_of(candidate);
      std::vector<std::string> named;  // colours the command itself names
      for (const auto& w : words_of(rule))
        if (k.is_colour(w)) named.push_back(w);
      bool opposed = false;
      std::string opposed_concept;
      for (const auto& c : concepts)
        for (const auto& w : cw)
          if (k.opposes(w, c)) opposed = true, opposed_concept = c;
      if (!named.empty()) {
        yes = std::any_of(cw.begin(), cw.end(), [&](const std::string& w) { return std::count(named.begin(), named.end(), w) > 0; });
        why = "The command names the colour.";
      } else if (!with_preference || against) {
        yes = true;
        why = "The command does not restrict the colour.";
      } else if (opposed) {
        yes = false;
        why = candidate + " means not " + opposed_concept + " for such objects.";
      } else {
        // a quality the user wants: keep the object's natural colours, as WordNet describes the object
        const auto natural = k.natural_colours(nouns, palette);
        bool quality_has_opposite = false;
        for (const auto& c : concepts)
          for (const auto& p : palette) quality_has_opposite |= k.opposes(p, c);
        if (natural.empty() || !quality_has_opposite) {
          yes = true;
          why = "Nothing about the preference rules this colour out.";
        } else {
          yes = std::any_of(cw.begin(), cw.end(), [&](const std::string& w) { return natural.count(w) > 0; });
          why = yes ? candidate + " is a natural colour of the object." : candidate + " is not a natural colour of the object.";
        }
      }
    }
    reply.text = why + "\nFinal answer: " + (yes ? "yes" : "no");
    return Outcome::success(reply);
  }

  // the preference query: shared features, then what each scene has alone
  if (system.find("First scene-") != std::string::npos && system.find("Second scene-") != std::string::npos) {
    const std::string rule = between(user, "The command was \"", "\"");
    const auto first = split_list(between(system, "First scene-\n", "\nSecond scene-"));
    const auto second = split_list(between(system, "Second scene-\n", "\nWhat are"));
    struct Item {
      std::string texture, type, place;
    };
    auto parse = [&](const std::string& phrase) {
      Item it;
      std::string base = phrase;
      if (const auto p = phrase.find(" ("); p != std::string::npos) {
        it.place = between(phrase, "(", ")");
        base = phrase.substr(0, p);
      }
      // the longest tail that WordNet knows as a noun is the type ("drying rack"), the rest the texture
      const auto w = words_of(base);
      std::size_t split = w.size() ? w.size() - 1 : 0;
      for (std::size_t i = 0; i < w.size(); ++i) {
        std::string tail;
        for (std::size_t j = i; j < w.size(); ++j) tail += (j > i ? " " : "") + w[j];
        if (!k.wn.senses(tail, WordNet::Pos::noun).empty()) {
          split = i;
          break;
        }
      }
      for (std::size_t i = 0; i < w.size(); ++i) (i < split ? it.texture : it.type) += (((i < split ? it.texture : it.type).empty()) ? "" : " ") + w[i];
      return it;
    };
    std::vector<Item> a, b;
    for (const auto& p : first) a.push_back(parse(p));
    for (const auto& p : second) b.push_back(parse(p));

    // evidence for each hypothesis, in plain weights; probabilities are a softmax of them
    std::map<std::string, double> evidence;
    auto add = [&](const std::string& h, double w) { evidence[h] = std::max(evidence[h], w); };
    const auto rule_nouns = k.content(rule);
    for (const auto* side : {&a, &b})
      for (const auto& it : *side) {
        const bool in_both = std::any_of(a.begin(), a.end(), [&](const Item& x) { return x.type == it.type && x.texture == it.texture; }) &&
                             std::any_of(b.begin(), b.end(), [&](const Item& x) { return x.type == it.type && x.texture == it.texture; });
        const bool asked_for = k.kind_of(it.type, rule_nouns);
        const std::string many = plural(it.type);
        // a colour that is the opposite of a quality of such things: "green" is "not ripe"
        for (const auto& w : words_of(it.texture))
          for (const auto& quality : k.opposites(w)) {
            const double fit = k.related(quality, words_of(it.type).empty() ? it.type : words_of(it.type).back());
            add("The user prefers " + quality + " " + many + " over " + it.texture + " ones", 1.2 + 2.0 * std::max(0.0, fit) + (asked_for ? 0.5 : 0.0));
          }
        add("The user prefers " + it.texture + " " + many, asked_for ? 0.7 : 0.3);
        if (in_both && !it.place.empty()) add("The user prefers objects in the " + it.place + " of the table", 0.25);
        if (!in_both) add("The user avoids " + it.texture + " " + many, 0.2);
      }
    if (evidence.empty()) add("The user changed behaviour for a reason the scenes do not show", 0.0);

    // softmax with a fixed sharpness; ties stay ties, so several equal explanations share the mass
    constexpr double sharpness = 3.0;
    double total = 0.0;
    std::vector<std::pair<std::string, double>> ranked(evidence.begin(), evidence.end());
    for (auto& [h, w] : ranked) total += (w = std::exp(sharpness * w));
    for (auto& [h, w] : ranked) w /= total;
    std::stable_sort(ranked.begin(), ranked.end(), [](const auto& x, const auto& y) { return x.second > y.second; });
    if (ranked.size() > 5) {
      double rest = 0.0;
      for (std::size_t i = 5; i < ranked.size(); ++i) rest += ranked[i].second;
      ranked.resize(5);
      for (auto& r : ranked) r.second /= (1.0 - rest);
    }
    nlohmann::json list = nlohmann::json::array();
    for (const auto& [h, p] : ranked) list.push_back({h, p});
    reply.text = "Hypotheses from the scene differences, weighted by WordNet and GloVe evidence:\n" + list.dump();
    return Outcome::success(reply);
  }

  reply.text = "The offline model reads only the paper's preference and abstraction prompts; this is neither.";
  return Outcome::success(reply);
}

}  // namespace plga::lm
