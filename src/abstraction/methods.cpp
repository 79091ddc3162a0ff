#include "abstraction/methods.hpp"

#include <algorithm>
#include <iterator>
#include <set>

#include "core/error.hpp"

namespace plga::abstraction {

const std::vector<MethodInfo>& methods() {
  // colours: the Okabe-Ito palette (told apart with colour blindness), greys for GCBC and the floor. One aligned
  // row per method:
  // clang-format off
  static const std::vector<MethodInfo> table = {
      // id                 name           label          personal label    colour           mask   lm     bound  generic
      {Method::gcbc,        "gcbc",        "GCBC",        "GCBC",           {160, 160, 160}, false, false, false, true},
      {Method::lga,         "lga",         "LGA",         "LGA",            {86, 180, 233},  true,  true,  false, true},
      {Method::plga,        "plga",        "PLGA",        "PLGA (passive)", {230, 159, 0},   true,  true,  false, true},
      {Method::active_plga, "active-plga", "active PLGA", "active PLGA",    {213, 94, 0},    true,  true,  false, false},
      {Method::active_lga,  "active-lga",  "active LGA",  "active LGA",     {0, 158, 115},   true,  false, false, false},
      {Method::floor,       "floor",       "floor",       "floor",          {60, 60, 60},    false, false, true,  true},
      {Method::outline,     "outline",     "outline",     "outline",        {110, 110, 110}, true,  false, true,  true},
      {Method::ceiling,     "ceiling",     "ceiling",     "ceiling",        {204, 121, 167}, true,  false, true,  true},
  };
  // clang-format on
  return table;
}

const MethodInfo& info(Method m) { return methods()[static_cast<std::size_t>(m)]; }

const MethodInfo* find_method(const std::string& name) {
  for (const MethodInfo& m : methods())
    if (name == m.name) return &m;
  return nullptr;
}

const std::vector<std::string>& method_names() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const MethodInfo& m : methods()) out.push_back(m.name);
    return out;
  }();
  return names;
}

std::string name_of(Method m) { return method_names()[static_cast<std::size_t>(m)]; }

Method parse_method(const std::string& name) {
  const auto& names = method_names();
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == name) return static_cast<Method>(i);
  throw UserError("unknown method '" + name + "'" + did_you_mean(closest_match(name, names)) +
                  "; allowed: " + join_allowed(names));
}

namespace {
// numbers computed without a model are no result: an abstraction the backend did not answer is an error
void require_answers(const Relevance& r, const char* what) {
  if (r.unanswered == 0) return;
  throw LmUnavailable(std::to_string(r.unanswered) + " of " + std::to_string(r.questions.size()) + " " + what +
                      " questions got no reply (first: " + r.first_unanswered +
                      "); rerun with --retry-failed once it answers");
}
}  // namespace

std::vector<DeltaPair> ordered_delta_pairs(const std::vector<DemoView>& demos, const RelevantFeatures& lga,
                                           double kappa) {
  std::vector<Action> actions;
  std::vector<FeatureSet> abstractions;
  std::vector<std::optional<PlanarPose>> anchors;  // the centroid of the things the LGA abstraction keeps
  for (const auto& d : demos) {
    actions.push_back(d.action);
    abstractions.push_back(keep(d.features, lga));
    PlanarPose sum{0.0, 0.0, 0.0};
    int kept = 0;
    for (const auto& [feature, pose] : d.things)
      if (lga.matches(feature.type, feature.texture)) sum.x += pose.x, sum.y += pose.y, ++kept;
    anchors.push_back(kept ? std::optional<PlanarPose>(PlanarPose{sum.x / kept, sum.y / kept, 0.0}) : std::nullopt);
  }
  std::vector<DeltaPair> pairs = delta_pairs(actions, abstractions, kappa);
  order_by_unexplained(pairs, actions, anchors);
  // the pair whose scenes differ most in the kinds of things they show, then in things, of those the
  // language explains least: a difference the language cannot explain is where the scenes differ
  auto differ = [&](const DeltaPair& p) {
    const auto& a = demos[std::size_t(p.a)].features;
    const auto& b = demos[std::size_t(p.b)].features;
    FeatureSet diff;
    std::set_symmetric_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(diff));
    std::set<std::string> ta, tb, kinds;
    for (const auto& f : a) ta.insert(f.type);
    for (const auto& f : b) tb.insert(f.type);
    std::set_symmetric_difference(ta.begin(), ta.end(), tb.begin(), tb.end(), std::inserter(kinds, kinds.end()));
    return std::pair(kinds.size(), diff.size());
  };
  std::vector<std::pair<std::pair<std::size_t, std::size_t>, DeltaPair>> keyed;  // each pair's key, once
  for (const auto& p : pairs) keyed.emplace_back(differ(p), p);
  std::stable_sort(keyed.begin(), keyed.end(), [](const auto& l, const auto& r) { return l.first > r.first; });
  for (std::size_t i = 0; i < pairs.size(); ++i) pairs[i] = keyed[i].second;
  return pairs;
}

