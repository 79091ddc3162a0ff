#include "lm/offline.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <set>

#include <nlohmann/json.hpp>

#include "lm/lexicon.hpp"
#include "lm/offline_internal.hpp"
#include "lm/prompt_text.hpp"
#include "lm/prompts.hpp"

namespace plga::lm {
namespace internal {

Task task_of(const std::string& command) {
  static const std::set<std::string> path = {"sweep", "push", "wipe", "slide", "brush", "drag", "shove", "scrape"};
  static const std::set<std::string> place = {"put", "place", "set", "lay", "leave", "store", "stow", "rest", "hang"};
  const auto w = words_of(command);
  if (!w.empty() && path.count(w.front())) return Task::path;
  if (!w.empty() && place.count(w.front())) return Task::place;
  return Task::pick;
}

bool contains(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const auto& w : words) out += (out.empty() ? "" : " ") + w;
  return out;
}

}  // namespace internal

namespace {
using namespace internal;

// A concept must tell the two things apart by at least this much profile weight to explain the contrast.
constexpr double kSeparates = 0.3;
// Hypotheses weaker than this share of the best are dropped, and at most this many are listed.
constexpr double kKeepShare = 0.25;
constexpr std::size_t kMaxHypotheses = 4;
// An avoided concept that leaves a "put away" command nowhere to put its thing keeps this share of its evidence.
constexpr double kNowhere = 0.5;
const char* const kIncidental = "The user changed behaviour for a reason the scenes do not show";

// One thing a scene lists: "dark red tomato (near centre)".
struct Thing {
  std::string texture, type, place;
  int scene = 0;
  std::string on;  // the type of what it lies on, when another thing has the same place
  std::string head() const { return head_noun(type); }
  bool same_kind(const Thing& o) const { return texture == o.texture && type == o.type; }
};

// One explanation of the contrast: a concept that one thing carries and the other does not.
struct Hypothesis {
  std::string idea;
  bool avoided = false;  // the user keeps away from what carries it
  Thing example, foil;
  double evidence = 0.0;
};

class Reasoner {
 public:
  explicit Reasoner(const Lexicon& lex) : lex_(lex) {}

  // "dark red drying rack (near centre)": the first word is its colour or material ("dark"/"light" and
  // the next), the rest its type, unless the whole name is a thing WordNet knows
  Thing parse(const std::string& phrase) const {
    Thing t;
    std::string base = phrase;
    if (const auto p = phrase.find(" ("); p != std::string::npos) {
      t.place = between(phrase, "(", ")");
      base = phrase.substr(0, p);
    }
    const auto w = words_of(base);
    std::size_t split = 0;
    if (w.size() >= 2 && !lex_.is_noun(join(w)))
      split = (w.size() >= 3 && (w[0] == "dark" || w[0] == "light" || w[0] == "pale")) ? 2 : 1;
    t.texture = join(std::vector<std::string>(w.begin(), w.begin() + long(split)));
    t.type = join(std::vector<std::string>(w.begin() + long(split), w.end()));
    return t;
  }

  Lexicon::Profile profile(const Thing& t, const std::string& context = "") const {
    Lexicon::Profile p = lex_.type_profile(t.type, context);
    // a colour's other meaning counts where it fits the thing: a green tomato is unripe, a green bin is not
    const auto colour = words_of(t.texture);
    for (const auto& [c, w] : lex_.texture_profile(t.texture))
      if (contains(colour, c) || !lex_.is_colour(colour.empty() ? c : colour.back()) ||
          lex_.related(c, t.head()) > kRelated)
        p[c] = std::max(p[c], 0.8 * w);
    return p;
  }

