#include "config/scenario.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>
#include <numbers>
#include <set>
#include <tuple>

#include "config/fields.hpp"

namespace plga {

const char* name_of(PersonalDraw draw) {
  switch (draw) {
    case PersonalDraw::their_choice: return "their-choice";
    case PersonalDraw::not_their_choice: return "not-their-choice";
    case PersonalDraw::none: break;
  }
  return "";
}

const std::vector<std::string>& known_roles() {
  static const std::vector<std::string> roles = {"target", "goal", "other", "distractor", "held", "avoid"};
  return roles;
}

bool RelevantFeatures::matches(const std::string& type, const std::string& texture) const {
  const bool type_ok = std::find(types.begin(), types.end(), type) != types.end();
  const bool texture_ok = all_textures || std::find(textures.begin(), textures.end(), texture) != textures.end();
  return type_ok && texture_ok;
}

std::vector<Feature> drawable(const ObjectRule& rule) {
  if (!rule.pairs.empty()) return rule.pairs;
  std::vector<Feature> out;
  for (const auto& t : rule.types)
    for (const auto& x : rule.textures) out.push_back({t, x});
  return out;
}

std::vector<Eigen::Vector2d> cluster_offsets(int count, double body_radius) {
  if (count <= 1) return {Eigen::Vector2d::Zero()};
  // bodies on a ring, a few millimetres apart
  const double gap = 2.0 * body_radius + 0.004;
  const double ring = gap / (2.0 * std::sin(std::numbers::pi / count));
  std::vector<Eigen::Vector2d> out;
  for (int i = 0; i < count; ++i) {
    const double a = 2.0 * std::numbers::pi * i / count;
    out.emplace_back(ring * std::cos(a), ring * std::sin(a));
  }
  return out;
}

namespace {

std::string fixed(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", v);
  return buf;
}

std::vector<std::string> names_in(const YamlView& v, const Catalog& catalog, bool types) {
  std::vector<std::string> out = v.as_strings();
  if (out.empty()) v.fail("expected at least one name");
  for (const auto& name : out) {
    try {
      types ? catalog.type_index(name) : catalog.texture_index(name);  // the catalog's own message
    } catch (const UserError& e) {
      v.fail(e.what());
    }
  }
  return out;
}

// `all`, the word for every type or texture of the catalog
bool is_all(const YamlView& v) { return v.is_scalar() && v.as_string() == "all"; }

// More layouts than this in one context are refused: a scene is drawn from the list, so it is held whole.
constexpr std::size_t kMaxLayouts = 100000;

// every injective slot assignment the rules allow, in a fixed order (a handful of slots: backtracking),
// stopping after kMaxLayouts + 1
void enumerate_layouts(const std::vector<ObjectRule>& rules, std::size_t i, std::vector<int>& current,
                       std::vector<bool>& used, std::vector<std::vector<int>>& out) {
  if (out.size() > kMaxLayouts) return;
  if (i == rules.size()) {
    out.push_back(current);
    return;
  }
  if (rules[i].free()) {  // placed when the scene is drawn, not on a slot
    current.push_back(0);
    enumerate_layouts(rules, i + 1, current, used, out);
    current.pop_back();
    return;
  }
  if (rules[i].on_previous) {  // shares the slot of the object it stands on
    current.push_back(current.back());
    enumerate_layouts(rules, i + 1, current, used, out);
    current.pop_back();
    return;
  }
  for (int s : rules[i].slots) {
    if (used[s - 1]) continue;
    used[s - 1] = true;
    current.push_back(s);
    enumerate_layouts(rules, i + 1, current, used, out);
    current.pop_back();
    used[s - 1] = false;
  }
}

double body_radius(const ObjectRule& rule, const Catalog& catalog) {
  double r = 0.0;
  for (const auto& t : rule.types) r = std::max(r, 0.5 * catalog.type(t).extent.head<2>().norm());
  return r;
}

// footprint radius of everything a rule may draw: the largest type, on its cluster ring
double max_radius(const ObjectRule& rule) {
  return rule.body_radius + cluster_offsets(rule.count, rule.body_radius).front().norm();
}

// a pool: {types, textures} (every type in every texture) or a list of such groups, so that a pool can
// leave out what makes no sense (a carpet knife); items keep their order, each once
FeatureSet load_pool(const YamlView& v, const Catalog& catalog) {
  FeatureSet out;
  auto add_group = [&](const YamlView& group) {
    const RelevantFeatures r = load_relevant(group, catalog);
    if (is_all(group["textures"])) group["textures"].fail("a pool lists its textures");
    for (const auto& t : r.types)
      for (const auto& x : r.textures)
        if (std::find(out.begin(), out.end(), Feature{t, x}) == out.end()) out.push_back({t, x});
  };
  if (v.is_sequence()) {
    for (const auto& group : v.items()) add_group(group);
    if (out.empty()) v.fail("a pool needs at least one group");
  } else {
    add_group(v);
  }
  return out;
}

// A strict loader: each key of a context read and checked where it appears (the object rules, the shift,
// the placements), so every message names its key; split, the checks would drift from their keys.
ContextSpec load_context(const YamlView& v, const Catalog& catalog, const Scenario& s, const FeatureSet& pool) {
  v.expect_keys({"context", "objects"});
  ContextSpec c;
  c.name = v["context"].as_string();
  c.where = v.where();
  const int n_slots = static_cast<int>(s.settings.workspace.locations.size());
  for (const auto& item : v["objects"].items()) {
    item.expect_keys({"role", "type", "texture", "slots", "count", "on", "area", "between"});
    ObjectRule r;
    r.where = item.where();
    r.role = item["role"].as_choice(known_roles());
    const YamlView type = item["type"];
    const std::string word = type.is_scalar() ? type.as_string() : "";
    if (word == "preferred" || word == "unpreferred")  // earlier files' words, which misnamed an avoided thing
      type.fail("'" + word + "' is now '" + (word == "preferred" ? "their-choice" : "not-their-choice") +
                "' (what the participant's choice singles out in the pool: the thing they want, or for role "
                "'avoid' the thing they avoid)");
    if (word == name_of(PersonalDraw::their_choice) || word == name_of(PersonalDraw::not_their_choice)) {
      if (!s.personal) type.fail("'" + word + "' needs a personalised scenario (personal: true and a pool)");
      if (item.get("texture"))
        item["texture"].fail("a " + word + " object draws its texture from the pool; remove 'texture'");
      r.personal =
          word == name_of(PersonalDraw::their_choice) ? PersonalDraw::their_choice : PersonalDraw::not_their_choice;
      for (const auto& f : pool) {  // for the overlap check; the pairs come with the participant
        if (std::find(r.types.begin(), r.types.end(), f.type) == r.types.end()) r.types.push_back(f.type);
        if (std::find(r.textures.begin(), r.textures.end(), f.texture) == r.textures.end())
          r.textures.push_back(f.texture);
      }
    } else {
      r.types = names_in(type, catalog, true);
      r.textures = names_in(item["texture"], catalog, false);
    }
    if (auto count = item.get("count")) {
      r.count = count->as_int();
      if (r.count < 1 || r.count > 12) count->fail("must be in 1..12");
    }
    r.body_radius = body_radius(r, catalog);
    if (auto on = item.get("on")) {
      if (on->as_string() != "previous") on->fail("expected 'previous' (the object of the rule before this one)");
      if (c.objects.empty()) on->fail("the first object of a context has nothing before it to stand on");
      if (item.get("slots")) item["slots"].fail("an object standing on another takes its slot; remove 'slots'");
      if (r.count > 1 || c.objects.back().count > 1) on->fail("clusters neither stand on nor carry objects");
      if (c.objects.back().free()) on->fail("stand on an object with a slot");
      r.on_previous = true;
      r.slots = c.objects.back().slots;
      c.objects.push_back(std::move(r));
      continue;
    }
    if (item.get("area") || item.get("between")) {
      if (item.get("slots")) item["slots"].fail("an object placed by 'area' or 'between' has no slot; remove 'slots'");
      if (item.get("area") && item.get("between")) item["between"].fail("give 'area' or 'between', not both");
      const Workspace& w = s.settings.workspace;
      auto range = [](const YamlView& field, double lo, double hi, const std::string& what) {
        const std::vector<double> ends = field.as_doubles();
        if (ends.size() != 2) field.fail("expected [min, max] (" + what + ")");
        if (!(ends[0] <= ends[1]) || ends[0] < lo || ends[1] > hi)
          field.fail("expected min <= max within [" + fixed(lo) + ", " + fixed(hi) + "] (" + what + ")");
        return std::pair{ends[0], ends[1]};
      };
      if (auto area = item.get("area")) {
        area->expect_keys({"x", "y"});
        ObjectRule::Area a;
        std::tie(a.x_min, a.x_max) = range((*area)["x"], w.x_min, w.x_max, "m, inside the workspace");
        std::tie(a.y_min, a.y_max) = range((*area)["y"], w.y_min, w.y_max, "m, inside the workspace");
        r.area = a;
      } else {
        const YamlView b = item["between"];
        b.expect_keys({"objects", "along", "across"});
        const YamlView ends = b["objects"];
        const std::vector<double> ab = ends.as_doubles();
        const int here = static_cast<int>(c.objects.size()) + 1;
        if (ab.size() != 2 || ab[0] != std::floor(ab[0]) || ab[1] != std::floor(ab[1]) || ab[0] < 1 || ab[1] < 1 ||
            ab[0] >= here || ab[1] >= here || ab[0] == ab[1])
          ends.fail("expected two different numbers of objects listed before this one (1.." + std::to_string(here - 1) +
                    ")");
        ObjectRule::Between between;
        between.from = static_cast<int>(ab[0]);
        between.to = static_cast<int>(ab[1]);
        std::tie(between.along_min, between.along_max) = range(b["along"], 0.0, 1.0, "a fraction of the way");
        std::tie(between.across_min, between.across_max) = range(b["across"], 0.0, 0.5, "m to either side");
        r.between = between;
      }
      if (r.count > 1) item["count"].fail("a cluster stands on a slot; give it 'slots'");
      c.objects.push_back(std::move(r));
      continue;
    }
    const YamlView slots = item["slots"];
    if (slots.is_scalar() && slots.as_string() == "any") {
      for (int i = 1; i <= n_slots; ++i) r.slots.push_back(i);
    } else {
      if (!slots.is_sequence()) slots.fail("expected a list of slot numbers or 'any'");
      for (const auto& slot : slots.items()) {
        const int k = slot.as_int();
        if (k < 1 || k > n_slots)
          slot.fail("slot " + std::to_string(k) + " does not exist; slots are 1.." + std::to_string(n_slots));
        r.slots.push_back(k);
      }
      if (r.slots.empty()) slots.fail("expected at least one slot");
    }
    c.objects.push_back(std::move(r));
  }
  if (c.objects.empty()) v["objects"].fail("a context needs at least one object");

  // impossible layouts are refused here rather than when a scene is drawn
  std::vector<bool> used(n_slots, false);
  std::vector<int> current;
  enumerate_layouts(c.objects, 0, current, used, c.layouts);
  if (c.layouts.size() > kMaxLayouts)
    v.fail("context '" + c.name + "': the objects' slots allow more than " + std::to_string(kMaxLayouts) +
           " layouts; pin some objects to fewer slots");
  if (c.layouts.empty()) {
    std::string who;
    for (const auto& o : c.objects)
      if (o.slots.size() == 1) who += (who.empty() ? "" : ", ") + o.role + " (" + o.where + ")";
    v.fail("context '" + c.name + "': impossible layout, the objects cannot each get a slot of their own" +
           (who.empty() ? std::string() : "; objects pinned to one slot: " + who));
  }
  const auto& loc = s.settings.workspace.locations;
  // free objects are kept apart when a scene is drawn
  for (std::size_t a = 0; a < c.objects.size(); ++a)
    for (std::size_t b = a + 1; b < c.objects.size(); ++b)
      if (!c.objects[a].free() && !c.objects[b].free())
        for (int sa : c.objects[a].slots)
          if (!(b == a + 1 && c.objects[b].on_previous))  // an object and what it stands on share a slot
            for (int sb : c.objects[b].slots) {
              if (sa == sb) continue;
              const double gap = (loc[sa - 1] - loc[sb - 1]).norm();
              const double need =
                  max_radius(c.objects[a]) + max_radius(c.objects[b]) + 2.0 * std::sqrt(2.0) * s.position_jitter;
              if (gap < need)
                v.fail("context '" + c.name + "': the " + c.objects[a].role + " and the " + c.objects[b].role +
                       " may overlap at slots " + std::to_string(sa) + " and " + std::to_string(sb) + " (" +
                       std::to_string(gap) + " m apart, " + std::to_string(need) + " m needed)");
            }
  return c;
}

// One list of `except`: catalog types (`types`) or textures. A name of the other kind is refused saying
// where it goes (`elsewhere`), before the catalog's own message.
std::vector<std::string> except_names(const YamlView& v, const Catalog& catalog, bool types,
                                      const std::string& elsewhere) {
  for (const auto& name : v.as_strings()) {
    const bool other_kind = types ? !catalog.has_type(name) && catalog.has_texture(name)
                                  : !catalog.has_texture(name) && catalog.has_type(name);
    if (other_kind)
      v.fail("'" + name + "' is " + (types ? "a texture" : "an object type") + ", and this list names " +
             (types ? "object types" : "textures") + "; " + elsewhere);
  }
  return names_in(v, catalog, types);
}

// what `except` leaves out: a name or list (types, left out of `types: all`), or a map {types, textures}
// whose lists are left out of `types: all` and `textures: all`
std::pair<std::vector<std::string>, std::vector<std::string>> load_except(const YamlView& rel, const Catalog& catalog) {
  const auto e = rel.get("except");
  if (!e) return {};
  const bool all_types = is_all(rel["types"]), all_textures = is_all(rel["textures"]);
  if (e->is_scalar() || e->is_sequence()) {
    if (!all_types) e->fail("'except' goes with 'types: all'");
    return {except_names(*e, catalog, true, "leave textures out with 'except: {textures: [...]}'"), {}};
  }
  e->expect_keys({"types", "textures"});
  std::vector<std::string> types, textures;
  if (const auto t = e->get("types")) {
    if (!all_types) t->fail("'except: {types: ...}' goes with 'types: all'");
    types = except_names(*t, catalog, true, "put it under 'except: {textures: [...]}'");
  }
  if (const auto x = e->get("textures")) {
    if (!all_textures) x->fail("'except: {textures: ...}' goes with 'textures: all'");
    textures = except_names(*x, catalog, false, "put it under 'except: {types: [...]}'");
  }
  if (!e->get("types") && !e->get("textures")) e->fail("expected 'types', 'textures' or both");
  return {types, textures};
}

}  // namespace

RelevantFeatures load_relevant(const YamlView& rel, const Catalog& catalog) {
  rel.expect_keys({"types", "textures", "except"});
  const auto [except_types, except_textures] = load_except(rel, catalog);
  auto kept = [](const std::vector<std::string>& all, const std::vector<std::string>& except) {
    std::vector<std::string> out;
    for (const auto& name : all)
      if (std::find(except.begin(), except.end(), name) == except.end()) out.push_back(name);
    return out;
  };
  RelevantFeatures out;
  if (is_all(rel["types"])) {
    out.types = kept(catalog.type_names(), except_types);
    if (out.types.empty()) rel["except"].fail("'except' leaves no object type");
  } else {
    out.types = names_in(rel["types"], catalog, true);
  }
  if (!is_all(rel["textures"])) {
    out.textures = names_in(rel["textures"], catalog, false);
  } else if (except_textures.empty()) {
    out.all_textures = true;
  } else {
    out.textures = kept(catalog.texture_names(), except_textures);  // every texture counts but these
    if (out.textures.empty()) rel["except"].fail("'except' leaves no texture");
  }
  return out;
}

namespace {

// a test distribution that shows nothing training did not is no test of generalisation
bool same_objects(const ContextSpec& a, const ContextSpec& b) {
  if (a.objects.size() != b.objects.size()) return false;
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    const ObjectRule &x = a.objects[i], &y = b.objects[i];
    if (x.role != y.role || x.types != y.types || x.textures != y.textures || x.personal != y.personal ||
        x.slots != y.slots || x.count != y.count || x.on_previous != y.on_previous || x.free() || y.free())
      return false;
  }
  return true;
}

// the fields an experiment may override too: counts, jitter and success (config/fields.hpp), and settings
struct Counts {
  Scenario& s;
};
template <class V>
void visit(Counts& c, V&& v) {
  v("demos_per_context", c.s.demos_per_context, {1, 10000});
  v("test_states", c.s.test_states, {1, 10000});
}

struct Jitter {
  Scenario& s;
};
template <class V>
void visit(Jitter& j, V&& v) {
  v("position", j.s.position_jitter, {0.0, 0.1, "m"});
  v("yaw_deg", Degrees{j.s.yaw_jitter}, {0.0, 180.0, "degrees"});
}

struct Success {
  Scenario& s;
};
template <class V>
void visit(Success& x, V&& v) {
  v("radius", x.s.success_radius, {0.0, 0.5, "m", true});
  v("path_ratio", x.s.path_ratio, {1.0, 10.0});
  v("straight_deviation", x.s.straight_deviation, {0.0, 0.5, "m", true});
}

void apply_tunables(Scenario& s, const YamlView& root) {
  if (auto block = root.get("settings")) apply_settings(s.settings, *block);
  Counts counts{s};
  Jitter jitter{s};
  Success success{s};
  if (auto block = root.get("counts")) load_fields(counts, *block);
  if (auto block = root.get("jitter")) load_fields(jitter, *block);
  if (auto block = root.get("success")) {
    load_fields(success, *block);
    for (const auto& [key, value] : block->entries()) s.success_set[key] = value.where();  // families check them
  }
}

}  // namespace

