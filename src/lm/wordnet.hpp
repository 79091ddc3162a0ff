#pragma once
// WordNet 3.0 (Debian's wordnet-base, /usr/share/wordnet) read from its data and index files: nouns and
// adjectives with their hypernyms, similar-to and antonym links and glosses, and which lemmas are verbs. Knowledge for
// the offline language model; nothing here knows the benchmark's objects.
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <unordered_map>
#include <unordered_set>
#include <vector>

namespace plga::lm {

class WordNet {
 public:
  enum class Pos { noun, adjective };
  struct Synset {
    Pos pos = Pos::noun;
    std::vector<std::string> words;         ///< lemmas, lower case, spaces for underscores
    std::vector<std::uint32_t> hypernyms;   ///< nouns: @ and @i
    std::vector<std::uint32_t> similar;     ///< adjectives: & (and satellites' heads)
    std::vector<std::uint32_t> antonyms;    ///< ! (any source word)
    std::vector<std::uint32_t> attributes;  ///< = : noun <-> adjective ("ripeness" <-> "ripe")
    std::string gloss;
  };

  /// Load from a WordNet dict directory. Verified as it is read: every data line starts with its own byte
  /// offset and every link and index entry leads to a synset, so a file cut short, edited or holding
  /// garbage is a UserError naming it, never a smaller lexicon.
  static WordNet load(const std::filesystem::path& dir);
  /// $PLGA_WORDNET or /usr/share/wordnet, loaded once.
  static const WordNet& standard();

  /// Synsets of a lemma ("drying rack" or "drying_rack"), most frequent sense first; empty if unknown.
  const std::vector<std::uint32_t>& senses(std::string_view lemma, Pos pos) const;
  /// How many of those senses, from the first, the sense-tagged corpus (SemCor) saw in use; 0 if none.
  std::size_t tagged(std::string_view lemma, Pos pos) const;
  const Synset& synset(std::uint32_t id) const { return synsets_[id]; }
  std::size_t size() const { return synsets_.size(); }
  /// A verb lemma ("drain"): only whether it is one, for reading unknown nouns of agents and tools.
  bool is_verb(std::string_view lemma) const;
  /// SHA-256 of the five files read: part of every offline item's configuration.
  const std::string& sha256() const { return sha256_; }

  /// Every hypernym of a synset, transitively, nearest first (the synset itself excluded).
  std::vector<std::uint32_t> ancestors(std::uint32_t id) const;
  /// True if some noun sense of `word` is, or descends from, a noun sense of `ancestor`.
  bool is_a(std::string_view word, std::string_view ancestor) const;

 private:
  std::vector<Synset> synsets_;
  std::unordered_map<std::string, std::vector<std::uint32_t>> index_[2];
  std::unordered_map<std::string, std::uint32_t> tagged_[2];
  std::unordered_set<std::string> verbs_;
  std::string sha256_;
};

/// "Drying_Rack" -> "drying rack": the form lemmas are compared in.
std::string normal_lemma(std::string_view word);

}  // namespace plga::lm
