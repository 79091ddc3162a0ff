#pragma once
// A task family: how its scenes are judged, what the oracle does, how an action is executed physically.
// Scenes come from envs/layout; an Env never knows a scenario by name, only by its data.
#include <memory>
#include <string>

#include "config/scenario.hpp"
#include "core/types.hpp"

namespace plga::envs {

/// What executing one action in a fresh physical world produced.
struct Episode {
  Trajectory trajectory;
  std::vector<Pose> final_poses;  ///< one per scene object
  bool success = false;
  std::string outcome;  ///< "ok" or why the success rule failed
};

class Env {
 public:
  virtual ~Env() = default;
  /// UserError (file:line:col) when a context of the scenario cannot be played by this family.
  virtual void validate(const Scenario& scenario) const = 0;
  /// The action a user holding the hidden preference takes.
  virtual Action oracle(const Scene& scene) const = 0;
  /// The action of someone who follows the command alone: the candidate the command allows that is
  /// nearest (to the robot for pick, to the hand for place), or the straight sweep. The scenario tests
  /// require it to fail often: a scenario it solves does not need the preference.
  virtual Action language_only(const Scene& scene) const = 0;
  /// The success rule in words, with the scenario's numbers (for docs and reports).
  virtual std::string success_rule() const = 0;
  /// Build a world for `scene`, execute `action` physically and judge it by the success rule.
  virtual Episode execute(const Scene& scene, const Action& action) const = 0;
};

/// The env of the scenario's family, validated against the scenario.
std::unique_ptr<Env> make_env(const Scenario& scenario, const Catalog& catalog);

}  // namespace plga::envs
