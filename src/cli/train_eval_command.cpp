// plga-bench train-eval SCENARIO --method M [--head choose|regress] [--lm offline|oracle|openai] [--seed N]
// [--participant P]
//   [--human simulated|tty] [--epochs N] --out DIR
#include <algorithm>
#include <iomanip>
#include <iostream>

#include <opencv2/core.hpp>
#include <opencv2/imgproc.hpp>

#include "abstraction/human.hpp"
#include "cli/args.hpp"
#include "cli/commands.hpp"
#include "cli/lm_backends.hpp"
#include "core/error.hpp"
#include "core/io.hpp"
#include "harness/train_eval.hpp"
#include "render/image_io.hpp"
#include "render/sheets.hpp"

namespace plga::cli {
namespace {

// the observation with the executed action drawn, beside what the policy saw, at the same size
cv::Mat trial_tile(const harness::Trial& trial, const render::Camera& camera) {
  const cv::Mat left = render::draw_action(trial.rgb, camera, trial.action, &trial.executed, 2);
  cv::Mat input = trial.input, right;
  if (input.channels() == 1) cv::cvtColor(input, input, cv::COLOR_GRAY2RGB);
  cv::resize(input, right, left.size(), 0, 0, cv::INTER_NEAREST);
  cv::Mat both;
  cv::hconcat(left, right, both);
  return both;
}

std::string features_text(const RelevantFeatures& f) {
  const nlohmann::json j = abstraction::to_json(f);
  return "types " + j["types"].dump() + " x textures " + j["textures"].dump();
}

}  // namespace

int train_eval_command(const std::vector<std::string>& argv) {
  const Args args("train-eval", argv,
                  backend_flags({"method", "head", "seed", "participant", "human", "epochs", "out"}));
  const Scenario scenario = load_scenario(args.one_positional("scenario file"), args);
  harness::TrainEvalConfig config;
  config.method = abstraction::parse_method(args.require("method"));
  config.seed = args.get_u64("seed", 0);
  if (auto h = args.get("head")) {
    const auto& names = harness::head_names();
    const auto at = std::find(names.begin(), names.end(), *h);
    if (at == names.end())
      throw UserError("train-eval: flag --head: '" + *h + "' is not a head; allowed: " + join_allowed(names));
    config.head = static_cast<harness::Head>(at - names.begin());
  }
  if (args.get("epochs")) {
    const std::uint64_t epochs = args.get_u64("epochs", 0);
    if (epochs > 1000000)
      throw UserError("--epochs " + std::to_string(epochs) + " is out of range; allowed: 0..1000000");
    config.train.epochs = static_cast<int>(epochs);
  }
  const std::filesystem::path out = args.require("out");
  const auto human_kind = abstraction::parse_human(args.get("human").value_or("simulated"), "--human");
  ensure_output_dir(out);
  std::filesystem::remove(out / "config.json");  // written last again: a killed rerun must not look complete

  const auto model = make_backend(args, &scenario);
  const auto human = abstraction::make_human(human_kind, scenario, std::cin, std::cout);
  const harness::TrainEvalResult r = harness::train_eval(scenario, config, *model, human.get());

  write_json_atomic(out / "record.json", r.record);
  write_json_atomic(out / "timing.json", r.timing);
  if (!r.error.empty()) {
    write_json_atomic(out / "config.json", output_context("train-eval", scenario, config.seed, ""));
    std::cout << "train-eval " << scenario.name << " method " << abstraction::name_of(config.method) << " seed "
              << config.seed << ": failed, recorded in " << (out / "record.json").string() << ": " << r.error << "\n";
    return 1;
  }
  render::Renderer renderer(Catalog::standard(), scenario.settings.render, scenario.settings.workspace);
  std::vector<cv::Mat> tiles;
  std::vector<std::string> captions;
  for (std::size_t i = 0; i < r.tests.size(); ++i) {
    tiles.push_back(trial_tile(r.tests[i], renderer.camera()));
    captions.push_back("test " + std::to_string(i) + " " + r.tests[i].scene.context +
                       (r.tests[i].success ? "  ok" : "  FAILED"));
    render::write_png(out / ("input_test" + std::to_string(i) + ".png"), r.tests[i].input);
  }
  render::write_png(out / "rollouts.png", render::contact_sheet(tiles, captions, 1));
  write_json_atomic(out / "config.json",
                    output_context("train-eval", scenario, config.seed, renderer.gl_description()));

  const auto& a = r.abstraction;
  std::cout << "train-eval " << scenario.name << (scenario.participant.empty() ? "" : " (" + scenario.participant + ")")
            << " method " << a.method << " seed " << config.seed << " lm " << model->backend() << "/" << model->model()
            << "\n";
  std::cout << "  demonstrations: " << r.demos_ok << "/" << r.demos
            << " oracle successes; Delta pairs: " << a.pairs.size() << "\n";
  if (a.inference)
    std::cout << "  preference found: \"" << a.inference->top << "\" (p " << std::fixed << std::setprecision(2)
              << a.inference->top_score << ", entropy " << a.inference->entropy_bits << " bits)\n";
  if (a.asked)
    std::cout << "  asked the human (" << (human ? human->name() : "") << "): "
              << (a.answer.empty() ? std::to_string(a.features_ticked) + " features ticked"
                                   : "\"" + a.answer + "\" (" + std::to_string(a.words_typed) + " words)")
              << "\n";
  else if (config.method == abstraction::Method::active_plga)
    std::cout << "  did not ask the human (entropy at most epsilon)\n";
  if (!a.note.empty()) std::cout << "  note: " << a.note << "\n";
  if (abstraction::uses_mask(config.method)) std::cout << "  relevant features: " << features_text(a.relevant) << "\n";
  std::cout << "  policy: " << r.train.steps << " steps, final loss " << std::setprecision(3) << r.train.final_loss
            << ", weights " << r.weights_sha256.substr(0, 16) << "\n";
  for (std::size_t i = 0; i < r.tests.size(); ++i)
    std::cout << "  test " << i << " (" << r.tests[i].scene.context
              << "): " << (r.tests[i].success ? "success" : "failure")
              << (r.tests[i].success ? "" : " - " + r.tests[i].outcome) << "\n";
  std::cout << "  success " << std::setprecision(2) << r.success_rate << " -> " << out.string() << "\n";
  return 0;
}

}  // namespace plga::cli