  // The preference query: which concept separates what the user did in one scene from the other.
  std::vector<std::pair<std::string, double>> explain(const std::string& command_text, std::vector<Thing> a,
                                                      std::vector<Thing> b) const {
    const Command command(lex_, command_text);
    std::string scene = command_text;  // what the things are seen with: it picks their senses
    for (const auto* side : {&a, &b})
      for (const auto& t : *side) scene += " " + t.type;
    lie_on(command, a);
    lie_on(command, b);
    std::vector<Thing> pool = a;
    pool.insert(pool.end(), b.begin(), b.end());

    std::vector<Hypothesis> found;
    const auto pairs = contrasts(command, a, b);
    for (const auto& [x, y] : pairs) consider(command, scene, x, y, found);
    return listed(command, group(command, scene, pool, pairs, found));
  }

 private:
  const Lexicon& lex_;

  // a thing the command asks for lying where another thing lies is on it: "a bowl (near centre)" and "a
  // drying towel (near centre)"
  void lie_on(const Command& command, std::vector<Thing>& scene) const {
    for (auto& t : scene)
      if (command.asks_for(lex_, t.type))
        for (const auto& o : scene)
          if (!o.same_kind(t) && !o.place.empty() && o.place == t.place && !command.asks_for(lex_, o.type))
            t.on = o.type;
  }

  // The pairs whose difference the preference must explain, the first the one the concept holds for. On a
  // path, what lies in one scene's way in place of the other's thing; in a pick or a place, the things of
  // each scene told apart within it (the user took one of them in both scenes, wherever it lay). What the
  // user seeks satisfies the command: when it asks for some of the things, the concept is one of theirs.
  std::vector<std::pair<Thing, Thing>> contrasts(const Command& command, const std::vector<Thing>& a,
                                                 const std::vector<Thing>& b) const {
    std::vector<std::pair<Thing, Thing>> pairs;
    auto absent = [](const std::vector<Thing>& side, const Thing& t) {
      return std::none_of(side.begin(), side.end(), [&](const Thing& o) { return o.same_kind(t); });
    };
    if (command.task == Task::path) {
      // what lies where the other scene has something else: the thing in the way, replaced
      for (bool same_place : {true, false}) {
        for (const auto& x : a)
          for (const auto& y : b)
            if (absent(b, x) && absent(a, y) && (!same_place || (!x.place.empty() && x.place == y.place)))
              pairs.emplace_back(x, y), pairs.emplace_back(y, x);
        if (!pairs.empty()) return pairs;
      }
    }
    // a thing both scenes have where it was, on what it was on, is no difference between them: not what the
    // user took in one scene and passed over in the other (the square things are brought to)
    auto unchanged = [&](const Thing& t) {
      const auto& other = t.scene == 0 ? b : a;
      return std::any_of(other.begin(), other.end(),
                         [&](const Thing& o) { return o.same_kind(t) && o.place == t.place && o.on == t.on; });
    };
    for (const auto* side : {&a, &b}) {
      std::vector<Thing> asked;
      std::vector<Thing> changed;
      for (const auto& t : *side)
        if (!unchanged(t)) changed.push_back(t);
      for (const auto& t : changed)
        if (command.asks_for(lex_, t.type)) asked.push_back(t);
      for (const auto& x : changed)
        for (const auto& y : changed) {
          if (x.same_kind(y) && x.place == y.place) continue;  // two blue bowls are two things
          const bool x_asked = contains_kind(asked, x), y_asked = contains_kind(asked, y);
          // a place task holds what its command names: the contrast is between where it goes
          const bool keep = command.task == Task::place ? !x_asked && !y_asked
                            : asked.size() >= 2         ? x_asked && y_asked
                            : asked.size() == 1         ? x_asked
                                                        : true;
          if (keep) pairs.emplace_back(x, y);
        }
    }
    return pairs;
  }

