#pragma once
// Sweep family: "sweep the food into the sink". A spatula pushes the swept bodies (role target; food, or
// a few grains of dust) along a path of waypoints into the goal zone (role goal: a sink or bin opening).
// Everything else is flat scenery the spatula may pass over, except what the preference says to avoid
// (role avoid: hot, sharp, a rug), which it must never touch; contact is checked every physics step.
// The action is the whole path: kPathPoints points for the swept bodies' centre, first to last.
// Success: every swept body ends inside the goal's footprint, nothing avoided was touched, the path is
// no longer than success.path_ratio times the shortest path that respects the preference, and when nothing
// avoided is on the straight way the path keeps within success.straight_deviation of it (a needless detour
// fails).
#include "config/catalog.hpp"
#include "envs/env.hpp"

namespace plga::envs {

class SweepEnv : public Env {
 public:
  static constexpr int kPathPoints = 4;

  SweepEnv(const Scenario& scenario, const Catalog& catalog) : scenario_(scenario), catalog_(catalog) {}
  void validate(const Scenario& scenario) const override;
  /// Straight from the swept bodies to the goal when nothing avoided is in the way, else the shorter of the
  /// two detours that keep the spatula clear of everything avoided (the side follows from the scene).
  Action oracle(const Scene& scene) const override;
  Action language_only(const Scene& scene) const override;
  /// straight (= language_only), and detour: around whatever lies on the straight way, harmful or not.
  std::vector<Constant> constants(const Scene& scene) const override;
  std::vector<ChoiceRole> choice_roles() const override;
  Choice oracle_choice(const Scene& scene) const override;
  /// The shortest route from the chosen swept thing to the chosen goal clear of the things chosen to avoid.
  Action ground(const Scene& scene, const Choice& choice) const override;
  int action_dim() const override { return 2 * kPathPoints; }
  std::vector<float> encode(const Action& action) const override;
  Action decode(const std::vector<float>& values) const override;
  std::string success_rule() const override;
  Episode execute(const Scene& scene, const Action& action) const override;

 private:
  /// The straight path from `from` to `to` if it keeps clear of `avoid` (object indices), else the clear
  /// detours around the first object in the way, shortest first.
  std::vector<Action> paths(const Scene& scene, const Eigen::Vector2d& from, const Eigen::Vector2d& to,
                            const std::vector<int>& avoid) const;
  /// paths() for the scene's own swept bodies, goal and avoided objects.
  std::vector<Action> respectful_paths(const Scene& scene) const;
  const Scenario& scenario_;
  const Catalog& catalog_;
};

}  // namespace plga::envs
