#include "lm/lexicon.hpp"

#include <algorithm>
#include <cctype>
#include <unordered_map>

namespace plga::lm {
namespace {

const std::set<std::string>& function_words() {
  static const std::set<std::string> words = {
      "a", "an", "the", "me", "my", "i", "to", "in", "into", "on", "onto", "of", "and", "or", "with", "for", "from",
      "some", "something", "any", "anything", "it", "its", "that", "this", "these", "those", "is", "are", "be", "down",
      "up", "away", "over", "off", "out", "user", "users", "person", "they", "them", "their", "prefers", "prefer",
      "preference", "likes", "like", "wants", "want", "only", "always", "ones", "one", "objects", "object", "things",
      "thing", "than", "more", "most", "less", "very", "both", "all", "each", "by", "at", "as", "who", "which", "when",
      "where", "while", "because", "so", "just", "also", "rather", "such", "other", "others", "can", "could", "would",
      "will", "should", "may", "might", "has", "have", "had", "was", "were", "been", "being", "does", "do", "did",
      "what", "whatever", "across", "near", "past", "around", "through", "along", "against", "onto", "upon", "there",
      "here", "please", "keep", "keeps", "use", "used", "using",
      // the words WordNet's definitions are written with
      "made", "having", "consisting", "usually", "especially", "often", "typically", "etc", "part", "piece"};
  return words;
}

const std::set<std::string>& negations() {
  static const std::set<std::string> words = {"avoid", "avoids",  "avoiding", "not",      "never",
                                              "no",    "non",     "dislike",  "dislikes", "hate",
                                              "hates", "without", "except",   "nothing",  "nor"};
  return words;
}

// gloss text before its quoted examples
std::string definition(const std::string& gloss) {
  const auto q = gloss.find('"');
  return q == std::string::npos ? gloss : gloss.substr(0, q);
}

// weights: a sense's own lemmas, its specific hypernyms, the words of its definition
constexpr double kLemma = 1.0, kHypernym = 0.9, kGloss = 0.6;
// hypernyms with fewer ancestors are too general to be a preference ("artifact", "instrumentality")
constexpr std::size_t kMinAncestors = 6;
// a kind shared with the context picks a sense only when it is narrower than what half a tabletop shares
// ("device", "container", "substance" have 6 ancestors; "vessel" and "tableware" 7, "dish" 11)
constexpr std::size_t kFitAncestors = 7;
constexpr std::uint32_t kNone = ~std::uint32_t(0);
// how far down the GloVe frequency list neighbours and qualities are looked for
constexpr std::size_t kVocabulary = 30000;

}  // namespace

// The genus of a definition: its words before what qualifies it ("mildly acid red or yellow pulpy fruit"
// | "eaten as a vegetable"; "a kitchen appliance" | "used for cooking food"): what the thing is a kind of.
std::vector<std::string> genus_of(const std::string& gloss) {
  static const std::set<std::string> qualifiers = {
      "that", "which", "who", "whose", "used",  "for",  "with",    "consisting", "having",     "made",     "eaten",
      "in",   "on",    "to",  "from",  "where", "when", "usually", "especially", "containing", "designed", "intended"};
  std::vector<std::string> out;
  for (const auto& w : words_of(definition(gloss).substr(0, definition(gloss).find(';')))) {
    if (qualifiers.count(w)) break;
    out.push_back(w);
  }
  return out;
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

std::string head_noun(const std::string& phrase) {
  const auto w = words_of(phrase);
  if (w.empty()) return phrase;
  return w.back().size() > 1 || w.size() == 1 ? w.back() : w.front();  // "letter A" is a letter
}

bool is_function_word(const std::string& word) { return function_words().count(word) > 0; }
bool is_negation(const std::string& word) { return negations().count(word) > 0; }

std::string plural(const std::string& noun) {
  auto ends = [&](const std::string& t) {
    return noun.size() >= t.size() && noun.compare(noun.size() - t.size(), t.size(), t) == 0;
  };
  const bool consonant_before =
      noun.size() >= 2 && std::string("aeiou").find(noun[noun.size() - 2]) == std::string::npos;
  if (ends("s") || ends("x") || ends("z") || ends("ch") || ends("sh")) return noun + "es";
  if (ends("fe")) return noun.substr(0, noun.size() - 2) + "ves";
  if (ends("y") && consonant_before) return noun.substr(0, noun.size() - 1) + "ies";
  if (ends("o") && consonant_before && noun.size() > 3) return noun + "es";
  return noun + "s";
}

struct Lexicon::Cache {
  std::map<std::string, double> hub;
  std::map<std::string, Profile> types, textures;
  std::map<std::string, std::string> stems;
  std::map<std::string, Profile> lent;                         // what an unknown word's GloVe neighbours share
  std::map<std::string, std::set<std::uint32_t>> kinds;        // a word's specific kinds, for picking senses
  std::map<std::string, std::vector<std::uint32_t>> readings;  // what a name is read as
  std::vector<std::string> background;
  std::vector<std::uint32_t> inanimate, not_things, figures;
  std::uint32_t property = kNone;  // WordNet's "property": shape, temperature, size are kinds of it
};

Lexicon::Lexicon(const WordNet& wordnet, const Embeddings& embeddings)
    : wn_(wordnet), emb_(embeddings), cache_(std::make_unique<Cache>()) {
  // frequent generic words: what "related to everything" means
  for (const char* w :
       {"time",      "year",    "people",      "way",       "day",        "man",    "thing",     "woman",
        "life",      "child",   "world",       "school",    "state",      "family", "student",   "group",
        "country",   "problem", "hand",        "part",      "place",      "case",   "week",      "company",
        "system",    "program", "question",    "work",      "government", "number", "night",     "point",
        "home",      "water",   "room",        "mother",    "area",       "money",  "story",     "fact",
        "month",     "lot",     "right",       "study",     "book",       "eye",    "job",       "word",
        "business",  "issue",   "side",        "kind",      "head",       "house",  "service",   "friend",
        "father",    "power",   "hour",        "game",      "line",       "end",    "member",    "law",
        "car",       "city",    "community",   "name",      "president",  "team",   "minute",    "idea",
        "kid",       "body",    "information", "back",      "parent",     "face",   "others",    "level",
        "office",    "door",    "health",      "person",    "art",        "war",    "history",   "party",
        "result",    "change",  "morning",     "reason",    "research",   "girl",   "guy",       "moment",
        "air",       "teacher", "force",       "education", "good",       "new",    "first",     "last",
        "long",      "great",   "little",      "own",       "other",      "old",    "big",       "high",
        "different", "small",   "large",       "next",      "early",      "young",  "important", "few",
        "public",    "bad",     "same",        "able"})
    if (emb_.vector(w)) cache_->background.push_back(w);
  // what a thing on a table can be: a physical entity, but not a living being, a place, a part of a body or
  // a celestial body
  for (const char* w : {"physical entity"})
    for (auto s : wn_.senses(w, WordNet::Pos::noun)) cache_->inanimate.push_back(s);
  for (const char* w : {"organism", "causal agent", "location", "body part", "geological formation", "celestial body"})
    if (const auto& s = wn_.senses(w, WordNet::Pos::noun); !s.empty()) cache_->not_things.push_back(s.front());
  // what a toy on a table is shaped as: a shape (the kind "plane figure" is of) or a written character
  if (const auto& s = wn_.senses("plane figure", WordNet::Pos::noun); !s.empty())
    for (auto a : wn_.ancestors(s.front()))
      if (wn_.synset(a).words.front() == "shape") cache_->figures.push_back(a);
  if (const auto& s = wn_.senses("written symbol", WordNet::Pos::noun); !s.empty())
    cache_->figures.push_back(s.front());
  // "a basic or essential attribute shared by all members of a class": the sense of "property" that is an attribute
  for (auto s : wn_.senses("property", WordNet::Pos::noun))
    for (auto a : wn_.ancestors(s))
      if (cache_->property == kNone && wn_.synset(a).words.front() == "attribute" && wn_.ancestors(a).size() <= 2)
        cache_->property = s;
}

Lexicon::~Lexicon() = default;

std::string Lexicon::stem(const std::string& word) const {
  if (auto it = cache_->stems.find(word); it != cache_->stems.end()) return it->second;
  auto known = [&](const std::string& w) { return w.size() >= 3 && (is_noun(w) || is_adjective(w)); };
  auto ends = [&](const std::string& t) {
    return word.size() > t.size() + 2 && word.compare(word.size() - t.size(), t.size(), t) == 0;
  };
  std::string out = word;
  bool done = false;
  for (const std::string tail : {"ing", "ed"}) {
    if (done || !ends(tail)) continue;
    const std::string base = word.substr(0, word.size() - tail.size());
    const bool doubled = base.size() >= 2 && base[base.size() - 1] == base[base.size() - 2];
    for (const std::string& b : {base, base + "e", doubled ? base.substr(0, base.size() - 1) : std::string()})
      if (!done && !b.empty() && known(b)) out = b, done = true;
  }
  if (!done && !is_noun(word) && word.size() >= 4)
    for (const std::string tail : {"s", "es"})  // "plates" is a plate before it is a plat
      if (!done && ends(tail) && known(word.substr(0, word.size() - tail.size())))
        out = word.substr(0, word.size() - tail.size()), done = true;
  if (!done && word.size() > 4 && word.compare(word.size() - 3, 3, "ies") == 0 &&
      known(word.substr(0, word.size() - 3) + "y"))
    out = word.substr(0, word.size() - 3) + "y";
  return cache_->stems[word] = out;
}

std::vector<std::string> Lexicon::content(const std::string& text) const {
  std::vector<std::string> out;
  for (const auto& w : words_of(text))
    if (!is_function_word(w) && !is_negation(w)) out.push_back(stem(w));
  return out;
}

bool Lexicon::is_colour(const std::string& word) const {
  const auto& senses = wn_.senses(word, WordNet::Pos::adjective);
  if (senses.empty()) return false;  // its commonest sense speaks of colour
  const auto g = definition(wn_.synset(senses.front()).gloss);
  return g.find("color") != std::string::npos || g.find("colour") != std::string::npos;
}

double Lexicon::hubness(const std::string& w) const {
  if (auto it = cache_->hub.find(w); it != cache_->hub.end()) return it->second;
  double sum = 0.0;
  int n = 0;
  for (const auto& r : cache_->background)
    if (auto s = emb_.similarity(w, r)) sum += *s, ++n;
  return cache_->hub[w] = n ? sum / n : 0.0;
}

// A noun neither source knows that names what does something: a drainer drains, a slicer slices, a
// cutter cuts. It is read as its verb.
std::string Lexicon::known_form(const std::string& word) const {
  if (emb_.vector(word) || is_noun(word) || word.size() < 6 || word.compare(word.size() - 2, 2, "er") != 0) return word;
  const std::string base = word.substr(0, word.size() - 2);
  const bool doubled = base[base.size() - 1] == base[base.size() - 2];
  for (const std::string& b : {base, base + "e", doubled ? base.substr(0, base.size() - 1) : std::string()})
    if (!b.empty() && wn_.is_verb(b) && emb_.vector(b)) return b;
  return word;
}

double Lexicon::related(const std::string& a, const std::string& b) const {
  const std::string x = known_form(a), y = known_form(b);
  const auto s = emb_.similarity(x, y);
  if (!s) return 0.0;
  return *s - 0.5 * (hubness(x) + hubness(y));
}

bool Lexicon::kind_of(const std::string& candidate, const std::vector<std::string>& nouns) const {
  const std::string head = head_noun(candidate);
  // the name as WordNet reads it, else its head noun ("drying rack" is a rack)
  const std::string& read_as = readings(candidate).empty() ? head : candidate;
  for (const auto& n : nouns) {
    if (candidate == n || head == n) return true;
    if (reads_as_kind(read_as, n)) return true;
    const auto& senses = readings(read_as);
    for (std::size_t i = 0; i < senses.size() && i < 2; ++i) {
      const auto genus = genus_of(wn_.synset(senses[i]).gloss);
      if (std::find(genus.begin(), genus.end(), n) != genus.end()) return true;
    }
  }
  return false;
}

// is the thing's first reading a kind of the noun? ("round" is not beef, nor "letter E" a vitamin)
bool Lexicon::reads_as_kind(const std::string& thing, const std::string& noun) const {
  const auto& targets = wn_.senses(noun, WordNet::Pos::noun);
  const auto& senses = readings(thing);
  if (senses.empty()) return false;
  auto up = wn_.ancestors(senses.front());
  up.push_back(senses.front());
  return std::any_of(up.begin(), up.end(),
                     [&](std::uint32_t a) { return std::find(targets.begin(), targets.end(), a) != targets.end(); });
}

bool Lexicon::serves(const std::string& candidate, const std::vector<std::string>& nouns) const {
  const std::string head = head_noun(candidate);
  const auto& senses = wn_.senses(candidate, WordNet::Pos::noun).empty() ? wn_.senses(head, WordNet::Pos::noun)
                                                                         : wn_.senses(candidate, WordNet::Pos::noun);
  for (std::size_t i = 0; i < senses.size() && i < 2; ++i) {
    const auto gloss = words_of(definition(wn_.synset(senses[i]).gloss));
    for (const auto& n : nouns)
      if (std::find(gloss.begin(), gloss.end(), n) != gloss.end()) return true;
  }
  return false;
}

std::vector<std::uint32_t> Lexicon::physical_senses(const std::string& lemma) const {
  std::vector<std::uint32_t> out;
  for (auto s : wn_.senses(lemma, WordNet::Pos::noun)) {
    const auto up = wn_.ancestors(s);
    auto under = [&](const std::vector<std::uint32_t>& roots) {
      return std::any_of(roots.begin(), roots.end(),
                         [&](std::uint32_t r) { return std::find(up.begin(), up.end(), r) != up.end(); });
    };
    if (under(cache_->inanimate) && !under(cache_->not_things)) out.push_back(s);
  }
  return out;
}

// a toy named by an adjective of shape ("round": having a circular shape) is a thing of that shape
bool Lexicon::shape_word(const std::string& word) const {
  const auto& adj = wn_.senses(word, WordNet::Pos::adjective);
  if (adj.empty() || word.find(' ') != std::string::npos) return false;
  const auto g = words_of(definition(wn_.synset(adj.front()).gloss));
  return std::find(g.begin(), g.end(), "shape") != g.end();
}

// named by a shape adjective and read as nothing else: its profile is the adjective's definition
bool Lexicon::shape_named(const std::string& type) const { return shape_word(type) && readings(type).empty(); }

bool Lexicon::is_shaped_toy(const std::string& type) const {
  if (shape_named(type)) return true;
  const auto& senses = readings(type).empty() ? readings(head_noun(type)) : readings(type);
  return !senses.empty() && is_figure(senses.front());
}

bool Lexicon::is_figure(std::uint32_t sense) const {
  const auto up = wn_.ancestors(sense);
  return std::any_of(cache_->figures.begin(), cache_->figures.end(),
                     [&](std::uint32_t f) { return std::find(up.begin(), up.end(), f) != up.end(); });
}

// A thing on a table is a physical thing, or a toy shaped as a figure: a star beside a ring is a star shape,
// not a celestial body, and "letter A" is the letter. It is read as a figure when its name says so (a noun
// and a single letter, which WordNet does not know as a whole) or when WordNet ranks a figure sense the name
// is first for before every physical one.
const std::vector<std::uint32_t>& Lexicon::readings(const std::string& lemma) const {
  if (auto it = cache_->readings.find(lemma); it != cache_->readings.end()) return it->second;
  return cache_->readings[lemma] = read(lemma);
}

std::vector<std::uint32_t> Lexicon::read(const std::string& lemma) const {
  const auto w = words_of(lemma);
  const bool letter_named = w.size() == 2 && w.back().size() == 1 && wn_.senses(lemma, WordNet::Pos::noun).empty();
  const std::string name = letter_named ? w.front() : normal_lemma(lemma);
  const auto& all = wn_.senses(name, WordNet::Pos::noun);
  std::vector<std::uint32_t> physical = physical_senses(name), figures;
  // a figure the name is the first word for: a saucer is "disk, disc, saucer: something with a round shape",
  // a disc first, so it stays a dish
  for (auto s : all)
    if (is_figure(s) && wn_.synset(s).words.front() == name) figures.push_back(s);
  if (figures.empty() && shape_word(lemma)) return {};
  if (figures.empty()) return physical;
  const auto rank = [&](std::uint32_t s) { return std::find(all.begin(), all.end(), s) - all.begin(); };
  if (!letter_named && !physical.empty() && rank(physical.front()) < rank(figures.front())) return physical;
  figures.insert(figures.end(), physical.begin(), physical.end());
  return figures;
}

void Lexicon::add_sense(Profile& p, std::uint32_t sense, double weight) const {
  auto add = [&](const std::string& word, double w) {
    if (word.size() < 3 || is_function_word(word)) return;
    double& slot = p[stem(word)];
    slot = std::max(slot, w);
  };
  const auto& s = wn_.synset(sense);
  for (const auto& lemma : s.words) {
    add(lemma, weight * kLemma);
    for (const auto& w : words_of(lemma)) add(w, weight * kLemma);
  }
  for (auto a : wn_.ancestors(sense)) {
    if (wn_.ancestors(a).size() < kMinAncestors) continue;
    for (const auto& lemma : wn_.synset(a).words) {
      add(lemma, weight * kHypernym);
      for (const auto& w : words_of(lemma)) add(w, weight * kHypernym);
    }
  }
  // a definition's qualities ("a pointed blade with a sharp edge") define the thing as much as its kind;
  // a word after an article with no noun after it is a noun ("open at the top")
  const auto gloss = words_of(definition(s.gloss));
  for (std::size_t i = 0; i < gloss.size(); ++i) {
    const std::string& w = gloss[i];
    const bool after_article = i > 0 && (gloss[i - 1] == "a" || gloss[i - 1] == "an" || gloss[i - 1] == "the");
    const bool before_noun = i + 1 < gloss.size() && is_noun(gloss[i + 1]);
    if (is_quality(w) && (!after_article || before_noun))
      add(w, weight * kHypernym);
    else if (is_noun(w) || is_adjective(w) || is_noun(stem(w)) || is_adjective(stem(w)))
      add(w, weight * kGloss);
  }
}

std::set<std::uint32_t> Lexicon::specific_ancestors(std::uint32_t sense) const {
  std::set<std::uint32_t> out;
  for (auto a : wn_.ancestors(sense))
    if (wn_.ancestors(a).size() >= kMinAncestors) out.insert(a);
  return out;
}

// the specific kinds of a word's first three readings, once per word: every candidate asked about
// under one preference reads the same context
const std::set<std::uint32_t>& Lexicon::kinds_of(const std::string& word) const {
  if (auto it = cache_->kinds.find(word); it != cache_->kinds.end()) return it->second;
  std::set<std::uint32_t>& kinds = cache_->kinds[word];
  const auto& senses = readings(word);
  for (std::size_t r = 0; r < senses.size() && r < 3; ++r)
    for (auto a : specific_ancestors(senses[r])) kinds.insert(a);
  return kinds;
}

const Lexicon::Profile& Lexicon::type_profile(const std::string& type, const std::string& context) const {
  const std::string key = type + "|" + context;
  if (auto it = cache_->types.find(key); it != cache_->types.end()) return it->second;
  Profile p;
  const auto words = words_of(type);
  for (const auto& w : words) p[stem(w)] = 1.0;  // "drying rack" is about drying
  if (shape_named(type)) {
    for (const auto& x : words_of(definition(wn_.synset(wn_.senses(type, WordNet::Pos::adjective).front()).gloss)))
      if (!is_function_word(x) && x.size() >= 3 && (is_noun(x) || is_adjective(x)))
        p[stem(x)] = std::max(p[stem(x)], kGloss);
    return cache_->types[key] = p;
  }
  std::vector<std::uint32_t> senses = readings(type);
  const std::string head = head_noun(type);
  std::string read_as = type;
  if (senses.empty()) senses = readings(head), read_as = head;
  if (senses.empty()) senses = wn_.senses(type, WordNet::Pos::noun), read_as = type;  // neither a thing nor a figure
  if (senses.empty()) senses = wn_.senses(head, WordNet::Pos::noun), read_as = head;
  // the senses that share a specific kind with the context's things come first, in WordNet's order (a
  // "plate" beside a bowl is a dish, tableware like it, before it is baseball's home plate)
  std::set<std::uint32_t> around;
  for (const auto& w : words_of(context))
    if (w != head && !is_function_word(w)) around.insert(kinds_of(w).begin(), kinds_of(w).end());
  // a sense the tagged corpus never saw in use does not outrank one it saw, whatever the context: a sink
  // beside bowls is still the plumbing fixture, not a sump (a cistern, a vessel like the bowls)
  const auto& all = wn_.senses(read_as, WordNet::Pos::noun);
  const std::size_t seen = wn_.tagged(read_as, WordNet::Pos::noun);
  auto unseen = [&](std::uint32_t sense) {
    const auto at = std::find(all.begin(), all.end(), sense);
    return seen > 0 && at != all.end() && std::size_t(at - all.begin()) >= seen;
  };
  auto fits = [&](std::uint32_t sense) {
    if (unseen(sense)) return false;
    const auto up = specific_ancestors(sense);
    return std::any_of(up.begin(), up.end(), [&](std::uint32_t a) {
      return around.count(a) > 0 && wn_.ancestors(a).size() >= kFitAncestors;
    });
  };
  if (senses.size() > 4) senses.resize(4);
  if (!senses.empty() && !is_figure(senses.front())) std::stable_partition(senses.begin(), senses.end(), fits);
  for (std::size_t r = 0; r < senses.size(); ++r) {
    // WordNet orders senses by how often they are meant: the first dominates
    add_sense(p, senses[r], 1.0 / double((r + 1) * (r + 1)));
  }
  // unknown to WordNet ("iPad"): what its nearest GloVe neighbours that WordNet knows share
  if (senses.empty() && !words.empty())
    for (const auto& [c, x] : borrowed_profile(head)) p[c] = std::max(p[c], x);
  return cache_->types[key] = p;
}

const Lexicon::Profile& Lexicon::borrowed_profile(const std::string& word) const {
  if (auto it = cache_->lent.find(word); it != cache_->lent.end()) return it->second;
  Profile& borrowed = cache_->lent[word];
  const float* v = emb_.vector(word);
  if (!v) return borrowed;
  std::vector<std::pair<double, std::string>> near;
  const auto& vocab = emb_.words();
  for (std::size_t i = 0; i < vocab.size() && i < kVocabulary; ++i) {
    if (vocab[i] == word || vocab[i].size() < 3) continue;
    const float* u = emb_.vector(vocab[i]);
    double dot = 0;
    for (int d = 0; d < emb_.dims(); ++d) dot += double(v[d]) * u[d];
    near.emplace_back(dot, vocab[i]);
  }
  std::stable_sort(near.begin(), near.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
  // what the majority of the five nearest words WordNet knows as things have (an iPad's neighbours are
  // devices of several kinds; one neighbour's other meaning, a blackberry's fruit, is not shared)
  std::vector<Profile> lent;
  for (const auto& [sim, n] : near) {
    if (lent.size() == 5) break;
    const auto ns = physical_senses(n);
    if (ns.empty()) continue;
    Profile q;
    add_sense(q, ns.front(), 1.0);
    lent.push_back(std::move(q));
  }
  auto majority = [](const std::vector<const Profile*>& voters) {
    std::map<std::string, std::pair<int, double>> shared;
    for (const auto* q : voters)
      for (const auto& [c, x] : *q) shared[c].first += 1, shared[c].second += x;
    Profile out;
    for (const auto& [c, n] : shared)
      if (2 * n.first > int(voters.size())) out[c] = n.second / double(voters.size());
    return out;
  };
  std::vector<const Profile*> all;
  for (const auto& q : lent) all.push_back(&q);
  borrowed = majority(all);
  // then what most of the neighbours of that kind share: the other kinds (a blackberry's and an apple's
  // fruit) have no say on what kind of device it is (an iPod and a PC are electronic, an android is not)
  std::vector<const Profile*> alike;
  for (const auto& q : lent)
    if (!borrowed.empty() &&
        std::all_of(borrowed.begin(), borrowed.end(), [&](const auto& c) { return q.count(c.first); }))
      alike.push_back(&q);
  if (alike.size() >= 2 && alike.size() < lent.size())
    for (const auto& [c, x] : majority(alike)) borrowed[c] = std::max(borrowed[c], x);
  return borrowed;
}

const Lexicon::Profile& Lexicon::texture_profile(const std::string& texture) const {
  if (auto it = cache_->textures.find(texture); it != cache_->textures.end()) return it->second;
  Profile p;
  for (const auto& w : words_of(texture)) {
    p[stem(w)] = 1.0;
    if (is_colour(w)) {
      // a colour's other senses that have an opposite (green: unripe, against ripe) carry qualities; its
      // colour definition only names things
      const auto& senses = wn_.senses(w, WordNet::Pos::adjective);
      for (std::size_t r = 0; r < senses.size() && r < 3; ++r)
        if (!wn_.synset(senses[r]).antonyms.empty())
          for (const auto& lemma : wn_.synset(senses[r]).words)
            if (lemma.find(' ') == std::string::npos && lemma != w) p[stem(lemma)] = std::max(p[stem(lemma)], 0.5);
      continue;
    }
    const auto& adj = wn_.senses(w, WordNet::Pos::adjective);
    for (std::size_t r = 0; r < adj.size() && r < 2; ++r)
      for (const auto& x : words_of(definition(wn_.synset(adj[r]).gloss)))
        if (!is_function_word(x) && x.size() >= 3 && is_noun(stem(x)))
          p[stem(x)] = std::max(p[stem(x)], kGloss / double(r + 1));
    const auto senses = physical_senses(w);
    for (std::size_t r = 0; r < senses.size() && r < 2; ++r) add_sense(p, senses[r], 0.8 / double(r + 1));
  }
  return cache_->textures[texture] = p;
}

bool Lexicon::names(const std::string& type, const std::string& word) const {
  for (const auto& w : words_of(type))
    if (stem(w) == word) return true;
  auto synonym = [&](const std::vector<std::uint32_t>& senses) {
    for (std::size_t r = 0; r < senses.size() && r < 2; ++r)
      for (const auto& lemma : wn_.synset(senses[r]).words)
        for (const auto& w : words_of(lemma))
          if (stem(w) == word) return true;
    return false;
  };
  return synonym(physical_senses(type)) || synonym(physical_senses(head_noun(type)));
}

double Lexicon::bears(const Profile& profile, const std::string& idea) const {
  double best = 0.0;
  auto look = [&](const std::string& w, double factor) {
    if (auto it = profile.find(stem(w)); it != profile.end()) best = std::max(best, factor * it->second);
  };
  for (const auto& w : words_of(idea)) {
    if (is_function_word(w)) continue;
    look(w, 1.0);
    // synonyms, and the things an adjective's first sense is defined by ("hot: ... giving off heat")
    const auto& adj = wn_.senses(w, WordNet::Pos::adjective);
    for (std::size_t r = 0; r < adj.size() && r < 2; ++r) {
      for (const auto& lemma : wn_.synset(adj[r]).words)
        if (lemma.find(' ') == std::string::npos && lemma != w) look(lemma, 0.8);
      if (r == 0)
        for (const auto& x : words_of(definition(wn_.synset(adj[r]).gloss)))
          if (!is_function_word(x) && x.size() >= 4 && is_noun(x) && !is_adjective(x) && !is_dimension(x)) look(x, 0.4);
    }
  }
  return best;
}

// A noun whose commonest sense is a property ("shape", "temperature", "size"): the dimension a quality is a
// value of, not the quality. Round is "having a circular shape", but having a shape does not make a thing
// round; a triangle or moisture is not a property, so triangular and dry keep them.
bool Lexicon::is_dimension(const std::string& noun) const {
  const auto& senses = wn_.senses(noun, WordNet::Pos::noun);
  if (senses.empty() || cache_->property == kNone) return false;
  const auto up = wn_.ancestors(senses.front());
  return std::find(up.begin(), up.end(), cache_->property) != up.end();
}

bool Lexicon::is_quality(const std::string& word) const {
  for (auto s : wn_.senses(word, WordNet::Pos::adjective))
    if (!wn_.synset(s).antonyms.empty()) return true;
  return false;
}

std::vector<std::string> Lexicon::opposites(const std::string& word) const {
  std::vector<std::string> out;
  for (auto s : wn_.senses(word, WordNet::Pos::adjective))
    for (auto a : wn_.synset(s).antonyms)
      for (const auto& w : wn_.synset(a).words)
        if (std::find(out.begin(), out.end(), w) == out.end() && w.find(' ') == std::string::npos) out.push_back(w);
  return out;
}

bool Lexicon::signalled_by_colour(const std::string& quality) const {
  for (const auto& o : opposites(quality))
    if (is_colour(o)) return true;
  return false;
}

std::set<std::string> Lexicon::natural_colours(const std::vector<std::string>& nouns,
                                               const std::vector<std::string>& palette) const {
  std::set<std::string> out;
  for (const auto& n : nouns)
    for (auto s : wn_.senses(n, WordNet::Pos::noun))
      for (const auto& w : words_of(definition(wn_.synset(s).gloss)))
        for (const auto& colour : palette)
          if (w == colour) out.insert(colour);
  return out;
}

}  // namespace plga::lm
