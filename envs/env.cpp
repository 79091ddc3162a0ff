#include "envs/env.hpp"

#include "core/error.hpp"
#include "envs/pick.hpp"
#include "envs/place.hpp"
#include "envs/sweep.hpp"

namespace plga::envs {

std::unique_ptr<Env> make_env(const Scenario& scenario, const Catalog& catalog) {
  std::unique_ptr<Env> env;
  if (scenario.family == "pick") env = std::make_unique<PickEnv>(scenario, catalog);
  if (scenario.family == "place") env = std::make_unique<PlaceEnv>(scenario, catalog);
  if (scenario.family == "sweep") env = std::make_unique<SweepEnv>(scenario, catalog);
  PLGA_CHECK(env != nullptr, "the loader accepts only families with an env");
  env->validate(scenario);
  return env;
}

}  // namespace plga::envs
