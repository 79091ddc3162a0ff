#pragma once
// Algorithm 1 of the paper and its baselines, up to the relevant features (the mask is drawn from them):
//   gcbc         no abstraction (the policy sees RGB and the command)
//   lga          per-candidate questions on the command alone
//   plga         passive: Delta pairs -> preference query -> most likely preference -> questions with it
//   active-plga  as plga, but when the entropy is above epsilon the human is asked for the preference
//   active-lga   the human ticks the relevant features directly (the user-study baseline)
// and, beside them in every report, what bounds a score:
//   floor        policies that ignore the preference (the family's constants: the command-only choice, for
//                sweeps also the detour around whatever is in the way), no training, no language model
//   outline      a learned policy that ignores the preference: the choose head on a mask of the held thing
//                and the goal alone, so it tells the candidates apart by silhouette and place (what outlines
//                decide without the abstraction)
//   ceiling      the oracle mask (the scenario's ground-truth relevant features) on states of the training
//                contexts: the best a mask policy can do in distribution
// With no Delta pair (or no readable preference), PLGA falls back to LGA and says so in the record.
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "abstraction/human.hpp"
#include "abstraction/preference.hpp"
#include "abstraction/relevance.hpp"

namespace plga::abstraction {

enum class Method { gcbc, lga, plga, active_plga, active_lga, floor, outline, ceiling };

/// Everything the CLI, the runner, the results and the report know of a built-in method, one entry each
/// (methods.cpp): a new method is an entry, its enum value and its code in abstract().
struct MethodInfo {
  Method id;
  const char* name;            ///< in experiment files, records and stats.csv: "active-plga"
  const char* label;           ///< the report's column: "active PLGA"
  const char* personal_label;  ///< the column in the personalised table, where it differs ("PLGA (passive)")
  unsigned char colour[3];     ///< its bars in the figures (OpenCV's channel order)
  bool mask;                   ///< its policy sees a mask (GCBC sees RGB and the command; the floor has no policy)
  bool lm;                     ///< it asks the language model
  bool bound;                  ///< the floors and the ceiling: references beside the methods, not methods of the paper
  bool generic;                ///< a column of the report's generic table (all are in the personalised one)
};

/// In Method's order.
const std::vector<MethodInfo>& methods();
const MethodInfo& info(Method method);
/// The entry named `name`, or null (an external method, or none).
const MethodInfo* find_method(const std::string& name);

const std::vector<std::string>& method_names();
std::string name_of(Method method);
/// UserError naming the methods there are.
Method parse_method(const std::string& name);
inline bool uses_mask(Method m) { return info(m).mask; }
inline bool is_bound(Method m) { return info(m).bound; }
inline bool uses_lm(Method m) { return info(m).lm; }

/// What a method may know of one demonstration: its action and what the captioner saw.
struct DemoView {
  Action action;
  FeatureSet features;                                 ///< caption features
  std::vector<std::string> phrases;                    ///< caption phrases for the preference query
  std::vector<std::pair<Feature, PlanarPose>> things;  ///< where each thing lies (choosing the Delta pair)
};

struct AbstractionSettings {
  double kappa = 0.2;    ///< m, Delta: least action distance of a pair
  double epsilon = 1.0;  ///< bits, active PLGA asks above this entropy
};

struct AbstractionRecord {
  std::string method;
  std::vector<DeltaPair> pairs;
  std::optional<Inference> inference;
  bool asked = false;       ///< the human was asked
  std::string answer;       ///< what they said (active PLGA)
  int words_typed = 0;      ///< effort of active PLGA
  int features_ticked = 0;  ///< effort of active LGA
  std::string preference;   ///< what the abstraction was conditioned on ("" = the command alone)
  std::string note;         ///< fall-backs and why
  std::optional<Relevance> lga, plga;
  RelevantFeatures relevant;  ///< the features the mask keeps (unused by gcbc)
};

/// Every Delta pair of the demonstrations under the LGA abstraction `lga`, the one PLGA queries first: the
/// pair whose scenes differ most in the kinds of things they show, then in things, then in the part of the
/// trajectory difference the language-relevant things do not explain (`order_by_unexplained`).
std::vector<DeltaPair> ordered_delta_pairs(const std::vector<DemoView>& demos, const RelevantFeatures& lga,
                                           double kappa);

AbstractionRecord abstract(Method method, const std::string& command, const std::vector<DemoView>& demos,
                           const std::vector<std::string>& types, const std::vector<std::string>& textures,
                           lm::LanguageModel& model, Human* human, const Catalog& catalog,
                           const AbstractionSettings& settings = {});

nlohmann::json to_json(const AbstractionRecord& record);

}  // namespace plga::abstraction
