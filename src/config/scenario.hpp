#pragma once
// A scenario file (scenarios/*.yaml), loaded strictly. Everything about a scenario is data: the task
// family, the command, the hidden preference, the ground-truth relevant features, the training contexts and
// the test distribution. Family-specific rules (e.g. a pick scene needs one target and one goal) are
// checked by the family in envs/.
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "config/catalog.hpp"
#include "config/settings.hpp"
#include "core/types.hpp"

namespace plga {

class YamlView;

/// A personalised rule's draw: from the pool's pairs that match the participant's choice (`type:
/// their-choice`: the thing they want or, for a role `avoid`, the thing they avoid) or from the others
/// (`type: not-their-choice`).
enum class PersonalDraw { none, their_choice, not_their_choice };
/// "", "their-choice", "not-their-choice": the words of the scenario files.
const char* name_of(PersonalDraw draw);

/// How one object of a context is drawn: a type, a texture and a slot, each uniformly from its list.
/// In a personalised scenario a rule may instead say `type: their-choice` or `type: not-their-choice`: the
/// (type, texture) pair is then drawn from the scenario's pool, split by the participant's choice.
struct ObjectRule {
  std::string role;                            ///< see known_roles(); what each means is the family's business
  std::vector<std::string> types;              ///< at least one, all in the catalog
  std::vector<std::string> textures;           ///< at least one, all in the catalog
  PersonalDraw personal = PersonalDraw::none;  ///< resolved into `pairs` by for_participant
  std::vector<Feature> pairs;                  ///< when not empty, drawn instead of types x textures
  std::vector<int> slots;                      ///< allowed discrete locations, 1-based
  int count = 1;                               ///< bodies drawn around the slot (a few grains of dust)
  bool on_previous = false;                    ///< stands on the object of the rule before it (no slot of its own)
  double body_radius = 0.0;                    ///< m, footprint radius of the largest type: the cluster spacing
  /// Free placement instead of a slot (slots stays empty): uniformly in a rectangle of the table, m.
  struct Area {
    double x_min = 0, x_max = 0, y_min = 0, y_max = 0;
  };
  std::optional<Area> area;
  /// Free placement on the way between two earlier objects of the context (1-based rule numbers): a fraction
  /// `along` of the way from the first to the second, `across` m to either side (the side drawn too).
  struct Between {
    int from = 0, to = 0;
    double along_min = 0, along_max = 0, across_min = 0, across_max = 0;
  };
  std::optional<Between> between;
  bool free() const { return area.has_value() || between.has_value(); }
  std::string where;  ///< file:line:col of the rule, for later messages
};

struct ContextSpec {
  std::string name;
  std::vector<ObjectRule> objects;
  std::string where;
  /// Every way to give each object an allowed slot of its own (slot numbers, in object order; 0 for an
  /// object placed freely), enumerated once at load; never empty for a loaded scenario.
  std::vector<std::vector<int>> layouts;
};

/// The ground-truth abstraction: relevant types and textures, as the paper lists them and as LGA asks the
/// language model (one question per type, one per texture); a feature is relevant when both are
/// ("all" textures = every texture counts).
struct RelevantFeatures {
  std::vector<std::string> types;
  std::vector<std::string> textures;
  bool all_textures = false;
  bool matches(const std::string& type, const std::string& texture) const;
};

/// One simulated participant's side of a personalised scenario (assets/participants/).
struct ParticipantPreference {
  std::string answer;         ///< the preference in their own words (what active PLGA is told)
  RelevantFeatures features;  ///< what they tick as relevant (active LGA; their ground truth)
  /// What their words single out in the scenario's pool (the target they want, the thing they avoid).
  /// Ticked types and textures combine every type with every texture, so a participant who ticks "red" for
  /// their tomato and "blue" for their plate would otherwise also want a red plate.
  RelevantFeatures choice;
  std::string where;
};

struct Scenario {
  std::filesystem::path file;
  std::string name;
  std::string family;  ///< a family of envs/registry (checked there, at family_where)
  std::string family_where;
  std::string command;                 ///< what the user says
  std::string preference;              ///< the hidden preference, in words (ground truth, never shown to methods)
  std::string shift;                   ///< what the test shifts and why pixels cannot bridge it (docs/scenarios.md)
  RelevantFeatures relevant;           ///< ground truth given the hidden preference (PLGA's target)
  RelevantFeatures language_relevant;  ///< ground truth from the command alone (LGA's target); default:
                                       ///< the relevant types in every texture
  std::vector<ContextSpec> train;      ///< demonstration contexts
  std::vector<ContextSpec> test;       ///< the test distribution
  int demos_per_context = 10;
  int test_states = 5;
  double position_jitter = 0.015;          ///< m, uniform in [-j, j] on x and y around a slot
  double yaw_jitter = 0.5235987755982988;  ///< rad (30 degrees), uniform in [-j, j]
  double success_radius = 0.10;            ///< m, VIMA-Bench's pick/place tolerance
  double path_ratio = 1.25;  ///< sweep: longest allowed path over the shortest one that respects the preference
  double straight_deviation =
      0.05;  ///< sweep, m: how far a path may stray from the straight way when nothing avoided is on it
  /// success fields the file or an override set, with where: a family refuses the ones it has no use for
  std::map<std::string, std::string> success_set;
  Settings settings;
  /// Personalised: the preference comes from a participant; `pool` is what training's preferred and
  /// other objects are drawn from, split by their choice, and `test_pool` what the test's are drawn
  /// from (items their words cover that training never showed). Explicit (type, texture) items, in order.
  bool personal = false;
  FeatureSet pool;
  FeatureSet test_pool;
  /// `swap_textures: true`: a shortcut set against pixels. In the test, what a participant chooses wears a
  /// texture training gave only their other things, and their other things a texture training gave only what
  /// they chose, where the test pool has such items (otherwise the test pool's items as they are).
  bool swap_textures = false;
  std::string participant;  ///< set by for_participant

  /// This personalised scenario as one participant sees it: their features become the ground truth and
  /// their-choice/not-their-choice rules become pairs of the pool. UserError if a context cannot be drawn for them.
  Scenario for_participant(const std::string& who, const ParticipantPreference& theirs) const;

  /// Strictly load a scenario; every problem is a UserError with file:line:col and what is allowed.
  /// `overrides` (an experiment's block, with its own file:line in messages) may set counts, jitter,
  /// success and settings, applied over the file's values before the contexts are laid out.
  static Scenario load(const std::filesystem::path& file, const Catalog& catalog, const YamlView* overrides = nullptr);
  const ContextSpec& context(const std::string& name) const;  ///< train or test; UserError if unknown
};

const std::vector<std::string>& known_roles();

/// A {types, textures} block (types may be `all` with `except: [...]`; textures may be `all`).
RelevantFeatures load_relevant(const YamlView& block, const Catalog& catalog);

/// Bodies of a cluster rule around its slot: offsets on a ring for `count` bodies of `body_radius`.
std::vector<Eigen::Vector2d> cluster_offsets(int count, double body_radius);

/// Every (type, texture) a rule can draw.
std::vector<Feature> drawable(const ObjectRule& rule);

/// The effective scenario, defaults included, as saved with outputs.
nlohmann::json to_json(const Scenario& scenario);

}  // namespace plga