  // every concept the first thing carries and the second does not, weighed by how well it separates them
  // and how plausible it is as the reason
  void consider(const Command& command, const std::string& scene, const Thing& x, const Thing& y,
                std::vector<Hypothesis>& found) const {
    auto with_place = [&](const Thing& t) {
      Lexicon::Profile p = profile(t, scene);
      // it takes on the qualities of what it lies on (dry on a drying towel), not its kinds: a bowl in a
      // sink is not a fixture
      if (!t.on.empty())
        for (const auto& [c, w] : profile(Thing{"", t.on, "", 0, ""}, scene))
          if (lex_.is_quality(c)) p[c] = std::max(p[c], 0.7 * w);
      return p;
    };
    const auto px = with_place(x), py = with_place(y);
    auto add = [&](const std::string& idea, double separation) {
      // what the command already says is not what the user adds to it
      if (separation < kSeparates || is_function_word(idea) || idea.size() < 3 || contains(command.words, idea)) return;
      Hypothesis h{idea, avoids(command.task, idea), x, y, 0.0};
      h.evidence = separation * plausibility(command, h);
      if (h.evidence > 0) found.push_back(h);
    };
    // what a thing is explains a difference before what it is made of: when the types differ, a concept
    // only the texture carries counts half
    const auto& tx = lex_.type_profile(x.type, scene);
    for (const auto& [c, w] : px) {
      const bool texture_only = !tx.count(c) && (x.on.empty() || !lex_.type_profile(x.on, scene).count(c));
      add(c, (w - lex_.bears(py, c)) * (texture_only && x.type != y.type ? 0.5 : 1.0));
    }
    // a quality whose opposite the other thing's colour is, where the quality fits such things: green
    // means unripe, so the other tomato is ripe
    for (const auto& w : words_of(y.texture))
      for (const auto& q : lex_.opposites(w))
        if (!contains(words_of(x.texture), w) && lex_.related(q, x.head()) > kRelated) add(q, 1.0);
  }

