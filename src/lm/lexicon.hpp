#pragma once
// What the offline model knows about words, from WordNet and GloVe only: which things are kinds of others,
// the concepts an object's name, hypernyms and definitions carry (its profile), the qualities that have an
// opposite, and how related two words are. Nothing here names the benchmark's objects or preferences.
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "lm/embeddings.hpp"
#include "lm/wordnet.hpp"

namespace plga::lm {

/// Lower-case alphabetic words of a text ("X-colored" gives "x", "colored").
std::vector<std::string> words_of(const std::string& text);
/// The noun a name is a kind of: its last word ("drying rack": rack), or its first before a single letter
/// ("letter A": letter).
std::string head_noun(const std::string& phrase);
/// English function words and the words people use to state a preference: grammar, not domain knowledge.
bool is_function_word(const std::string& word);
/// Words that turn a statement against its concept ("avoid", "never", "not").
bool is_negation(const std::string& word);
/// English plural of a noun phrase's last word.
std::string plural(const std::string& noun);

class Lexicon {
 public:
  /// concept word (stemmed) -> how strongly the thing carries it, in (0, 1]
  using Profile = std::map<std::string, double>;

  Lexicon(const WordNet& wordnet, const Embeddings& embeddings);
  ~Lexicon();

  /// "drying" -> "dry", "tomatoes" -> "tomato", "heating" -> "heat": the WordNet word an inflected form is
  /// built on, or the word itself.
  std::string stem(const std::string& word) const;
  /// Content words of a text, stemmed, without function words and negations.
  std::vector<std::string> content(const std::string& text) const;
  bool is_noun(const std::string& word) const { return !wn_.senses(word, WordNet::Pos::noun).empty(); }
  bool is_adjective(const std::string& word) const { return !wn_.senses(word, WordNet::Pos::adjective).empty(); }
  /// A colour adjective (its definition speaks of colour).
  bool is_colour(const std::string& word) const;

  /// GloVe cosine minus how similar each word is to everything (colours and common words are "hubs"); a
  /// noun neither source knows that ends in "-er" is read as its verb (a drainer drains).
  double related(const std::string& a, const std::string& b) const;

  /// Is the candidate (or its head noun) one of the nouns, a kind of one by its first reading (a round is
  /// not beef), or one by the genus of its two first readings' definitions ("tomato: mildly acid red or
  /// yellow pulpy fruit", but not "stove: a kitchen appliance used for cooking food")?
  bool kind_of(const std::string& candidate, const std::vector<std::string>& nouns) const;
  /// Does the definition of one of the candidate's two commonest senses mention one of the nouns ("bowl:
  /// ... used chiefly for holding food"): what a purpose ("something to put food in") asks for.
  bool serves(const std::string& candidate, const std::vector<std::string>& nouns) const;

  /// The concepts an object type carries: its name's words, the lemmas of its readings (a physical thing,
  /// or a figure for a toy: readings()) and their specific hypernyms, and the content words of their
  /// definitions, weighted by sense rank. A name WordNet does not know borrows what most of its five
  /// nearest GloVe neighbours that it knows share. `context` (the command and the scene's other things)
  /// orders a physical thing's senses: those sharing a kind narrower than "device" or "container" with the
  /// context's things come first (a "plate" beside a bowl is a dish before it is baseball's home plate),
  /// then WordNet's order.
  const Profile& type_profile(const std::string& type, const std::string& context = "") const;
  /// The same for a texture: its adjective senses' lemmas (green: unripe), a material's definition (glass:
  /// brittle, transparent); colours carry only their name.
  const Profile& texture_profile(const std::string& texture) const;
  /// Is the word (a word of) the type's name or a synonym of it ("carpet" for a rug)?
  bool names(const std::string& type, const std::string& word) const;
  /// How strongly a profile carries a concept word, directly or through the concept's synonyms and
  /// definition (hot: heat), in [0, 1].
  double bears(const Profile& profile, const std::string& idea) const;

  /// Is the thing a toy shaped as a figure: a star, a hexagon, "letter A", a round (read as in readings())?
  bool is_shaped_toy(const std::string& type) const;
  /// An adjective with an opposite (sharp: dull, hot: cold): a quality a preference can be about.
  bool is_quality(const std::string& word) const;
  /// Qualities that are the opposite of an adjective sense of the word: "green" -> {"ripe"}.
  std::vector<std::string> opposites(const std::string& word) const;
  /// Does the quality have a colour as its opposite (ripe: green)? Then colours signal it.
  bool signalled_by_colour(const std::string& quality) const;
  /// Colour words named in the definitions of the nouns ("red or yellow pulpy fruit").
  std::set<std::string> natural_colours(const std::vector<std::string>& nouns,
                                        const std::vector<std::string>& palette) const;

 private:
  struct Cache;
  const WordNet& wn_;
  const Embeddings& emb_;
  std::unique_ptr<Cache> cache_;

  double hubness(const std::string& word) const;
  std::string known_form(const std::string& word) const;
  std::vector<std::uint32_t> physical_senses(const std::string& lemma) const;
  const std::vector<std::uint32_t>& readings(const std::string& lemma) const;
  std::vector<std::uint32_t> read(const std::string& lemma) const;
  bool is_figure(std::uint32_t sense) const;
  bool shape_word(const std::string& word) const;
  bool shape_named(const std::string& type) const;
  bool is_dimension(const std::string& noun) const;
  bool reads_as_kind(const std::string& thing, const std::string& noun) const;
  void add_sense(Profile& p, std::uint32_t sense, double weight) const;
  std::set<std::uint32_t> specific_ancestors(std::uint32_t sense) const;
  const std::set<std::uint32_t>& kinds_of(const std::string& word) const;
  const Profile& borrowed_profile(const std::string& word) const;
};

}  // namespace plga::lm
