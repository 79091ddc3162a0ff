#include "envs/registry.hpp"

#include <algorithm>

#include "core/error.hpp"
#include "envs/pick.hpp"
#include "envs/place.hpp"
#include "envs/sweep.hpp"

namespace plga::envs {
namespace {

template <class E>
std::unique_ptr<Env> make(const Scenario& scenario, const Catalog& catalog) {
  return std::make_unique<E>(scenario, catalog);
}

}  // namespace

const std::vector<Family>& families() {
  static const std::vector<Family> table = {
      {"pick", make<PickEnv>, {"radius"}},
      {"place", make<PlaceEnv>, {"radius"}},
      {"sweep", make<SweepEnv>, {"radius", "path_ratio", "straight_deviation"}},
  };
  return table;
}

std::vector<std::string> family_names() {
  std::vector<std::string> names;
  for (const auto& f : families()) names.push_back(f.name);
  return names;
}

std::unique_ptr<Env> make_env(const Scenario& scenario, const Catalog& catalog) {
  const auto& all = families();
  const auto f = std::find_if(all.begin(), all.end(), [&](const Family& x) { return x.name == scenario.family; });
  if (f == all.end())
    throw UserError(scenario.family_where + ": field 'family': family '" + scenario.family + "' is not known" +
                    did_you_mean(closest_match(scenario.family, family_names())) +
                    "; allowed: " + join_allowed(family_names()));
  for (const auto& [field, where] : scenario.success_set)
    if (std::find(f->success_fields.begin(), f->success_fields.end(), field) == f->success_fields.end())
      throw UserError(where + ": field 'success." + field + "' is no rule of the " + f->name + " family; it reads " +
                      join_allowed(f->success_fields));
  std::unique_ptr<Env> env = f->make(scenario, catalog);
  env->validate(scenario);
  return env;
}

}  // namespace plga::envs