  // One explanation per extension: concepts that hold for the same things are one answer. Its strength is
  // its evidence in the scene it explains worse (below), and it is named by a quality when one is nearly as strong
  // (sharp, not cutlery: the quality is what carries over to things the scenes do not show). A command that asks for
  // something by its use ("something to put food in") asks for a kind of thing: the answer is named by the
  // kind the thing taken is of (a container, not a round thing).
  std::vector<Hypothesis> group(const Command& command, const std::string& scene, const std::vector<Thing>& pool,
                                const std::vector<std::pair<Thing, Thing>>& pairs,
                                const std::vector<Hypothesis>& found) const {
    std::vector<Lexicon::Profile> profiles;
    for (const auto& t : pool) profiles.push_back(profile(t, scene));
    auto id = [](const Thing& t) { return std::to_string(t.scene) + "|" + t.texture + "|" + t.type + "|" + t.place; };
    std::map<std::string, std::set<std::string>> told_from;  // each thing -> the things it was told apart from
    for (const auto& [x, y] : pairs) told_from[id(x)].insert(id(y));
    const std::vector<bool> places = places_to_put_away(command, pool);
    std::map<std::string, std::vector<Hypothesis>> groups;
    for (Hypothesis h : found) {
      std::string key = h.avoided ? "-" : "+";
      for (const auto& p : profiles) key += lex_.bears(p, h.idea) >= kBears ? '1' : '0';
      if (h.avoided && leaves_nowhere(pool, places, key.substr(1))) h.evidence *= kNowhere;
      if (key.find('1') == std::string::npos) key += ":" + h.idea + ":" + h.example.type;
      groups[key].push_back(h);
    }
    // names say what things are for ("drying towel", "sharp block"): a quality in a name comes first
    auto in_name = [&](const Hypothesis& m) {
      return contains(lex_.content(m.example.type), m.idea) ||
             (!m.example.on.empty() && contains(lex_.content(m.example.on), m.idea));
    };
    std::vector<Hypothesis> ranked;
    // per explanation of things told apart within each scene: its weaker scene's evidence and the two
    // scenes' mean (none for a pair across the scenes, whose evidence stands)
    std::vector<std::optional<std::pair<double, double>>> within;
    for (auto& [key, members] : groups) {
      std::stable_sort(members.begin(), members.end(),
                       [](const auto& l, const auto& r) { return l.evidence > r.evidence; });
      // within a scene, a reason for taking one thing holds against each other thing it was told apart
      // from: a concept the plate shares with the bowl does not say why the bowl was taken
      std::map<std::string, std::pair<int, std::map<std::string, double>>>
          against;  // example -> scene, foil -> evidence
      for (const auto& m : members) {
        auto& [scene_of, foils] = against[id(m.example)];
        scene_of = m.example.scene;
        foils[id(m.foil)] = std::max(foils[id(m.foil)], m.evidence);
      }
      double per_scene[2] = {0.0, 0.0};
      for (const auto& [example, evidence] : against) {
        const auto& [scene_of, foils] = evidence;
        double weakest = 1e9;  // a foil the concept does not separate it from counts 0
        for (const auto& y : told_from[example]) weakest = std::min(weakest, foils.count(y) ? foils.at(y) : 0.0);
        per_scene[scene_of] = std::max(per_scene[scene_of], weakest);
      }
      Hypothesis named = members.front();
      const double strongest = named.evidence;
      if (!command.purpose.empty())
        for (const auto& m : members)
          if (lex_.is_noun(m.idea) && !lex_.is_adjective(m.idea) && !lex_.names(m.example.type, m.idea) &&
              lex_.kind_of(m.example.type, {m.idea}) && m.evidence >= 0.5 * strongest) {
            named = m;
            break;
          }
      for (int pass = 0; pass < 2 && named.idea == members.front().idea; ++pass)
        for (const auto& m : members)
          if (lex_.is_quality(m.idea) && !lex_.is_colour(m.idea) &&
              (pass == 0 ? in_name(m) && m.evidence >= 0.5 * strongest : m.evidence >= 0.8 * strongest)) {
            named = m;
            break;
          }
      // the alternative named is the one most like what the user took: a bowl over a plate, not over a star
      double nearest = -1e9;
      for (const auto& m : members)
        if (m.idea == named.idea && id(m.example) == id(named.example))
          if (const double r = lex_.related(m.foil.head(), m.example.head()); r > nearest)
            nearest = r, named.foil = m.foil;
      // on a path the pair spans both scenes: its evidence is already the contrast's
      const bool across = members.front().example.scene != members.front().foil.scene;
      named.evidence = strongest;
      within.push_back(
          across ? std::nullopt
                 : std::optional(std::pair{std::min(per_scene[0], per_scene[1]), 0.5 * (per_scene[0] + per_scene[1])}));
      ranked.push_back(named);
    }
    // The preference is one rule the user followed in both scenes: an explanation is as strong as it is in
    // the scene it explains worse (the book's "published" says nothing of why the coaster was taken over the
    // phone). Only when no explanation holds in both scenes do the partial ones stand, by their mean.
    const bool complete = std::any_of(within.begin(), within.end(), [](const auto& w) { return w && w->first > 0; });
    for (std::size_t i = 0; i < ranked.size(); ++i)
      if (within[i]) ranked[i].evidence = complete ? within[i]->first : within[i]->second;
    ranked.erase(std::remove_if(ranked.begin(), ranked.end(), [](const Hypothesis& h) { return !(h.evidence > 0); }),
                 ranked.end());
    std::stable_sort(ranked.begin(), ranked.end(),
                     [](const auto& l, const auto& r) { return l.evidence > r.evidence; });
    return ranked;
  }

  // the strongest explanations in plain English, with probabilities in proportion to their evidence
  std::vector<std::pair<std::string, double>> listed(const Command& command,
                                                     const std::vector<Hypothesis>& ranked) const {
    std::vector<std::pair<std::string, double>> out;
    std::set<std::string> said;
    double total = 0.0;
    for (const auto& h : ranked) {
      if (out.size() == kMaxHypotheses || h.evidence < kKeepShare * ranked.front().evidence) break;
      const std::string text = sentence(command, h);
      if (!said.insert(text).second) continue;
      out.emplace_back(text, h.evidence);
      total += h.evidence;
    }
    for (auto& [text, p] : out) p = std::round(100.0 * p / total) / 100.0;
    return out;
  }

