#include "harness/train_eval.hpp"

#include <chrono>
#include <exception>

#include <opencv2/imgproc.hpp>

#include "core/rng.hpp"
#include "envs/demos.hpp"
#include "harness/actions.hpp"
#include "harness/observe.hpp"
#include "perception/mask.hpp"

namespace plga::harness {
namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// the policy's 36 x 72 input: the mask of the relevant features, or the RGB image for GCBC
cv::Mat policy_input(const Observation& o, const Scene& scene, bool mask, const RelevantFeatures& relevant) {
  if (mask) return perception::instantiate(o.segmentation, scene, abstraction::keep(o.caption.features(), relevant)).small;
  cv::Mat small;
  cv::resize(o.rgb, small, cv::Size(72, 36), 0, 0, cv::INTER_AREA);
  return small;
}

std::vector<float> chw(const cv::Mat& image) {
  const int c = image.channels();
  std::vector<float> out(static_cast<std::size_t>(c) * image.rows * image.cols);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      for (int k = 0; k < c; ++k)
        out[(static_cast<std::size_t>(k) * image.rows + y) * image.cols + x] = image.ptr<std::uint8_t>(y)[x * c + k] / 255.0f;
  return out;
}

// what the work item is, first in every record
nlohmann::json item_json(const Scenario& scenario, const TrainEvalConfig& config, lm::LanguageModel& model) {
  return {{"scenario", scenario.name},
          {"participant", scenario.participant},
          {"family", scenario.family},
          {"method", abstraction::name_of(config.method)},
          {"seed", config.seed},
          {"lm", {{"backend", model.backend()}, {"model", model.model()}}}};
}

nlohmann::json trial_json(const Trial& t) {
  nlohmann::json waypoints = nlohmann::json::array();
  for (const auto& w : t.action.waypoints) waypoints.push_back(to_json(w));
  return {{"context", t.scene.context}, {"action", waypoints}, {"success", t.success}, {"outcome", t.outcome}};
}

}  // namespace

namespace {

TrainEvalResult run(const Scenario& scenario, const TrainEvalConfig& config, lm::LanguageModel& model,
                    abstraction::Human* human) {
  TrainEvalResult r;
  const Catalog& catalog = Catalog::standard();
  const auto env = envs::make_env(scenario, catalog);
  const bool mask = abstraction::uses_mask(config.method);

  auto t = Clock::now();
  const std::vector<Demo> demos = envs::make_demos(scenario, *env, config.seed);
  const std::vector<Scene> tests = envs::test_scenes(scenario, config.seed);
  r.seconds.demos = since(t);

  t = Clock::now();
  render::Renderer renderer(catalog, scenario.settings.render, scenario.settings.workspace);
  r.renderer = renderer.gl_description();
  std::vector<Observation> seen;
  std::vector<abstraction::DemoView> views;
  for (const Demo& d : demos) {
    seen.push_back(observe(renderer, d.scene, scenario.settings.workspace));
    views.push_back({d.action, seen.back().caption.features(), seen.back().phrases});
    r.demos_ok += d.success;
  }
  r.demos = static_cast<int>(demos.size());
  for (const Scene& s : tests) seen.push_back(observe(renderer, s, scenario.settings.workspace));
  r.seconds.render = since(t);

  t = Clock::now();
  const auto [types, textures] = seen_candidates(seen);
  r.abstraction = abstraction::abstract(config.method, scenario.command, views, types, textures, model, human, catalog,
                                        config.abstraction);
  r.seconds.lm = since(t);

  t = Clock::now();
  policy::Dataset data;
  data.channels = mask ? 1 : 3;
  data.action_dim = action_dim(scenario.family);
  const std::vector<float> text = mask ? std::vector<float>{} : policy::encode_text(scenario.command);
  data.text_dim = static_cast<int>(text.size());
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const std::vector<float> image = chw(policy_input(seen[i], demos[i].scene, mask, r.abstraction.relevant));
    data.add(image, encode_action(scenario.family, demos[i].action), text);
  }
  // one initialisation per seed, whatever the method, so that methods differ only in what they see
  const policy::Policy policy = policy::Policy::train(data, config.train, Rng(config.seed).fork("policy").next(), &r.train);
  r.weights_sha256 = policy.weights_sha256();
  r.seconds.train = since(t);

  t = Clock::now();
  auto rollout = [&](const Scene& scene, const Observation& o) {
    Trial trial;
    trial.scene = scene;
    trial.rgb = o.rgb;
    trial.input = policy_input(o, scene, mask, r.abstraction.relevant);
    try {
      trial.action = decode_action(scenario.family, policy.act(chw(trial.input), text));
      envs::Episode e = env->execute(scene, trial.action);
      trial.success = e.success;
      trial.outcome = e.outcome;
      trial.executed = std::move(e.trajectory);
    } catch (const std::exception& e) {  // a trial that throws is a recorded failure, not a crashed run
      trial.success = false;
      trial.outcome = std::string("error: ") + e.what();
    }
    return trial;
  };
  int ok = 0;
  for (std::size_t i = 0; i < tests.size(); ++i) {
    r.tests.push_back(rollout(tests[i], seen[demos.size() + i]));
    ok += r.tests.back().success;
  }
  r.success_rate = tests.empty() ? 0.0 : double(ok) / double(tests.size());
  if (config.rollout_demos)
    for (std::size_t i = 0; i < demos.size(); ++i) r.demo_rollouts.push_back(rollout(demos[i].scene, seen[i]));
  r.seconds.eval = since(t);

  nlohmann::json test_json = nlohmann::json::array(), demo_json = nlohmann::json::array();
  for (const auto& trial : r.tests) test_json.push_back(trial_json(trial));
  for (const auto& trial : r.demo_rollouts) demo_json.push_back(trial_json(trial));
  r.record = item_json(scenario, config, model);
  r.record.update({{"human", human ? nlohmann::json(human->name()) : nlohmann::json(nullptr)},
              {"demos", {{"count", r.demos}, {"oracle_succeeded", r.demos_ok}}},
              {"abstraction", abstraction::to_json(r.abstraction)},
              {"policy", {{"input", mask ? "mask" : "rgb+text"},
                          {"weights_sha256", r.weights_sha256},
                          {"epochs", config.train.epochs},
                          {"batch", config.train.batch},
                          {"learning_rate", config.train.learning_rate},
                          {"threads", config.train.threads},
                          {"steps", r.train.steps},
                          {"final_loss", r.train.final_loss}}},
              {"tests", test_json},
              {"success_rate", r.success_rate},
              {"error", nullptr}});
  if (config.rollout_demos) r.record["demo_rollouts"] = demo_json;
  return r;
}

}  // namespace

TrainEvalResult train_eval(const Scenario& scenario, const TrainEvalConfig& config, lm::LanguageModel& model,
                           abstraction::Human* human) {
  TrainEvalResult r;
  try {
    r = run(scenario, config, model, human);
  } catch (const std::exception& e) {  // a work item that cannot finish is a recorded failure, never a crash
    r = TrainEvalResult{};
    r.record = item_json(scenario, config, model);
    r.record.update({{"success_rate", 0.0}, {"error", e.what()}});
    r.error = e.what();
  }
  r.timing = {{"demos", r.seconds.demos}, {"render", r.seconds.render}, {"lm", r.seconds.lm},
              {"train", r.seconds.train}, {"eval", r.seconds.eval}};
  return r;
}

}  // namespace plga::harness
