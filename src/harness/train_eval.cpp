#include "harness/train_eval.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <exception>
#include <limits>
#include <span>

#include <opencv2/imgproc.hpp>

#include "core/rng.hpp"
#include "envs/demos.hpp"
#include "envs/registry.hpp"
#include "harness/record.hpp"
#include "perception/mask.hpp"
#include "policy/training_cache.hpp"

namespace plga::harness {
using perception::Observation;
using perception::observe;

nlohmann::json trial_json(const Trial& t) {
  nlohmann::json waypoints = nlohmann::json::array();
  for (const auto& w : t.action.waypoints) waypoints.push_back(to_json(w));
  nlohmann::json out = {
      {"context", t.scene.context}, {"action", waypoints}, {"success", t.success}, {"outcome", t.outcome}};
  if (!t.choice.is_null()) out["choice"] = t.choice;
  return out;
}

const std::vector<std::string>& head_names() {
  static const std::vector<std::string> names = {"choose", "regress"};
  return names;
}

lm::GroundTruth ground_truth(const Scenario& scenario) {
  return {scenario.name, scenario.preference, scenario.relevant, scenario.language_relevant};
}

std::pair<std::vector<std::string>, std::vector<std::string>> terms_seen(
    const std::vector<perception::Observation>& seen) {
  std::vector<FeatureSet> sets;
  for (const auto& o : seen) sets.push_back(o.caption.features());
  return abstraction::terms_of(sets);
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// the outline floor's mask: the types of what the command holds or brings things to, in every texture (no
// candidate among them, so outlines alone tell the candidates apart)
RelevantFeatures held_and_goal(const Scenario& scenario) {
  RelevantFeatures out{{}, {}, true};
  for (const auto& context : scenario.train)
    for (const auto& rule : context.objects)
      if (rule.role == "held" || rule.role == "goal")
        for (const auto& type : rule.types)
          if (std::find(out.types.begin(), out.types.end(), type) == out.types.end()) out.types.push_back(type);
  return out;
}

// the policy's 36 x 72 input: the mask of the relevant features, or the RGB image for GCBC
cv::Mat policy_input(const Observation& o, const Scene& scene, bool mask, const RelevantFeatures& relevant) {
  if (mask)
    return perception::instantiate(o.segmentation, scene, abstraction::keep(o.caption.features(), relevant)).small;
  cv::Mat small;
  cv::resize(o.rgb, small, cv::Size(72, 36), 0, 0, cv::INTER_AREA);
  return small;
}

// a thing's silhouette at the policy's size (area-averaged, so that small things stay visible)
cv::Mat silhouette(const Observation& o, const Scene& scene, const std::vector<int>& thing) {
  std::array<unsigned char, 256> lookup{};
  for (int i : thing) lookup[static_cast<std::size_t>(scene.objects[static_cast<std::size_t>(i)].id)] = 255;
  cv::Mat full, small;
  cv::LUT(o.segmentation, cv::Mat(1, 256, CV_8UC1, lookup.data()), full);
  cv::resize(full, small, cv::Size(perception::kMaskCols, perception::kMaskRows), 0, 0, cv::INTER_AREA);
  return small;
}

std::vector<float> chw(const cv::Mat& image) {
  const int c = image.channels();
  std::vector<float> out(static_cast<std::size_t>(c) * image.rows * image.cols);
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x)
      for (int k = 0; k < c; ++k)
        out[(static_cast<std::size_t>(k) * image.rows + y) * image.cols + x] =
            image.ptr<std::uint8_t>(y)[x * c + k] / 255.0f;
  return out;
}

// what the work item is, first in every record
nlohmann::json item_json(const Scenario& scenario, const TrainEvalConfig& config, lm::LanguageModel& model) {
  return RecordHead{scenario.name,
                    scenario.participant,
                    scenario.family,
                    abstraction::name_of(config.method),
                    head_names()[static_cast<std::size_t>(config.head)],
                    config.seed,
                    std::pair{model.backend(), model.model()}}
      .to_json();
}

// `image` moved so that the thing's silhouette is at its centre (zeros come in at the border)
cv::Mat centred(const cv::Mat& image, const cv::Mat& thing) {
  const cv::Moments m = cv::moments(thing, false);
  const double cx = m.m00 > 0 ? m.m10 / m.m00 : thing.cols / 2.0, cy = m.m00 > 0 ? m.m01 / m.m00 : thing.rows / 2.0;
  const cv::Mat shift = (cv::Mat_<double>(2, 3) << 1, 0, thing.cols / 2.0 - cx, 0, 1, thing.rows / 2.0 - cy);
  cv::Mat out;
  cv::warpAffine(image, out, shift, image.size(), cv::INTER_LINEAR, cv::BORDER_CONSTANT, cv::Scalar::all(0));
  return out;
}

// the choose head's samples of one observation, one per thing: the input and the thing's silhouette, as they
// are and moved so that the thing is at the centre (what lies on or around a thing then falls on the same
// pixels wherever the thing is, which a few demonstrations can teach)
constexpr int kThingChannels = 2;  // silhouette, centred silhouette; plus the input twice
std::vector<float> thing_images(const cv::Mat& input, const Observation& o, const Scene& scene,
                                const std::vector<std::vector<int>>& all) {
  std::vector<float> out;
  const std::vector<float> base = chw(input);
  for (const auto& thing : all) {
    const cv::Mat shape = silhouette(o, scene, thing);
    out.insert(out.end(), base.begin(), base.end());
    for (const cv::Mat& part : {shape, centred(input, shape), centred(shape, shape)}) {
      const std::vector<float> extra = chw(part);
      out.insert(out.end(), extra.begin(), extra.end());
    }
  }
  return out;
}

// per thing of `all`: whether the policy's input shows it. A mask policy cannot avoid what its abstraction
// removed; GCBC sees everything.
std::vector<bool> shown_things(const Observation& seen, const Scene& scene, const std::vector<std::vector<int>>& all,
                               bool mask, const RelevantFeatures& relevant) {
  const FeatureSet kept = abstraction::keep(seen.caption.features(), relevant);  // what the mask holds
  std::vector<bool> out;
  for (const auto& thing : all) {
    const ObjectSpec& o = scene.objects[static_cast<std::size_t>(thing.front())];
    out.push_back(!mask || std::find(kept.begin(), kept.end(), Feature{o.type, o.texture}) != kept.end());
  }
  return out;
}

constexpr float kTakeAll = -std::numeric_limits<float>::infinity();  // a threshold every score is above

// the choice from every thing's scores: each one-thing role takes the best thing not taken by an earlier
// role; a many-things role takes every other thing the input shows that scores above its threshold
envs::Choice decide(const std::vector<envs::ChoiceRole>& roles, const std::vector<float>& scores, std::size_t things,
                    const std::vector<float>& thresholds, const std::vector<bool>& shown) {
  envs::Choice c;
  std::vector<bool> taken(things, false);
  for (std::size_t r = 0; r < roles.size(); ++r) {
    c.chosen.emplace_back();
    if (!roles[r].one) continue;
    int best = -1;
    for (std::size_t k = 0; k < things; ++k)
      if (!taken[k] && (best < 0 || scores[k * roles.size() + r] > scores[std::size_t(best) * roles.size() + r]))
        best = int(k);
    if (best < 0) best = 0;  // a scene with fewer things than roles: the rule will judge it
    c.chosen[r].push_back(best);
    taken[static_cast<std::size_t>(best)] = true;
  }
  for (std::size_t r = 0; r < roles.size(); ++r)
    if (!roles[r].one)
      for (std::size_t k = 0; k < things; ++k)
        if (!taken[k] && shown[k] && scores[k * roles.size() + r] > thresholds[r]) c.chosen[r].push_back(int(k));
  return c;
}

// per many-things role its threshold, or "all" when it takes every thing the input shows
nlohmann::json thresholds_json(const std::vector<envs::ChoiceRole>& roles, const std::vector<float>& thresholds) {
  nlohmann::json out = nlohmann::json::object();
  for (std::size_t k = 0; k < roles.size(); ++k)
    if (!roles[k].one)
      out[roles[k].name] = thresholds[k] == kTakeAll ? nlohmann::json("all") : nlohmann::json(thresholds[k]);
  return out;
}

nlohmann::json choice_json(const std::vector<envs::ChoiceRole>& roles, const envs::Choice& c,
                           const std::vector<float>& scores, const Scene& scene,
                           const std::vector<std::vector<int>>& all) {
  nlohmann::json chosen = nlohmann::json::object(), per_thing = nlohmann::json::array();
  for (std::size_t r = 0; r < roles.size(); ++r) chosen[roles[r].name] = c.chosen[r];
  for (std::size_t k = 0; k < all.size(); ++k) {
    const ObjectSpec& o = scene.objects[static_cast<std::size_t>(all[k].front())];
    nlohmann::json row = {{"thing", k}, {"feature", o.texture + " " + o.type}};
    for (std::size_t r = 0; r < roles.size(); ++r) row[roles[r].name] = scores[k * roles.size() + r];
    per_thing.push_back(row);
  }
  return {{"chosen", chosen}, {"scores", per_thing}};
}

}  // namespace