  // A command that puts its thing away puts it into something that holds it: per thing of the pool, is it
  // such a place (none are unless the command puts its thing away)?
  std::vector<bool> places_to_put_away(const Command& command, const std::vector<Thing>& pool) const {
    std::vector<bool> out(pool.size(), false);
    if (command.task == Task::place && command.stores)
      for (std::size_t i = 0; i < pool.size(); ++i)
        out[i] = !command.asks_for(lex_, pool[i].type) && command.may_take(lex_, pool[i].type);
    return out;
  }

  // A concept held by every place of a scene to put the thing away would leave the user nowhere to put it
  // there, so it is a less likely thing to avoid (less, not impossible: people "put away" food on a plate
  // too). `extension` marks, per thing of the pool, whether it carries the concept.
  static bool leaves_nowhere(const std::vector<Thing>& pool, const std::vector<bool>& places,
                             const std::string& extension) {
    for (int scene_of : {0, 1}) {
      bool any = false, all = true;
      for (std::size_t i = 0; i < pool.size(); ++i)
        if (pool[i].scene == scene_of && places[i]) any = true, all = all && extension[i] == '1';
      if (any && all) return true;
    }
    return false;
  }

  static bool contains_kind(const std::vector<Thing>& v, const Thing& t) {
    return std::any_of(v.begin(), v.end(), [&](const Thing& o) { return o.same_kind(t); });
  }

  // which side of a contrast the preference is about: picking seeks what carries the concept, a path keeps
  // away from it, and a place avoids the odd one out (the command allows every surface) unless the concept
  // is what things are put on: a kind of surface is sought
  bool avoids(Task task, const std::string& idea) const {
    if (task == Task::place) return !lex_.kind_of(idea, {"surface"});
    return task != Task::pick;
  }

  // how plausible the concept is as the reason: what it has to do with the command and the thing it
  // describes; a bare name, a colour or a toy's shape says which thing, not why
  double plausibility(const Command& command, const Hypothesis& h) const {
    const bool own_name = lex_.names(h.example.type, h.idea);
    double about = 0.0;  // a preference is about what the command asks for, then about the thing
    for (const auto& w : command.nouns) about = std::max(about, lex_.related(h.idea, w));
    if (!own_name) about = std::max(about, 0.5 * lex_.related(h.idea, h.example.head()));
    const bool quality = !lex_.opposites(h.idea).empty();  // an opposite one can name: a quality
    double p = 0.5 + std::max(0.0, about) + (quality ? 0.25 : 0.0);
    if (own_name || lex_.is_colour(h.idea) || lex_.is_shaped_toy(h.example.type)) p *= 0.5;
    if (command.task == Task::place) {
      // the surface the user avoids, or seeks, is the one least like what the command puts down (a mug is
      // not put on a cup)
      double like = 0.0;
      for (const auto& w : command.nouns) like = std::max(like, lex_.related(h.example.head(), w));
      p *= 1.0 - std::clamp(like, 0.0, 0.9);
    }
    return p;
  }

  std::string phrase(const Command& command, const std::string& idea, const Thing& example) const {
    const bool asked = command.asks_for(lex_, example.type);
    if (lex_.is_noun(idea) && !lex_.is_adjective(idea)) return plural(idea);
    if (idea == example.texture || contains(words_of(example.texture), idea)) return idea + " " + plural(example.type);
    return idea + " " + (asked ? plural(example.head()) : std::string("things"));
  }

