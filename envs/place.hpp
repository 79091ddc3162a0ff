#pragma once
// Place family: "put down my mug". The robot holds an object (role held; it waits at its own slot and the
// episode begins by taking it, which is not the policy's choice) and must put it down on or in a target
// the preference allows (role target, one or more; role other: surfaces it does not allow). The action
// has the pick family's layout: the pick pose (where the held object is) and the place pose.
// Success: the held object rests on or inside an allowed target, its centre within the success radius of
// the target's centre.
#include "config/catalog.hpp"
#include "envs/common.hpp"

namespace plga::envs {

class PlaceEnv : public PoseActionEnv {
 public:
  PlaceEnv(const Scenario& scenario, const Catalog& catalog) : scenario_(scenario), catalog_(catalog) {}
  void validate(const Scenario& scenario) const override;
  /// The allowed target nearest to the held object.
  Action oracle(const Scene& scene) const override;
  Action language_only(const Scene& scene) const override;
  std::vector<Constant> constants(const Scene& scene) const override;
  std::vector<ChoiceRole> choice_roles() const override;
  Choice oracle_choice(const Scene& scene) const override;
  Action ground(const Scene& scene, const Choice& choice) const override;
  std::string success_rule() const override;
  Episode execute(const Scene& scene, const Action& action) const override;

 private:
  const Scenario& scenario_;
  const Catalog& catalog_;
};

}  // namespace plga::envs