namespace {

// the floor: each of the family's constant policies on the test states; the first (the command alone)
// is the item's success rate, every one is in the record
TrainEvalResult run_floor(const Scenario& scenario, const envs::Env& env, const std::vector<Scene>& tests,
                          const std::vector<Observation>& seen, const TrainEvalConfig& config, lm::LanguageModel& model,
                          abstraction::Human* human) {
  TrainEvalResult r;
  auto t = Clock::now();
  nlohmann::json constants = nlohmann::json::object();
  std::vector<std::string> order;
  for (std::size_t i = 0; i < tests.size(); ++i) {
    for (const envs::Constant& c : env.constants(tests[i])) {
      Trial trial;
      trial.scene = tests[i];
      trial.rgb = seen[i].rgb;
      trial.input = seen[i].rgb;
      trial.action = c.action;
      envs::Episode e = env.execute(tests[i], c.action);
      trial.success = e.success;
      trial.outcome = e.outcome;
      trial.executed = std::move(e.trajectory);
      if (!constants.contains(c.name)) {
        order.push_back(c.name);
        constants[c.name] = {{"successes", 0}, {"tests", nlohmann::json::array()}};
      }
      constants[c.name]["successes"] = constants[c.name]["successes"].get<int>() + int(trial.success);
      constants[c.name]["tests"].push_back(trial_json(trial));
      if (c.name == order.front()) r.tests.push_back(std::move(trial));
    }
  }
  for (const auto& name : order)
    constants[name]["success_rate"] =
        tests.empty() ? 0.0 : constants[name]["successes"].get<double>() / double(tests.size());
  int ok = 0;
  nlohmann::json test_json = nlohmann::json::array();
  for (const auto& trial : r.tests) {
    ok += trial.success;
    test_json.push_back(trial_json(trial));
  }
  r.success_rate = tests.empty() ? 0.0 : double(ok) / double(tests.size());
  r.abstraction.method = "floor";
  r.seconds.eval = since(t);
  r.record = item_json(scenario, config, model);
  r.record.update({{"human", human ? nlohmann::json(human->name()) : nlohmann::json(nullptr)},
                   {"constants", constants},
                   {"constant_order", order},
                   {"tests", test_json},
                   {"success_rate", r.success_rate},
                   {"error", nullptr}});
  return r;
}

// a many-things role is rare among the things (one obstacle in some scenes): its threshold is calibrated
// on the training samples it could take, halfway between the mean scores of its positives and negatives;
// with no negative among them (a mask that shows only what is avoided) it takes every thing it could
std::vector<float> calibrated_thresholds(const policy::Policy& policy, const policy::Dataset& data,
                                         const std::vector<bool>& candidate,
                                         const std::vector<envs::ChoiceRole>& roles) {
  std::vector<float> thresholds(roles.size(), 0.5f);
  const int n = static_cast<int>(data.size());
  const std::vector<float> fitted = policy.act_batch(data.images, data.text, n);
  for (std::size_t k = 0; k < roles.size(); ++k) {
    if (roles[k].one) continue;
    double pos = 0, neg = 0;
    int np = 0, nn = 0;
    for (int i = 0; i < n; ++i) {
      if (!candidate[static_cast<std::size_t>(i)]) continue;
      const std::size_t at = std::size_t(i) * roles.size() + k;
      (data.actions[at] > 0.5f ? pos : neg) += fitted[at];
      (data.actions[at] > 0.5f ? np : nn) += 1;
    }
    if (np > 0 && nn > 0) thresholds[k] = static_cast<float>(0.5 * (pos / np + neg / nn));
    if (np > 0 && nn == 0) thresholds[k] = kTakeAll;
  }
  return thresholds;
}

// one work item in order: the states (shared through the memo), the abstraction, the dataset and its policy,
// the rollouts, the record. One piece because each step reads what the ones before made (the mask, the roles,
// the text, the policy, the thresholds) and times itself into `r.seconds`.
TrainEvalResult run(const Scenario& scenario, const TrainEvalConfig& config, lm::LanguageModel& model,
                    abstraction::Human* human) {
  TrainEvalResult r;
  const Catalog& catalog = Catalog::standard();
  const auto env = envs::make_env(scenario, catalog);
  const bool mask = abstraction::uses_mask(config.method);
  const bool choose = config.head == Head::choose;
  const bool floor = config.method == abstraction::Method::floor;
  const bool ceiling = config.method == abstraction::Method::ceiling;
  const bool outline = config.method == abstraction::Method::outline;

  // the states and their observations, shared with the other methods of this scenario and seed
  auto t = Clock::now();
  std::optional<render::Renderer> renderer;  // made only when something is drawn
  double render_seconds = 0;
  const std::string key = " s" + std::to_string(config.seed) + " " + to_json(scenario).dump();
  auto states = [&](const std::string& what, const std::function<void(SeenStates&)>& make_scenes) {
    auto make = [&] {
      SeenStates x;
      make_scenes(x);
      const auto start = Clock::now();
      if (!renderer) renderer.emplace(catalog, scenario.settings.render, scenario.settings.workspace);
      x.renderer = renderer->gl_description();
      for (const Scene& s : x.scenes) x.seen.push_back(observe(*renderer, s, scenario.settings.workspace));
      render_seconds += since(start);
      return x;
    };
    return config.seen_memo ? config.seen_memo->get(what + key, make) : std::make_shared<const SeenStates>(make());
  };
  const auto demo_states = floor ? std::make_shared<const SeenStates>() : states("demos", [&](SeenStates& x) {
    x.demos = envs::make_demos(scenario, *env, config.seed);
    for (const Demo& d : x.demos) x.scenes.push_back(d.scene);
  });
  // the ceiling is measured in distribution: fresh states of the training contexts
  const auto test_states = states(ceiling ? "training-like" : "tests", [&](SeenStates& x) {
    x.scenes = ceiling ? envs::training_like_scenes(scenario, config.seed) : envs::test_scenes(scenario, config.seed);
  });
  const std::vector<Demo>& demos = demo_states->demos;
  const std::vector<Scene>& tests = test_states->scenes;
  r.renderer = demo_states->renderer.empty() ? test_states->renderer : demo_states->renderer;
  std::vector<Observation> seen = demo_states->seen;
  seen.insert(seen.end(), test_states->seen.begin(), test_states->seen.end());
  std::vector<abstraction::DemoView> views;
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const Demo& d = demos[i];
    views.push_back({d.action, seen[i].caption.features(), seen[i].phrases, perception::things_of(d.scene)});
    r.demos_ok += d.success;
  }
  r.demos = static_cast<int>(demos.size());
  r.seconds.render = render_seconds;
  r.seconds.demos = since(t) - render_seconds;

