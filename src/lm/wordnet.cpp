#include "lm/wordnet.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstdlib>
#include <optional>
#include <unordered_set>

#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/io.hpp"

namespace plga::lm {
namespace {

using Key = std::uint64_t;  // (pos, byte offset in the data file)
Key key_of(WordNet::Pos pos, std::uint32_t offset) { return (Key(pos == WordNet::Pos::adjective) << 32) | offset; }

// the space-separated fields of one line, in order, without copies (istringstream made loading 4x slower)
class Fields {
 public:
  explicit Fields(std::string_view line) : rest_(line) {}
  std::string_view next() {
    const auto start = rest_.find_first_not_of(' ');
    if (start == std::string_view::npos) return rest_ = {}, std::string_view();
    const auto end = std::min(rest_.find(' ', start), rest_.size());
    const std::string_view field = rest_.substr(start, end - start);
    rest_.remove_prefix(end);
    return field;
  }
  /// the next field as a number; nullopt when it is not one
  std::optional<std::uint32_t> number(int base = 10) {
    const std::string_view f = next();
    std::uint32_t v = 0;
    const auto [end, error] = std::from_chars(f.data(), f.data() + f.size(), v, base);
    if (error != std::errc() || end != f.data() + f.size() || f.empty()) return std::nullopt;
    return v;
  }