Scenario Scenario::load(const std::filesystem::path& file, const Catalog& catalog, const YamlView* overrides) {
  const YamlView root = YamlView::load_file(file);
  root.expect_keys({"name", "family", "command", "preference", "shift", "personal", "pool", "test_pool",
                    "swap_textures", "relevant", "language_relevant", "train", "test", "counts", "jitter", "success",
                    "settings"});
  Scenario s;
  s.file = file;
  s.name = root["name"].as_name();
  s.family = root["family"].as_string();  // envs/registry knows the families
  s.family_where = root["family"].where();
  s.command = root["command"].as_string();
  s.preference = root["preference"].as_string();
  if (auto shift = root.get("shift")) s.shift = shift->as_string();
  // before the contexts: their layouts depend on the workspace and the jitter
  apply_tunables(s, root);
  if (overrides) {
    overrides->expect_keys({"counts", "jitter", "success", "settings"});
    apply_tunables(s, *overrides);
  }
  if (auto personal = root.get("personal")) s.personal = personal->as_bool();
  if (s.personal) {
    // the ground truth is each participant's own (assets/participants/)
    if (root.get("relevant"))
      root["relevant"].fail("a personalised scenario takes 'relevant' from each participant; remove it");
    s.pool = load_pool(root["pool"], catalog);
    s.test_pool = root.get("test_pool") ? load_pool(root["test_pool"], catalog) : s.pool;
    if (auto swap = root.get("swap_textures")) s.swap_textures = swap->as_bool();
    s.language_relevant = load_relevant(root["language_relevant"], catalog);
  } else {
    for (const char* key : {"pool", "test_pool", "swap_textures"})
      if (root.get(key))
        root[key].fail(std::string("'") + key + "' belongs to personalised scenarios (personal: true)");
    s.relevant = load_relevant(root["relevant"], catalog);
    if (auto lang = root.get("language_relevant")) {
      s.language_relevant = load_relevant(*lang, catalog);
    } else {
      s.language_relevant.types = s.relevant.types;
      s.language_relevant.all_textures = true;
    }
  }

  std::vector<std::string> seen;
  for (auto* split : {&s.train, &s.test}) {
    const YamlView list = root[split == &s.train ? "train" : "test"];
    for (const auto& item : list.items()) {
      ContextSpec c = load_context(item, catalog, s, split == &s.train ? s.pool : s.test_pool);
      if (std::find(seen.begin(), seen.end(), c.name) != seen.end())
        item["context"].fail("context name '" + c.name + "' is used twice");
      seen.push_back(c.name);
      split->push_back(std::move(c));
    }
    if (split->empty()) list.fail("expected at least one context");
  }
  const bool shown = std::all_of(s.test.begin(), s.test.end(), [&](const ContextSpec& t) {
    return std::any_of(s.train.begin(), s.train.end(), [&](const ContextSpec& c) { return same_objects(t, c); });
  });
  if (shown)
    root["test"].fail(
        "the test distribution equals the training distribution: every test context repeats a "
        "training context; give the test features or places training never showed");
  return s;
}

