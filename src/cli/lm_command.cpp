// plga-bench lm ask|eval: one prompt to a backend, or a language model measured on scenarios.
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "abstraction/methods.hpp"
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/lm_backends.hpp"
#include "core/error.hpp"
#include "core/io.hpp"
#include "envs/demos.hpp"
#include "envs/registry.hpp"
#include "harness/train_eval.hpp"
#include "lm/ask.hpp"
#include "lm/prompts.hpp"
#include "perception/observe.hpp"
#include "render/renderer.hpp"

namespace plga::cli {
namespace {

struct Counts {
  int tp = 0, fp = 0, fn = 0, tn = 0;
  double precision() const { return tp + fp ? double(tp) / (tp + fp) : 1.0; }
  double recall() const { return tp + fn ? double(tp) / (tp + fn) : 1.0; }
  double f1() const {
    const double p = precision(), r = recall();
    return p + r > 0 ? 2 * p * r / (p + r) : 0.0;
  }
  bool asked() const { return tp + fp + fn + tn > 0; }
  /// every answer right: the mask is exactly the ground truth's relevant set
  bool exact() const { return asked() && fp == 0 && fn == 0; }
  /// null when nothing was asked: a failed preference query must not look like a perfect score
  nlohmann::json json() const {
    if (!asked())
      return {{"tp", 0},           {"fp", 0},       {"fn", 0},       {"tn", 0}, {"precision", nullptr},
              {"recall", nullptr}, {"f1", nullptr}, {"exact", false}};
    return {{"tp", tp},           {"fp", fp},   {"fn", fn},        {"tn", tn}, {"precision", precision()},
            {"recall", recall()}, {"f1", f1()}, {"exact", exact()}};
  }
};

std::string fixed(double v, int digits = 2) {
  std::ostringstream s;
  s << std::fixed << std::setprecision(digits) << v;
  return s.str();
}

struct Tally {
  int failures = 0, asks = 0;
  lm::Usage usage;
  void add(const lm::AskRecord& r) {
    asks += r.asks;
    usage.prompt_tokens += r.usage.prompt_tokens;
    usage.completion_tokens += r.usage.completion_tokens;
  }
};

// Poses what a sweep's passive PLGA item of this seed poses: the demonstrations (physics, rendering), the
// preference query on the Delta pair PLGA queries, and the abstraction questions on the types and textures the
// item's scenes show, without (LGA) and with (PLGA) the preference found; scored against the ground truth.
nlohmann::json evaluate(const Scenario& scenario, std::uint64_t seed, lm::LanguageModel& model,
                        render::Renderer& renderer, Counts& plga, Counts& lga, Tally& tally) {
  const Catalog& catalog = Catalog::standard();
  nlohmann::json out = {
      {"scenario", scenario.name}, {"seed", seed}, {"backend", model.backend()}, {"model", model.model()}};
  const auto env = envs::make_env(scenario, catalog);
  std::vector<perception::Observation> seen;
  std::vector<abstraction::DemoView> views;
  for (const auto& d : envs::make_demos(scenario, *env, seed)) {
    seen.push_back(perception::observe(renderer, d.scene, scenario.settings.workspace));
    views.push_back({d.action, seen.back().caption.features(), seen.back().phrases, perception::things_of(d.scene)});
  }
  for (const Scene& s : envs::test_scenes(scenario, seed))
    seen.push_back(perception::observe(renderer, s, scenario.settings.workspace));
  const auto [types, textures] = harness::terms_seen(seen);
  // PLGA's steps (abstraction::abstract), each answer kept even when the backend gives none: a measurement
  const auto& prompts = lm::PromptTemplates::standard();
  const abstraction::Relevance lga_answers =
      abstraction::ask_relevance(model, prompts, catalog, scenario.command, std::nullopt, types, textures);
  std::optional<abstraction::Relevance> plga_answers;
  const auto pairs =
      abstraction::ordered_delta_pairs(views, lga_answers.features, abstraction::AbstractionSettings{}.kappa);
  if (pairs.empty()) {
    out["note"] = "no Delta pair: PLGA falls back to LGA";
  } else {
    const auto inference =
        abstraction::infer_preference(model, prompts, scenario.command, views[std::size_t(pairs.front().a)].phrases,
                                      views[std::size_t(pairs.front().b)].phrases);
    tally.add(inference.record);
    nlohmann::json hypotheses = nlohmann::json::array();
    for (const auto& [text, score] : inference.hypotheses) hypotheses.push_back({text, score});
    if (inference.failure.empty()) {
      out["top_preference"] = inference.top;
      out["top_score"] = inference.top_score;
      out["entropy_bits"] = inference.entropy_bits;
      out["normalised"] = inference.normalised;
      plga_answers =
          abstraction::ask_relevance(model, prompts, catalog, scenario.command, inference.top, types, textures);
    } else {
      ++tally.failures;
      out["preference_failure"] = inference.record.failure;
    }
    out["hypotheses"] = hypotheses;
    out["intersection"] = inference.query.intersection;
    out["scene1_only"] = inference.query.scene1_only;
    out["scene2_only"] = inference.query.scene2_only;
  }

  // each question, scored: LGA's against language_relevant, PLGA's against relevant; and the floor, the
  // command-only answers against relevant (what a model that ignores the preference scores there)
  auto in_truth = [](const RelevantFeatures& truth, const abstraction::Question& q) {
    return q.group == "object type"
               ? std::count(truth.types.begin(), truth.types.end(), q.candidate) > 0
               : truth.all_textures || std::count(truth.textures.begin(), truth.textures.end(), q.candidate) > 0;
  };
  Counts floor;
  std::map<std::pair<std::string, std::string>, nlohmann::json> rows;
  auto score = [&](const abstraction::Relevance& relevance, bool with_preference) {
    const RelevantFeatures& truth = with_preference ? scenario.relevant : scenario.language_relevant;
    Counts& c = with_preference ? plga : lga;
    for (const auto& q : relevance.questions) {
      tally.add(q.record);
      if (!q.answer) ++tally.failures;
      const bool relevant = in_truth(truth, q);
      const bool yes = q.answer.value_or(false);  // no answer counts as "not relevant"
      (yes ? (relevant ? c.tp : c.fp) : (relevant ? c.fn : c.tn))++;
      if (!with_preference)
        (yes ? (in_truth(scenario.relevant, q) ? floor.tp : floor.fp)
             : (in_truth(scenario.relevant, q) ? floor.fn : floor.tn))++;
      nlohmann::json& row = rows[{q.group, q.candidate}];
      row["group"] = q.group;
      row["candidate"] = q.candidate;
      row[with_preference ? "plga" : "lga"] = {{"answer", q.answer ? nlohmann::json(yes) : nlohmann::json(nullptr)},
                                               {"truth", relevant},
                                               {"asks", q.record.asks},
                                               {"failure", q.record.failure}};
    }
  };
  score(lga_answers, false);
  if (plga_answers) score(*plga_answers, true);
  nlohmann::json answers = nlohmann::json::array();
  for (auto& [key, row] : rows) answers.push_back(row);
  out["answers"] = answers;
  out["plga"] = plga.json();
  out["lga"] = lga.json();
  out["floor"] = floor.json();
  return out;
}

int lm_eval(const std::vector<std::string>& argv) {
  const Args args("lm eval", argv, backend_flags({"json", "participant", "seed"}));
  if (args.positional().empty()) throw UserError("lm eval: expected one or more scenario files");
  const Catalog& catalog = Catalog::standard();
  const std::uint64_t seed = args.get_u64("seed", 0);
  std::vector<Scenario> scenarios;
  for (const auto& file : args.positional()) scenarios.push_back(load_scenario(file, args, true));

  nlohmann::json results = nlohmann::json::array();
  int total_failures = 0;
  (void)make_backend(args, &scenarios.front());  // a bad backend or knowledge data is refused before the table
  std::cout << std::left << std::setw(16) << "scenario" << std::setw(44) << "top preference" << std::right
            << std::setw(6) << "p" << std::setw(8) << "H bits" << std::setw(8) << "PLGA P" << std::setw(7) << "R"
            << std::setw(7) << "F1" << std::setw(7) << "floor" << std::setw(7) << "exact" << std::setw(8) << "LGA F1"
            << std::setw(7) << "fails" << std::setw(7) << "asks"
            << "\n";
  double f1_sum = 0.0, lga_sum = 0.0, floor_sum = 0.0;
  int exact = 0, scored = 0, confident = 0, with_entropy = 0;
  for (const auto& scenario : scenarios) {
    auto model = make_backend(args, &scenario);
    render::Renderer renderer(catalog, scenario.settings.render, scenario.settings.workspace);  // its own camera
    Counts plga, lga;
    Tally tally;
    nlohmann::json r = evaluate(scenario, seed, *model, renderer, plga, lga, tally);
    r["failures"] = tally.failures;
    r["asks"] = tally.asks;
    r["usage"] = {{"prompt_tokens", tally.usage.prompt_tokens}, {"completion_tokens", tally.usage.completion_tokens}};
    std::string top = r.value("top_preference", std::string("-"));
    if (top.size() > 42) top = top.substr(0, 39) + "...";
    std::cout << std::left << std::setw(16) << scenario.name << std::setw(44) << top << std::right << std::setw(6)
              << (r.contains("top_score") ? fixed(r["top_score"].get<double>()) : "-") << std::setw(8)
              << (r.contains("entropy_bits") ? fixed(r["entropy_bits"].get<double>()) : "-") << std::setw(8)
              << (plga.asked() ? fixed(plga.precision()) : "-") << std::setw(7)
              << (plga.asked() ? fixed(plga.recall()) : "-") << std::setw(7) << (plga.asked() ? fixed(plga.f1()) : "-")
              << std::setw(7) << (r["floor"]["f1"].is_number() ? fixed(r["floor"]["f1"].get<double>()) : "-")
              << std::setw(7) << (plga.asked() ? (plga.exact() ? "yes" : "no") : "-") << std::setw(8)
              << (lga.asked() ? fixed(lga.f1()) : "-") << std::setw(7) << tally.failures << std::setw(7) << tally.asks
              << "\n";
    if (plga.asked())
      ++scored, f1_sum += plga.f1(), lga_sum += lga.f1(), floor_sum += r["floor"]["f1"].get<double>(),
          exact += plga.exact();
    if (r.contains("entropy_bits")) ++with_entropy, confident += r["entropy_bits"].get<double>() < 1.0;
    total_failures += tally.failures;
    results.push_back(r);
  }
  if (scored > 1)
    std::cout << "lm eval: " << scored << " scenarios: mean PLGA F1 " << fixed(f1_sum / scored)
              << " (floor, the command-only answers: " << fixed(floor_sum / scored) << "; LGA against its own truth "
              << fixed(lga_sum / scored) << "), exact relevant set on " << exact << ", entropy below 1 bit on "
              << confident << " of " << with_entropy << "\n";
  const nlohmann::json report = {
      {"results", results}, {"prompts", lm::PromptTemplates::standard().version()}, {"build", build_info()}};
  if (auto path = args.get("json")) {
    write_json_atomic(*path, report);
    std::cout << "lm eval: JSON -> " << *path << "\n";
  }
  // failed or unreadable answers count as "no" in the scores; the exit status says they happened
  if (total_failures) {
    std::cout << "lm eval: " << total_failures << " question(s) got no answer (see \"failure\" in the JSON)\n";
    return 1;
  }
  return 0;
}

int lm_ask(const std::vector<std::string>& argv) {
  const Args args("lm ask", argv, backend_flags({"system", "user", "scenario"}));
  if (!args.positional().empty()) throw UserError("lm ask: takes flags only (--user TEXT [--system TEXT])");
  std::optional<Scenario> scenario;
  if (auto file = args.get("scenario")) scenario = Scenario::load(*file, Catalog::standard());
  auto model = make_backend(args, scenario ? &*scenario : nullptr);
  lm::Request request;
  if (auto system = args.get("system")) request.messages.push_back({"system", *system});
  request.messages.push_back({"user", args.require("user")});
  request.template_version = "lm-ask";
  const lm::Outcome outcome = model->complete(request);
  if (!outcome.ok()) {
    std::cout << "failed (" << outcome.failure.kind << "): " << outcome.failure.message << "\n";
    return 1;
  }
  std::cout << outcome.reply->text << "\n---\n" << lm::to_json(*outcome.reply).dump() << "\n";
  if (auto yes = lm::parse_final_answer(outcome.reply->text))
    std::cout << "parsed yes/no: " << (*yes ? "yes" : "no") << "\n";
  if (auto list = lm::parse_preferences(outcome.reply->text))
    std::cout << "parsed preferences: " << list->items.size() << ", entropy "
              << fixed(lm::entropy_bits(list->scores()), 3) << " bits\n";
  return 0;
}

}  // namespace

int lm_command(const std::vector<std::string>& argv) {
  if (argv.empty()) throw UserError("lm: expected a subcommand: ask, eval");
  const std::vector<std::string> rest(argv.begin() + 1, argv.end());
  if (argv[0] == "eval") return lm_eval(rest);
  if (argv[0] == "ask") return lm_ask(rest);
  throw UserError("lm: unknown subcommand '" + argv[0] + "'; allowed: ask, eval");
}

}  // namespace plga::cli