 private:
  std::string_view rest_;
};

const char* const kReinstall = " (reinstall it: apt-get install --reinstall wordnet-base)";

std::string read_all(const std::filesystem::path& file) {
  if (!path_exists(file, "WordNet file", "a file of wordnet-base in /usr/share/wordnet or $PLGA_WORDNET"))
    throw UserError("WordNet file '" + file.string() + "' is missing (install wordnet-base, or set PLGA_WORDNET)");
  return read_text_file(file, "WordNet file", std::uintmax_t(64) << 20);
}

// calls `line(text, byte offset)` for every line of the file that is not the licence header
template <class F>
void for_each_line(const std::filesystem::path& file, const std::string& text, F line) {
  if (!text.empty() && text.back() != '\n')
    throw UserError("WordNet file '" + file.string() + "' does not end with a complete line: it is cut short" +
                    kReinstall);
  std::size_t at = 0;
  while (at < text.size()) {
    const std::size_t end = std::min(text.find('\n', at), text.size());
    const std::string_view l(text.data() + at, end - at);
    if (!l.empty() && l[0] != ' ') line(l, at);
    at = end + 1;
  }
}

[[noreturn]] void malformed(const std::filesystem::path& file, std::string_view line, const std::string& why) {
  throw UserError("WordNet file '" + file.string() + "' is damaged: " + why + " in line '" +
                  std::string(line.substr(0, 40)) + "'" + kReinstall);
}

}  // namespace

std::string normal_lemma(std::string_view word) {
  std::string out;
  for (char c : word) {
    if (c == '(') break;  // adjective markers: "long(a)"
    out += c == '_' ? ' ' : static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  }
  return out;
}

// Every data and index file read and verified line by line (offsets, links, index entries); one pass per
// file in a fixed order, so a damaged copy is refused naming its file and line.
WordNet WordNet::load(const std::filesystem::path& dir) {
  WordNet wn;
  std::unordered_map<Key, std::uint32_t> id_of;
  struct Pending {
    std::uint32_t id;
    std::vector<std::pair<char, Key>> links;  // '@' hypernym, '&' similar, '!' antonym, '=' attribute
    std::string_view line;                    // for the message when a link leads nowhere
  };
  const auto data_file = [&](Pos pos) { return dir / (pos == Pos::noun ? "data.noun" : "data.adj"); };
  std::string texts[2];
  std::string all_bytes;  // the five files, for the checksum
  std::vector<Pending> pending;

  for (const auto pos : {Pos::noun, Pos::adjective}) {
    const auto file = data_file(pos);
    std::string& text = texts[pos == Pos::adjective];
    text = read_all(file);
    all_bytes += text;
    for_each_line(file, text, [&](std::string_view line, std::size_t at) {
      const std::size_t bar = line.find(" | ");
      Fields fields(line.substr(0, bar));
      const auto offset = fields.number();
      fields.next();  // lexicographer file
      fields.next();  // synset type
      const auto words = fields.number(16);
      if (!offset || !words) malformed(file, line, "no synset offset and word count");
      // a data file's lines start with their own byte offset: an edited, cut or foreign line shows
      if (*offset != at)
        malformed(file, line,
                  "the offset " + std::to_string(*offset) + " is not the line's position " + std::to_string(at));
      Synset s;
      s.pos = pos;
      for (std::uint32_t i = 0; i < *words; ++i) {
        s.words.push_back(normal_lemma(fields.next()));
        fields.next();  // lex id
      }
      const auto pointers = fields.number();
      if (!pointers) malformed(file, line, "no pointer count");
      Pending p{static_cast<std::uint32_t>(wn.synsets_.size()), {}, line};
      for (std::uint32_t i = 0; i < *pointers; ++i) {
        const std::string_view symbol = fields.next();
        const auto target = fields.number();
        const std::string_view target_pos = fields.next();
        if (symbol.empty() || !target || fields.next().empty()) malformed(file, line, "a pointer is cut short");
        if (target_pos != "n" && target_pos != "a" && target_pos != "s") continue;
        const Pos tp = target_pos == "n" ? Pos::noun : Pos::adjective;
        if (symbol == "@" || symbol == "@i")
          p.links.emplace_back('@', key_of(tp, *target));
        else if (symbol == "&")
          p.links.emplace_back('&', key_of(tp, *target));
        else if (symbol == "!")
          p.links.emplace_back('!', key_of(tp, *target));
        else if (symbol == "=")
          p.links.emplace_back('=', key_of(tp, *target));
      }
      if (bar != std::string_view::npos) s.gloss = std::string(line.substr(bar + 3));
      while (!s.gloss.empty() && s.gloss.back() == ' ') s.gloss.pop_back();
      id_of[key_of(pos, *offset)] = p.id;
      wn.synsets_.push_back(std::move(s));
      pending.push_back(std::move(p));
    });
  }
  for (const auto& p : pending)
    for (const auto& [symbol, key] : p.links) {
      const auto it = id_of.find(key);
      // every link of WordNet leads to a synset: one that leads nowhere means lines are missing
      if (it == id_of.end())
        malformed(data_file(wn.synsets_[p.id].pos), p.line, "a link leads to a synset the files do not hold");
      Synset& s = wn.synsets_[p.id];
      (symbol == '@'   ? s.hypernyms
       : symbol == '&' ? s.similar
       : symbol == '!' ? s.antonyms
                       : s.attributes)
          .push_back(it->second);
    }

  // sense order from the index files (most frequent first)
  for (const auto pos : {Pos::noun, Pos::adjective}) {
    const auto file = dir / (pos == Pos::noun ? "index.noun" : "index.adj");
    const std::string text = read_all(file);
    all_bytes += text;
    for_each_line(file, text, [&](std::string_view line, std::size_t) {
      Fields fields(line);
      const std::string lemma = normal_lemma(fields.next());
      fields.next();  // part of speech
      const std::uint32_t synsets = fields.number().value_or(0);
      const std::uint32_t pointers = fields.number().value_or(0);
      for (std::uint32_t i = 0; i < pointers; ++i) fields.next();
      fields.next();  // sense count
      const auto tagged = fields.number();
      if (!tagged || *tagged > synsets)
        malformed(file, line, "the tagged sense count is missing or exceeds the senses");
      if (*tagged > 0) wn.tagged_[pos == Pos::adjective][lemma] = *tagged;
      auto& senses = wn.index_[pos == Pos::adjective][lemma];
      for (std::uint32_t i = 0; i < synsets; ++i) {
        const auto offset = fields.number();
        if (!offset) malformed(file, line, "a sense offset is missing");
        const auto it = id_of.find(key_of(pos, *offset));
        if (it == id_of.end()) malformed(file, line, "a sense is not in the data file");
        senses.push_back(it->second);
      }
    });
  }
  // verbs: only which lemmas are verbs ("a drainer drains"), from their index
  {
    const auto file = dir / "index.verb";
    const std::string text = read_all(file);
    all_bytes += text;
    for_each_line(file, text, [&](std::string_view line, std::size_t) {
      Fields fields(line);
      const std::string lemma = normal_lemma(fields.next());
      if (lemma.empty() || fields.next() != "v")
        malformed(file, line, "a verb's lemma and part of speech 'v' are missing");
      wn.verbs_.insert(lemma);
    });
  }
  // and every word of every synset is in the index: an index file cut at a line boundary shows here
  for (std::uint32_t id = 0; id < wn.synsets_.size(); ++id) {
    const Synset& s = wn.synsets_[id];
    for (const auto& word : s.words) {
      const auto& index = wn.index_[s.pos == Pos::adjective];
      const auto it = index.find(word);
      if (it == index.end() || std::find(it->second.begin(), it->second.end(), id) == it->second.end())
        throw UserError("WordNet file '" + (dir / (s.pos == Pos::noun ? "index.noun" : "index.adj")).string() +
                        "' is damaged: it does not list '" + word + "'" + kReinstall);
    }
  }
  wn.sha256_ = sha256_hex(all_bytes);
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

std::size_t WordNet::tagged(std::string_view lemma, Pos pos) const {
  const auto& counts = tagged_[pos == Pos::adjective];
  const auto it = counts.find(normal_lemma(lemma));
  return it == counts.end() ? 0 : it->second;
}

bool WordNet::is_verb(std::string_view lemma) const { return verbs_.count(normal_lemma(lemma)) > 0; }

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
