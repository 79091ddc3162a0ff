#pragma once
// Pick family: "bring me X". The user suction-picks the object their preference wants (role target) and
// puts it on the goal (role goal). Success: the target, and no other object, ends within the success
// radius of the goal's centre, at rest and down on the table or the goal.
#include "config/catalog.hpp"
#include "envs/common.hpp"

namespace plga::envs {

class PickEnv : public PoseActionEnv {
 public:
  PickEnv(const Scenario& scenario, const Catalog& catalog) : scenario_(scenario), catalog_(catalog) {}
  void validate(const Scenario& scenario) const override;
  Action oracle(const Scene& scene) const override;
  Action language_only(const Scene& scene) const override;
  std::vector<Constant> constants(const Scene& scene) const override;
  std::vector<ChoiceRole> choice_roles() const override;
  Choice oracle_choice(const Scene& scene) const override;
  Action ground(const Scene& scene, const Choice& choice) const override;
  std::string success_rule() const override;
  Episode execute(const Scene& scene, const Action& action) const override;

  /// Judge a finished world state (exposed for tests).
  /// `fixtures[i]`: object i never moves (a sink, a goal pad) and so never counts as put on the goal.
  /// `goal_top`: height of the goal's top, m; the target is "down" within 3 cm of it or of the table.
  static bool judge(const Scene& scene, const std::vector<Pose>& final_poses, const std::vector<double>& bottoms,
                    const std::vector<double>& speeds, const std::vector<bool>& fixtures, double goal_top,
                    double radius, double rest_speed, std::string& outcome);

 private:
  const Scenario& scenario_;
  const Catalog& catalog_;
};

}  // namespace plga::envs
