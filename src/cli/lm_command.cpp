// plga-bench lm ask|eval: one prompt to a backend, or a language model measured on scenarios.
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/lm_backends.hpp"
#include "core/error.hpp"
#include "core/io.hpp"
#include "abstraction/preference.hpp"
#include "envs/demos.hpp"
#include "harness/observe.hpp"
#include "lm/ask.hpp"
#include "lm/prompts.hpp"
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
  /// null when nothing was asked: a failed preference query must not look like a perfect score
  nlohmann::json json() const {
    if (!asked()) return {{"tp", 0}, {"fp", 0}, {"fn", 0}, {"tn", 0}, {"precision", nullptr}, {"recall", nullptr}, {"f1", nullptr}};
    return {{"tp", tp}, {"fp", fp}, {"fn", fn}, {"tn", tn}, {"precision", precision()}, {"recall", recall()}, {"f1", f1()}};
  }
};

// the types and textures a scenario's scenes can hold: the candidates the abstraction is asked about
std::pair<std::vector<std::string>, std::vector<std::string>> candidates_of(const Scenario& s) {
  std::vector<std::string> types, textures;
  auto add = [](std::vector<std::string>& v, const std::string& x) {
    if (std::find(v.begin(), v.end(), x) == v.end()) v.push_back(x);
  };
  for (const auto* split : {&s.train, &s.test})
    for (const auto& c : *split)
      for (const auto& rule : c.objects) {
        for (const auto& t : rule.types) add(types, t);
        for (const auto& t : rule.textures) add(textures, t);
      }
  return {types, textures};
}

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

nlohmann::json evaluate(const Scenario& scenario, lm::LanguageModel& model, render::Renderer& renderer, Counts& plga,
                        Counts& lga, Tally& tally) {
  const auto& prompts = lm::PromptTemplates::standard();
  const Catalog& catalog = Catalog::standard();
  nlohmann::json out = {{"scenario", scenario.name}, {"backend", model.backend()}, {"model", model.model()}};

  // the preference query on the first demonstration of the first two contexts
  std::optional<std::string> preference;
  if (scenario.train.size() >= 2) {
    const auto scenes = envs::demo_scenes(scenario, 0);
    const Scene& a = scenes.front();
    const Scene& b = scenes[static_cast<std::size_t>(scenario.demos_per_context)];
    auto words = [&](const Scene& scene) { return harness::observe(renderer, scene, scenario.settings.workspace).phrases; };
    const abstraction::Inference inference =
        abstraction::infer_preference(model, prompts, scenario.command, words(a), words(b));
    tally.add(inference.record);
    nlohmann::json hypotheses = nlohmann::json::array();
    for (const auto& [text, score] : inference.hypotheses) hypotheses.push_back({text, score});
    if (inference.failure.empty()) {
      preference = inference.top;
      out["top_preference"] = inference.top;
      out["top_score"] = inference.top_score;
      out["entropy_bits"] = inference.entropy_bits;
      out["normalised"] = inference.normalised;
    } else {
      ++tally.failures;
      out["preference_failure"] = inference.record.failure;
    }
    out["hypotheses"] = hypotheses;
    out["scene1_only"] = inference.query.scene1_only;
    out["scene2_only"] = inference.query.scene2_only;
  }

  // abstraction questions, per candidate, without (LGA) and with (PLGA) the preference found
  const auto [types, textures] = candidates_of(scenario);
  nlohmann::json answers = nlohmann::json::array();
  for (bool about_type : {true, false})
    for (const auto& candidate : about_type ? types : textures) {
      lm::AbstractionQuery q;
      q.rule = scenario.command;
      q.about_type = about_type;
      q.candidate = candidate;
      q.object_list = catalog.type_names();
      q.object_colors = catalog.texture_names();
      nlohmann::json row = {{"group", q.group()}, {"candidate", candidate}};
      for (bool with_preference : {false, true}) {
        if (with_preference && !preference) continue;
        q.preference = with_preference ? preference : std::nullopt;
        const RelevantFeatures& truth = with_preference ? scenario.relevant : scenario.language_relevant;
        const bool relevant = about_type ? std::count(truth.types.begin(), truth.types.end(), candidate) > 0
                                         : truth.all_textures ||
                                               std::count(truth.textures.begin(), truth.textures.end(), candidate) > 0;
        const auto answer = lm::ask_yes_no(model, prompts.abstraction_request(q));
        tally.add(answer.record);
        if (!answer.answer) ++tally.failures;
        const bool yes = answer.answer.value_or(false);  // no answer counts as "not relevant"
        Counts& c = with_preference ? plga : lga;
        (yes ? (relevant ? c.tp : c.fp) : (relevant ? c.fn : c.tn))++;
        row[with_preference ? "plga" : "lga"] = {{"answer", answer.answer ? nlohmann::json(yes) : nlohmann::json(nullptr)},
                                                 {"truth", relevant},
                                                 {"asks", answer.record.asks},
                                                 {"failure", answer.record.failure}};
      }
      answers.push_back(row);
    }
  out["answers"] = answers;
  out["plga"] = plga.json();
  out["lga"] = lga.json();
  return out;
}

int lm_eval(const std::vector<std::string>& argv) {
  const Args args("lm eval", argv, backend_flags({"json", "participant"}));
  if (args.positional().empty()) throw UserError("lm eval: expected one or more scenario files");
  const Catalog& catalog = Catalog::standard();
  std::vector<Scenario> scenarios;
  for (const auto& file : args.positional()) scenarios.push_back(load_scenario(file, args, true));

  nlohmann::json results = nlohmann::json::array();
  int total_failures = 0;
  (void)make_backend(args, &scenarios.front());  // a bad backend or knowledge data is refused before the table
  std::cout << std::left << std::setw(16) << "scenario" << std::setw(44) << "top preference" << std::right
            << std::setw(6) << "p" << std::setw(8) << "H bits" << std::setw(8) << "PLGA P" << std::setw(7) << "R"
            << std::setw(7) << "F1" << std::setw(8) << "LGA F1" << std::setw(7) << "fails" << std::setw(7) << "asks"
            << "\n";
  for (const auto& scenario : scenarios) {
    auto model = make_backend(args, &scenario);
    render::Renderer renderer(catalog, scenario.settings.render, scenario.settings.workspace);  // its own camera
    Counts plga, lga;
    Tally tally;
    nlohmann::json r = evaluate(scenario, *model, renderer, plga, lga, tally);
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
              << std::setw(8) << (lga.asked() ? fixed(lga.f1()) : "-") << std::setw(7) << tally.failures
              << std::setw(7) << tally.asks << "\n";
    total_failures += tally.failures;
    results.push_back(r);
  }
  const nlohmann::json report = {{"results", results}, {"prompts", lm::PromptTemplates::standard().version()},
                                 {"build", build_info()}};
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
  if (auto yes = lm::parse_final_answer(outcome.reply->text)) std::cout << "parsed yes/no: " << (*yes ? "yes" : "no") << "\n";
  if (auto list = lm::parse_preferences(outcome.reply->text))
    std::cout << "parsed preferences: " << list->items.size() << ", entropy " << fixed(lm::entropy_bits(list->scores()), 3)
              << " bits\n";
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