  if (floor) return run_floor(scenario, *env, tests, seen, config, model, human);

  t = Clock::now();
  const auto [types, textures] = terms_seen(seen);
  r.abstraction = abstraction::abstract(config.method, scenario.command, views, types, textures, model, human, catalog,
                                        config.abstraction);
  if (ceiling) {
    r.abstraction.relevant = scenario.relevant;
    r.abstraction.note =
        "the ceiling: the oracle mask (the scenario's ground-truth relevant features) on states of the training "
        "contexts";
  }
  if (outline) {
    r.abstraction.relevant = held_and_goal(scenario);
    r.abstraction.note =
        "the outline floor: a mask of the held thing and the goal alone, so that the policy judges every other thing "
        "by its silhouette and place, without colour or preference";
  }
  r.seconds.lm = since(t);

  t = Clock::now();
  const std::vector<envs::ChoiceRole> roles = env->choice_roles();
  policy::Dataset data;
  data.channels = choose ? 2 * (mask ? 1 : 3) + kThingChannels : (mask ? 1 : 3);
  data.action_dim = choose ? static_cast<int>(roles.size()) : env->action_dim();
  const std::vector<float> text = mask ? std::vector<float>{} : policy::encode_text(scenario.command);
  data.text_dim = static_cast<int>(text.size());
  std::vector<bool> candidate;  // per sample: one a many-things role could take (shown, no one-thing role's)
  for (std::size_t i = 0; i < demos.size(); ++i) {
    const cv::Mat input = policy_input(seen[i], demos[i].scene, mask, r.abstraction.relevant);
    if (!choose) {
      data.add(chw(input), env->encode(demos[i].action), text);
      continue;
    }
    const auto all = envs::things(demos[i].scene);
    const envs::Choice truth = env->oracle_choice(demos[i].scene);
    const auto shown = shown_things(seen[i], demos[i].scene, all, mask, r.abstraction.relevant);
    const std::vector<float> images = thing_images(input, seen[i], demos[i].scene, all);
    const std::size_t image_size = images.size() / all.size();
    for (std::size_t k = 0; k < all.size(); ++k) {
      std::vector<float> label;
      for (const auto& chosen : truth.chosen)
        label.push_back(std::find(chosen.begin(), chosen.end(), int(k)) != chosen.end() ? 1.0f : 0.0f);
      data.add(std::span<const float>(images).subspan(k * image_size, image_size), label, text);
      bool one_role = false;
      for (std::size_t role = 0; role < roles.size(); ++role) one_role |= roles[role].one && label[role] > 0.5f;
      candidate.push_back(shown[k] && !one_role);
    }
  }
  if (choose) data.epoch_size = demos.size();
  // one initialisation per seed, whatever the method, so that methods differ only in what they see
  const std::uint64_t init = Rng(config.seed).fork("policy").next();
  const policy::Policy policy =
      config.policy_cache.empty()
          ? policy::Policy::train(data, config.train, init, &r.train)
          : policy::TrainingCache(config.policy_cache).train(data, config.train, init, &r.train, &r.policy_reused);
  r.weights_sha256 = policy.weights_sha256();
  std::vector<float> thresholds(roles.size(), 0.5f);
  if (choose) thresholds = calibrated_thresholds(policy, data, candidate, roles);
  r.seconds.train = since(t);

