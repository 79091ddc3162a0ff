#pragma once
// Simulated participants (assets/participants/*.yaml), one file each: for every personalised scenario, the
// preference in their own words (what active PLGA is told when it asks) and the features they would tick
// (what active LGA is given, and their ground truth, as in the paper's user study).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "config/catalog.hpp"
#include "config/scenario.hpp"

namespace plga {

struct Participant {
  std::string name;
  std::filesystem::path file;
  std::string about;                                       ///< who they are, one line, for people reading the files
  std::map<std::string, ParticipantPreference> scenarios;  ///< by scenario name
};

class Participants {
 public:
  /// Every *.yaml of `dir`, strictly, in name order; file:line:col on every problem.
  static Participants load_dir(const std::filesystem::path& dir, const Catalog& catalog);
  /// assets/participants/ with the standard catalog, loaded once.
  static const Participants& standard();

  const std::vector<Participant>& all() const { return people_; }
  /// UserError naming the participants there are when `name` is not one of them.
  const Participant& get(const std::string& name) const;
  /// Their side of `scenario`; UserError when their file has no entry for it.
  const ParticipantPreference& preference(const std::string& name, const Scenario& scenario) const;

 private:
  std::filesystem::path dir_;
  std::vector<Participant> people_;
};

/// The scenario as `participant` sees it. A personalised scenario needs one (empty = the first, in name
/// order); any other scenario refuses one.
Scenario for_participant(const Scenario& scenario, const Participants& participants, const std::string& participant);

}  // namespace plga