  std::string sentence(const Command& command, const Hypothesis& h) const {
    std::string what = phrase(command, h.idea, h.example);
    std::string other = h.foil.type == h.example.type ? h.foil.texture + " ones" : plural(h.foil.type);
    if (!h.example.on.empty() && h.example.on != h.foil.on && !h.foil.on.empty()) {
      // the contrast is where the things lie: say so ("dry bowls, from the drying towel, over wet ones
      // from the sink")
      const auto opposite = lex_.opposites(h.idea);
      what += ", from the " + h.example.on + ",";
      other = (opposite.empty() ? std::string("the") : opposite.front()) + " ones from the " + h.foil.on;
    }
    const std::string held = command.nouns.empty() ? "it" : "the " + command.nouns.back();
    switch (command.task) {
      case Task::pick: return h.avoided ? "The user avoids " + what : "The user prefers " + what + " over " + other;
      case Task::place:
        return h.avoided ? "The user never puts " + held + " on " + what
                         : "The user puts " + held + " only on " + what + ", not on " + other;
      case Task::path:
        return h.avoided ? "The user avoids sweeping across " + what : "The user prefers sweeping across " + what;
    }
    return what;
  }
};

}  // namespace

struct OfflineModel::Knowledge {
  Lexicon lexicon;
  Reasoner reasoner;
  Knowledge(const WordNet& w, const Embeddings& e) : lexicon(w, e), reasoner(lexicon) {}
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
  const Reasoner& r = k_->reasoner;

  if (const auto q = read_abstraction_question(user)) {
    std::vector<std::string> palette;
    for (const auto& c : split_list(between(system, "Object colors:\n", "\n\n"))) palette.push_back(c);
    bool yes = false;
    std::string why;
    if (q->preference) {
      std::tie(yes, why) =
          internal::relevant(k_->lexicon, q->rule, *q->preference, q->about_type, q->candidate, palette);
    } else {
      const Lexicon& lex = k_->lexicon;
      const Command command(lex, q->rule);
      if (q->about_type) {
        yes = command.asks_for(lex, q->candidate);
        why = yes ? "A " + q->candidate + " is what the command asks for."
                  : "The command does not ask for a " + q->candidate + ".";
        if (!yes && command.stores && command.may_take(lex, q->candidate))
          yes = true, why = "A " + q->candidate + " holds things, so the command may put its thing away in it.";
      } else {
        std::vector<std::string> named;  // colours the command itself names
        for (const auto& w : words_of(q->rule))
          if (lex.is_colour(w) || contains(palette, w)) named.push_back(w);
        const auto cw = words_of(q->candidate);
        yes = named.empty() ||
              std::any_of(cw.begin(), cw.end(), [&](const std::string& w) { return contains(named, w); });
        why = named.empty() ? "The command does not restrict the colour." : "The command names the colour.";
      }
    }
    reply.text = why + "\nFinal answer: " + (yes ? "yes" : "no");
    return Outcome::success(reply);
  }

  if (const auto scenes = read_scenes(system + "\n" + user)) {
    std::vector<Thing> a, b;
    // each scene holds what both have and what it has alone
    for (const auto* list : {&scenes->shared, &scenes->first})
      for (const auto& p : split_list(*list)) a.push_back(r.parse(p));
    for (const auto* list : {&scenes->shared, &scenes->second})
      for (const auto& p : split_list(*list)) b.push_back(r.parse(p));
    const std::string& rule = scenes->command;
    for (auto& t : b) t.scene = 1;
    auto ranked = r.explain(rule, a, b);
    if (ranked.empty()) ranked.emplace_back(kIncidental, 1.0);
    nlohmann::json list = nlohmann::json::array();
    for (const auto& [h, p] : ranked) list.push_back({h, p});
    reply.text =
        "Hypotheses from what tells the two scenes apart, weighted by how well each separates them:\n" + list.dump();
    return Outcome::success(reply);
  }

  reply.text = "The offline model reads only the paper's preference and abstraction prompts; this is neither.";
  return Outcome::success(reply);
}

}  // namespace plga::lm
