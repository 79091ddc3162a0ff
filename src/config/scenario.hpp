#pragma once
// A scenario file (scenarios/*.yaml), loaded strictly. Everything about a scenario is data: the task
// family, the command, the hidden preference, the ground-truth relevant features, the training contexts and
// the test distribution. Family-specific rules (e.g. a pick scene needs one target and one goal) are
// checked by the family in envs/.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "config/catalog.hpp"
#include "config/settings.hpp"

namespace plga {

/// How one object of a context is drawn: a type, a texture and a slot, each uniformly from its list.
struct ObjectRule {
  std::string role;                   ///< target, goal, other or distractor
  std::vector<std::string> types;     ///< at least one, all in the catalog
  std::vector<std::string> textures;  ///< at least one, all in the catalog
  std::vector<int> slots;             ///< allowed discrete locations, 1-based
  std::string where;                  ///< file:line:col of the rule, for later messages
};

struct ContextSpec {
  std::string name;
  std::vector<ObjectRule> objects;
  std::string where;
  /// Every way to give each object an allowed slot of its own (slot numbers, in object order), enumerated
  /// once at load; never empty for a loaded scenario.
  std::vector<std::vector<int>> layouts;
};

/// The ground-truth abstraction: relevant types and textures ("all" = every texture counts).
struct RelevantFeatures {
  std::vector<std::string> types;
  std::vector<std::string> textures;
  bool all_textures = false;
  bool matches(const std::string& type, const std::string& texture) const;
};

struct Scenario {
  std::filesystem::path file;
  std::string name;
  std::string family;      ///< pick (place and sweep come with their envs)
  std::string command;     ///< what the user says
  std::string preference;  ///< the hidden preference, in words (ground truth, never shown to methods)
  RelevantFeatures relevant;           ///< ground truth given the hidden preference (PLGA's target)
  RelevantFeatures language_relevant;  ///< ground truth from the command alone (LGA's target); default:
                                       ///< the relevant types in every texture
  std::vector<ContextSpec> train;  ///< demonstration contexts
  std::vector<ContextSpec> test;   ///< the test distribution
  int demos_per_context = 10;
  int test_states = 5;
  double position_jitter = 0.015;  ///< m, uniform in [-j, j] on x and y around a slot
  double yaw_jitter = 0.5235987755982988;  ///< rad (30 degrees), uniform in [-j, j]
  double success_radius = 0.10;    ///< m, VIMA-Bench's pick/place tolerance
  Settings settings;

  /// Strictly load a scenario; every problem is a UserError with file:line:col and what is allowed.
  static Scenario load(const std::filesystem::path& file, const Catalog& catalog);
  const ContextSpec& context(const std::string& name) const;  ///< train or test; UserError if unknown
};

/// Families with an env. Shared by the loader and the env factory.
const std::vector<std::string>& known_families();
const std::vector<std::string>& known_roles();

/// The effective scenario, defaults included, as saved with outputs.
nlohmann::json to_json(const Scenario& scenario);

}  // namespace plga