Scenario Scenario::for_participant(const std::string& who, const ParticipantPreference& theirs) const {
  PLGA_CHECK(personal, "for_participant is for personalised scenarios");
  Scenario s = *this;
  s.participant = who;
  s.preference = theirs.answer;
  s.relevant = theirs.features;
  // the textures training gives only to what they choose, and only to their other things
  std::set<std::string> chosen_only, others_only;
  for (const auto& f : pool) (theirs.choice.matches(f.type, f.texture) ? chosen_only : others_only).insert(f.texture);
  for (const auto& f : pool)
    if (chosen_only.count(f.texture) && others_only.count(f.texture))
      chosen_only.erase(f.texture), others_only.erase(f.texture);
  // keep the items in the other side's textures, when there are any
  auto in_textures = [](std::vector<Feature> items, const std::set<std::string>& textures) {
    std::vector<Feature> kept;
    for (const auto& f : items)
      if (textures.count(f.texture)) kept.push_back(f);
    return kept.empty() ? items : kept;
  };
  for (auto* split : {&s.train, &s.test}) {
    const bool is_test = split == &s.test;
    std::vector<Feature> chosen, others;
    for (const auto& f : is_test ? test_pool : pool)
      (theirs.choice.matches(f.type, f.texture) ? chosen : others).push_back(f);
    if (is_test && swap_textures) {
      chosen = in_textures(chosen, others_only);
      others = in_textures(others, chosen_only);
    }
    for (auto& context : *split)
      for (auto& rule : context.objects) {
        if (rule.personal == PersonalDraw::none) continue;
        rule.pairs = rule.personal == PersonalDraw::their_choice ? chosen : others;
        if (rule.pairs.empty())
          throw UserError(theirs.where + ": participant '" + who +
                          "': " + (rule.personal == PersonalDraw::their_choice ? "nothing" : "everything") +
                          " in the " + (is_test ? "test_pool" : "pool") + " of " + file.string() +
                          " matches their choice (a " + name_of(rule.personal) + " object in context '" + context.name +
                          "', " + rule.where + "); their choice must match some of the pool and not all of it");
      }
  }
  return s;
}

