#pragma once
// The task families, in one table: a new family is its own files plus one line in registry.cpp. Nothing
// else compares family names.
#include <memory>
#include <string>
#include <vector>

#include "config/catalog.hpp"
#include "envs/env.hpp"

namespace plga::envs {

struct Family {
  std::string name;
  std::unique_ptr<Env> (*make)(const Scenario& scenario, const Catalog& catalog);
  std::vector<std::string> success_fields;  ///< the `success:` fields its rule reads
};

const std::vector<Family>& families();
std::vector<std::string> family_names();

/// The env of the scenario's family, validated against the scenario. UserError at the scenario's
/// `family:` for an unknown family, and at a `success:` field the family has no use for.
std::unique_ptr<Env> make_env(const Scenario& scenario, const Catalog& catalog);

}  // namespace plga::envs
