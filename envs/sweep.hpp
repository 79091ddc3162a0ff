#pragma once
// Sweep family: "sweep the food into the sink". A spatula pushes the swept bodies (role target; food, or
// a few grains of dust) along a path of waypoints into the goal zone (role goal: a sink or bin opening).
// Everything else is flat scenery the spatula may pass over, except what the preference says to avoid
// (role avoid: hot, sharp, a rug), which it must never touch; contact is checked every physics step.
// The action is the whole path: kPathPoints points for the swept bodies' centre, first to last.
// Success: every swept body ends inside the goal's footprint, nothing avoided was touched, and the path is
// no longer than success.path_ratio times the shortest path that respects the preference.
#include "config/catalog.hpp"
#include "envs/env.hpp"

namespace plga::envs {

class SweepEnv : public Env {
 public:
  static constexpr int kPathPoints = 4;

  SweepEnv(const Scenario& scenario, const Catalog& catalog) : scenario_(scenario), catalog_(catalog) {}
  void validate(const Scenario& scenario) const override;
  /// Straight from the swept bodies to the goal when nothing avoided is in the way, else a detour that keeps
  /// the spatula clear of everything avoided, on the side away from the robot when that side is clear (one
  /// habit, so that the demonstrations do not split between two equally long detours).
  Action oracle(const Scene& scene) const override;
  /// Length of the shortest path that respects the preference (either side), m.
  double shortest(const Scene& scene) const;
  Action language_only(const Scene& scene) const override;
  std::string success_rule() const override;
  Episode execute(const Scene& scene, const Action& action) const override;

 private:
  /// The straight path if it is clear, else the clear detours, the far side first.
  std::vector<Action> paths(const Scene& scene) const;
  const Scenario& scenario_;
  const Catalog& catalog_;
};

}  // namespace plga::envs
