#pragma once
// One work item: a scenario, a method and a seed. Oracle demonstrations executed in Bullet, observations
// rendered and captioned, the method's abstraction (language model, human), a policy trained on the masks
// (or on RGB and the command for GCBC), and the seed's test states executed physically and judged by the
// scenario's success rule. Everything the run did goes into its record.
#include <cstddef>
#include <deque>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>
#include <opencv2/core.hpp>

#include "abstraction/methods.hpp"
#include "config/scenario.hpp"
#include "lm/oracle.hpp"
#include "perception/observe.hpp"
#include "policy/policy.hpp"

namespace plga::harness {

/// How a policy answers (envs/env.hpp): choose scores the scene's things per choice role and the family's
/// routine executes the choice; regress is the paper's action vector.
enum class Head { choose, regress };
const std::vector<std::string>& head_names();

/// The scenario's ground truth, for the oracle backend (lm::make_model).
lm::GroundTruth ground_truth(const Scenario& scenario);

/// The terms a method asks about, one question each: the types and textures seen in any of the observations (the
/// demonstrations, and the test states at test time).
std::pair<std::vector<std::string>, std::vector<std::string>> terms_seen(
    const std::vector<perception::Observation>& seen);

/// States and how they looked: the demonstrations of a scenario and seed (with their scenes), or its test
/// states. Every method of the scenario and seed sees the same ones.
struct SeenStates {
  std::vector<Demo> demos;  ///< empty for test states
  std::vector<Scene> scenes;
  std::vector<perception::Observation> seen;  ///< one per scene; shared, never written to
  std::string renderer;                       ///< the GL renderer that drew them
};

/// The last few SeenStates a process made, so that the items that follow (the other methods of a scenario
/// and seed) neither execute the demonstrations nor render them again. The states are deterministic, so a
/// record is the same with or without it. One process, one item at a time: not for concurrent use.
class SeenMemo {
 public:
  explicit SeenMemo(std::size_t capacity = 12) : capacity_(capacity) {}
  /// The entry under `key`, made with `make` (and kept, dropping the oldest) when there is none.
  std::shared_ptr<const SeenStates> get(const std::string& key, const std::function<SeenStates()>& make);

 private:
  std::size_t capacity_;
  std::deque<std::pair<std::string, std::shared_ptr<const SeenStates>>> entries_;  // oldest first
};

struct TrainEvalConfig {
  abstraction::Method method = abstraction::Method::plga;
  Head head = Head::choose;
  std::uint64_t seed = 0;
  policy::TrainSettings train;
  abstraction::AbstractionSettings abstraction;
  bool rollout_demos = false;  ///< also execute the policy on the demonstration states (training success)
  /// "": train every item's policy; a directory (policy/training_cache.hpp): load the network an earlier
  /// item trained on the same inputs instead of training it again
  std::filesystem::path policy_cache;
  /// nullptr: make the states for this item alone; a memo: share them with the items around it
  SeenMemo* seen_memo = nullptr;
};

struct Trial {
  Scene scene;
  Action action;
  nlohmann::json choice;  ///< choose head: the things chosen per role, with every thing's scores
  Trajectory executed;
  bool success = false;
  std::string outcome;
  cv::Mat rgb;    ///< the observation
  cv::Mat input;  ///< what the policy saw at 36 x 72 (mask or RGB), 8-bit
};

struct StageSeconds {
  double demos = 0, render = 0, lm = 0, train = 0, eval = 0;
};

struct TrainEvalResult {
  abstraction::AbstractionRecord abstraction;
  std::vector<Trial> tests;
  std::vector<Trial> demo_rollouts;  ///< when rollout_demos
  int demos_ok = 0, demos = 0;       ///< oracle demonstrations that succeeded
  double success_rate = 0.0;         ///< over the test states
  std::string weights_sha256;
  std::string error;     ///< "" unless a stage threw
  std::string renderer;  ///< the OpenGL renderer string (machine-dependent, so not in the record)
  policy::TrainReport train;
  bool policy_reused = false;  ///< loaded from TrainEvalConfig::policy_cache, not trained here
  StageSeconds seconds;
  /// The record: everything above but the images and the timings, byte-identical for the same item. A
  /// stage that throws (a language model or cache that fails hard, a command GCBC cannot embed) leaves a
  /// record with success_rate 0 and `error` saying why.
  nlohmann::json record;
  nlohmann::json timing;  ///< wall seconds per stage: demos, render, lm, train, eval
};

/// A trial as a record's tests[] entry: context, executed waypoints, success, outcome (and choice).
nlohmann::json trial_json(const Trial& trial);

TrainEvalResult train_eval(const Scenario& scenario, const TrainEvalConfig& config, lm::LanguageModel& model,
                           abstraction::Human* human);

}  // namespace plga::harness