AbstractionRecord abstract(Method method, const std::string& command, const std::vector<DemoView>& demos,
                           const std::vector<std::string>& types, const std::vector<std::string>& textures,
                           lm::LanguageModel& model, Human* human, const Catalog& catalog,
                           const AbstractionSettings& settings) {
  AbstractionRecord r;
  r.method = name_of(method);
  if (method == Method::gcbc || is_bound(method)) return r;  // the bounds' masks come from the scenario
  if (method == Method::active_lga) {
    PLGA_CHECK(human != nullptr, "active LGA needs a human");
    r.asked = true;
    r.relevant = human->features(command, types, textures);
    r.features_ticked = features_ticked(r.relevant);
    return r;
  }
  const auto& prompts = lm::PromptTemplates::standard();
  r.lga = ask_relevance(model, prompts, catalog, command, std::nullopt, types, textures);
  require_answers(*r.lga, "LGA");
  r.relevant = r.lga->features;
  if (method == Method::lga) return r;

  r.pairs = ordered_delta_pairs(demos, r.lga->features, settings.kappa);
  if (r.pairs.empty()) {
    r.note =
        "no Delta pair (no two demonstrations more than kappa apart with equal LGA abstractions): PLGA falls back to "
        "LGA";
    return r;
  }
  const DeltaPair& pair = r.pairs.front();
  r.inference = infer_preference(model, prompts, command, demos[pair.a].phrases, demos[pair.b].phrases);
  if (r.inference->record.unanswered)
    throw LmUnavailable("the preference query got no reply (" + r.inference->failure +
                        "); rerun with --retry-failed once it answers");
  if (!r.inference->failure.empty()) {
    r.note = "the preference query failed (" + r.inference->failure + "): PLGA falls back to LGA";
    return r;
  }
  r.preference = r.inference->top;
  if (method == Method::active_plga && should_ask(r.inference->entropy_bits, settings.epsilon)) {
    PLGA_CHECK(human != nullptr, "active PLGA needs a human");
    r.asked = true;
    r.answer = human->preference(command);
    r.words_typed = words_typed(r.answer);
    r.preference = r.answer;
  }
  r.plga = ask_relevance(model, prompts, catalog, command, r.preference, types, textures);
  require_answers(*r.plga, "PLGA");
  r.relevant = r.plga->features;
  return r;
}

nlohmann::json to_json(const AbstractionRecord& r) {
  nlohmann::json pairs = nlohmann::json::array();
  for (const auto& p : r.pairs) pairs.push_back(to_json(p));
  return {{"method", r.method},
          {"delta_pairs", pairs},
          {"inference", r.inference ? to_json(*r.inference) : nlohmann::json(nullptr)},
          {"asked_human", r.asked},
          {"human_answer", r.answer},
          {"words_typed", r.words_typed},
          {"features_ticked", r.features_ticked},
          {"preference", r.preference},
          {"note", r.note},
          {"lga", r.lga ? to_json(*r.lga) : nlohmann::json(nullptr)},
          {"plga", r.plga ? to_json(*r.plga) : nlohmann::json(nullptr)},
          {"relevant", to_json(r.relevant)}};
}

}  // namespace plga::abstraction
