#pragma once
// A task family: how its scenes are judged, what the oracle does, how an action is executed physically,
// and the two ways a policy may answer (envs/registry has the families). Scenes come from envs/layout; an
// Env never knows a scenario by name, only by its data.
//
// The two action heads a policy may have:
//   choose   the policy scores each thing of the scene (a segmented object; a cluster of dust counts once) for
//            each of the family's choice roles (pick: pick, onto; place: onto; sweep: sweep, into, avoid);
//            ground() turns the choice into the oracle's own routine (grasp at the object, put its centre
//            on the chosen one; sweep the shortest route clear of what it chose to avoid). Success then
//            depends on which objects a method attends to and chooses, not on centimetres.
//   regress  the paper's: the policy regresses the family's action vector (encode/decode).
#include <memory>
#include <string>
#include <utility>
#include <vector>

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

/// The things of a scene a policy chooses among: groups of object indices (scene order), one per drawn
/// object, the bodies of a cluster together.
std::vector<std::vector<int>> things(const Scene& scene);

/// One role of a family's choice: exactly one thing (`one`), or any number of them.
struct ChoiceRole {
  std::string name;
  bool one = true;
};

/// Thing indices (into things(scene)) per choice role, in the family's role order.
struct Choice {
  std::vector<std::vector<int>> chosen;
};

/// A policy that ignores the preference: the family's floor.
struct Constant {
  std::string name;  ///< e.g. "nearest", "straight"
  Action action;
};

class Env {
 public:
  virtual ~Env() = default;
  /// UserError (file:line:col) when a context of the scenario cannot be played by this family.
  virtual void validate(const Scenario& scenario) const = 0;
  /// The action a user holding the hidden preference takes.
  virtual Action oracle(const Scene& scene) const = 0;
  /// The action of someone who follows the command alone: the candidate the command allows that is
  /// nearest (to the robot for pick, to the hand for place), or the straight sweep.
  virtual Action language_only(const Scene& scene) const = 0;
  /// Policies that ignore the preference (language_only first): what a score must beat.
  virtual std::vector<Constant> constants(const Scene& scene) const = 0;
  /// The success rule in words, with the scenario's numbers (for docs and reports).
  virtual std::string success_rule() const = 0;
  /// Build a world for `scene`, execute `action` physically and judge it by the success rule.
  virtual Episode execute(const Scene& scene, const Action& action) const = 0;

  // the choose head
  virtual std::vector<ChoiceRole> choice_roles() const = 0;
  /// What the oracle chose, as things.
  virtual Choice oracle_choice(const Scene& scene) const = 0;
  /// The oracle's routine on a choice (any choice: a fixture to pick, the same thing twice are allowed and
  /// fail physically or by the rule).
  virtual Action ground(const Scene& scene, const Choice& choice) const = 0;

  // the regress head: the family's action vector
  virtual int action_dim() const = 0;
  virtual std::vector<float> encode(const Action& action) const = 0;
  /// The inverse of encode; quaternions are renormalised (a predicted one need not be unit length).
  virtual Action decode(const std::vector<float>& values) const = 0;
};

}  // namespace plga::envs