  t = Clock::now();
  auto rollout = [&](const Scene& scene, const Observation& o) {
    Trial trial;
    trial.scene = scene;
    trial.rgb = o.rgb;
    trial.input = policy_input(o, scene, mask, r.abstraction.relevant);
    try {
      if (choose) {
        const auto all = envs::things(scene);
        std::vector<float> texts;
        for (std::size_t k = 0; k < all.size(); ++k) texts.insert(texts.end(), text.begin(), text.end());
        const std::vector<float> scores =
            policy.act_batch(thing_images(trial.input, o, scene, all), texts, static_cast<int>(all.size()));
        const auto shown = shown_things(o, scene, all, mask, r.abstraction.relevant);
        const envs::Choice c = decide(roles, scores, all.size(), thresholds, shown);
        trial.choice = choice_json(roles, c, scores, scene, all);
        trial.action = env->ground(scene, c);
      } else {
        trial.action = env->decode(policy.act(chw(trial.input), text));
      }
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
                   {"policy",
                    {{"input", mask ? "mask" : "rgb+text"},
                     {"head", head_names()[static_cast<std::size_t>(config.head)]},
                     {"thresholds", choose ? thresholds_json(roles, thresholds) : nlohmann::json(nullptr)},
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

std::shared_ptr<const SeenStates> SeenMemo::get(const std::string& key, const std::function<SeenStates()>& make) {
  for (const auto& [k, v] : entries_)
    if (k == key) return v;
  auto made = std::make_shared<const SeenStates>(make());
  if (capacity_ == 0) return made;
  if (entries_.size() == capacity_) entries_.pop_front();
  entries_.emplace_back(key, made);
  return made;
}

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
  r.timing = {{"demos", r.seconds.demos},
              {"render", r.seconds.render},
              {"lm", r.seconds.lm},
              {"train", r.seconds.train},
              {"eval", r.seconds.eval}};
  return r;
}

}  // namespace plga::harness