const ContextSpec& Scenario::context(const std::string& wanted) const {
  std::vector<std::string> names;
  for (const auto* split : {&train, &test})
    for (const auto& c : *split) {
      if (c.name == wanted) return c;
      names.push_back(c.name);
    }
  const std::string hint = closest_match(wanted, names);
  throw UserError("scenario '" + file.string() + "' has no context '" + wanted + "'" + did_you_mean(hint) +
                  "; contexts: " + join_allowed(names));
}

nlohmann::json to_json(const Scenario& scenario) {
  // save_fields only reads; the visitors take the scenario by reference because reading a file writes it
  Scenario& s = const_cast<Scenario&>(scenario);
  Counts counts{s};
  Jitter jitter{s};
  Success success{s};
  auto contexts = [](const std::vector<ContextSpec>& list) {
    nlohmann::json out = nlohmann::json::array();
    for (const auto& c : list) {
      nlohmann::json objects = nlohmann::json::array();
      for (const auto& o : c.objects) {
        nlohmann::json rule = {{"role", o.role}, {"slots", o.slots}, {"count", o.count}};
        if (o.area) rule["area"] = {{"x", {o.area->x_min, o.area->x_max}}, {"y", {o.area->y_min, o.area->y_max}}};
        if (o.between)
          rule["between"] = {{"objects", {o.between->from, o.between->to}},
                             {"along", {o.between->along_min, o.between->along_max}},
                             {"across", {o.between->across_min, o.between->across_max}}};
        if (o.on_previous) rule["on"] = "previous";
        if (o.personal == PersonalDraw::none) {
          rule["type"] = o.types;
          rule["texture"] = o.textures;
        } else {
          rule["type"] = name_of(o.personal);
          for (const auto& f : o.pairs) rule["pairs"].push_back({f.type, f.texture});
        }
        objects.push_back(rule);
      }
      out.push_back({{"context", c.name}, {"objects", objects}});
    }
    return out;
  };
  auto relevant_json = [](const RelevantFeatures& r) {
    return nlohmann::json{{"types", r.types},
                          {"textures", r.all_textures ? nlohmann::json("all") : nlohmann::json(r.textures)}};
  };
  nlohmann::json out = {{"file", s.file.filename().string()},
                        {"name", s.name},
                        {"family", s.family},
                        {"command", s.command},
                        {"preference", s.preference},
                        {"relevant", relevant_json(s.relevant)},
                        {"language_relevant", relevant_json(s.language_relevant)},
                        {"train", contexts(s.train)},
                        {"test", contexts(s.test)},
                        {"counts", save_fields(counts)},
                        {"jitter", save_fields(jitter)},
                        {"success", save_fields(success)},
                        {"settings", to_json(s.settings)}};
  if (s.personal) {
    out["personal"] = true;
    auto items = [](const FeatureSet& pool) {
      nlohmann::json list = nlohmann::json::array();
      for (const auto& f : pool) list.push_back({f.type, f.texture});
      return list;
    };
    out["pool"] = items(s.pool);
    out["test_pool"] = items(s.test_pool);
    if (s.swap_textures) out["swap_textures"] = true;
    out["participant"] = s.participant;
  }
  return out;
}

}  // namespace plga
