#include "lm/wordnet.hpp"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <unordered_set>

#include "core/error.hpp"

namespace plga::lm {
namespace {

using Key = std::uint64_t;  // (pos, byte offset in the data file)
Key key_of(WordNet::Pos pos, std::uint32_t offset) { return (Key(pos == WordNet::Pos::adjective) << 32) | offset; }

}  // namespace

std::string normal_lemma(std::string_view word) {
  std::string out;
  for (char c : word) {
    if (c == '(') break;  // adjective markers: "long(a)"
    out += c == '_' ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

WordNet WordNet::load(const std::filesystem::path& dir) {
  WordNet wn;
  std::unordered_map<Key, std::uint32_t> id_of;
  struct Pending {
    std::uint32_t id;
    std::vector<std::pair<char, Key>> links;  // '@' hypernym, '&' similar, '!' antonym, '=' attribute
  };
  std::vector<Pending> pending;

  for (const auto pos : {Pos::noun, Pos::adjective}) {
    const auto file = dir / (pos == Pos::noun ? "data.noun" : "data.adj");
    std::ifstream in(file);
    if (!in) throw UserError("WordNet file '" + file.string() + "' cannot be read (install wordnet-base)");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == ' ') continue;  // licence header
      const std::size_t bar = line.find(" | ");
      std::istringstream fields(line.substr(0, bar));
      std::uint32_t offset = 0;
      std::string lex, type, count_hex;
      fields >> offset >> lex >> type >> count_hex;
      Synset s;
      s.pos = pos;
      int words = 0;
      try {
        words = std::stoi(count_hex, nullptr, 16);
      } catch (const std::exception&) {
        throw UserError("WordNet file '" + file.string() + "' has a malformed line at byte offset " +
                        std::to_string(offset) + " (reinstall wordnet-base)");
      }
      for (int i = 0; i < words; ++i) {
        std::string word, lex_id;
        fields >> word >> lex_id;
        s.words.push_back(normal_lemma(word));
      }
      int pointers = 0;
      fields >> pointers;
      Pending p{static_cast<std::uint32_t>(wn.synsets_.size()), {}};
      for (int i = 0; i < pointers; ++i) {
        std::string symbol, target_pos, source_target;
        std::uint32_t target = 0;
        fields >> symbol >> target >> target_pos >> source_target;
        const Pos tp = target_pos == "n" ? Pos::noun : Pos::adjective;
        const bool known_pos = target_pos == "n" || target_pos == "a" || target_pos == "s";
        if (!known_pos) continue;
        if (symbol == "@" || symbol == "@i") p.links.emplace_back('@', key_of(tp, target));
        else if (symbol == "&") p.links.emplace_back('&', key_of(tp, target));
        else if (symbol == "!") p.links.emplace_back('!', key_of(tp, target));
        else if (symbol == "=") p.links.emplace_back('=', key_of(tp, target));
      }
      if (bar != std::string::npos) s.gloss = line.substr(bar + 3);
      while (!s.gloss.empty() && s.gloss.back() == ' ') s.gloss.pop_back();
      id_of[key_of(pos, offset)] = p.id;
      wn.synsets_.push_back(std::move(s));
      pending.push_back(std::move(p));
    }
  }
  for (const auto& p : pending)
    for (const auto& [symbol, key] : p.links) {
      const auto it = id_of.find(key);
      if (it == id_of.end()) continue;
      Synset& s = wn.synsets_[p.id];
      (symbol == '@' ? s.hypernyms : symbol == '&' ? s.similar : symbol == '!' ? s.antonyms : s.attributes)
          .push_back(it->second);
    }

  // sense order from the index files (most frequent first)
  for (const auto pos : {Pos::noun, Pos::adjective}) {
    const auto file = dir / (pos == Pos::noun ? "index.noun" : "index.adj");
    std::ifstream in(file);
    if (!in) throw UserError("WordNet file '" + file.string() + "' cannot be read (install wordnet-base)");
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == ' ') continue;
      std::istringstream fields(line);
      std::string lemma, p;
      int synsets = 0, pointers = 0;
      fields >> lemma >> p >> synsets >> pointers;
      for (int i = 0; i < pointers; ++i) fields >> p;
      int sense_count = 0, tagged = 0;
      fields >> sense_count >> tagged;
      auto& senses = wn.index_[pos == Pos::adjective][normal_lemma(lemma)];
      for (int i = 0; i < synsets; ++i) {
        std::uint32_t offset = 0;
        fields >> offset;
        const auto it = id_of.find(key_of(pos, offset));
        if (it != id_of.end()) senses.push_back(it->second);
      }
    }
  }
  return wn;
}

const WordNet& WordNet::standard() {
  static const WordNet wn = [] {
    const char* env = std::getenv("PLGA_WORDNET");
    return load(env && *env ? std::filesystem::path(env) : std::filesystem::path("/usr/share/wordnet"));
  }();
  return wn;
}

const std::vector<std::uint32_t>& WordNet::senses(std::string_view lemma, Pos pos) const {
  static const std::vector<std::uint32_t> none;
  const auto& index = index_[pos == Pos::adjective];
  const auto it = index.find(normal_lemma(lemma));
  return it == index.end() ? none : it->second;
}

std::vector<std::uint32_t> WordNet::ancestors(std::uint32_t id) const {
  std::vector<std::uint32_t> out, frontier = {id};
  std::unordered_set<std::uint32_t> seen = {id};
  while (!frontier.empty()) {
    std::vector<std::uint32_t> next;
    for (auto s : frontier)
      for (auto h : synsets_[s].hypernyms)
        if (seen.insert(h).second) {
          out.push_back(h);
          next.push_back(h);
        }
    frontier = std::move(next);
  }
  return out;
}

bool WordNet::is_a(std::string_view word, std::string_view ancestor) const {
  const auto& targets = senses(ancestor, Pos::noun);
  if (targets.empty()) return false;
  for (auto s : senses(word, Pos::noun)) {
    if (std::find(targets.begin(), targets.end(), s) != targets.end()) return true;
    for (auto a : ancestors(s))
      if (std::find(targets.begin(), targets.end(), a) != targets.end()) return true;
  }
  return false;
}

}  // namespace plga::lm
