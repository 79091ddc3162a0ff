#pragma once
// The Human of active PLGA and active LGA: asked for the preference in language, or for the relevant
// features directly. `simulated` answers from a participant file (or, in a generic scenario, with the
// scenario's hidden preference); `tty` is a person at the terminal. What it cost them is counted.
#include <iosfwd>
#include <memory>
#include <string>
#include <vector>

#include "config/participants.hpp"
#include "config/scenario.hpp"

namespace plga::abstraction {

class Human {
 public:
  virtual ~Human() = default;
  virtual std::string name() const = 0;
  /// "What is your preference?" for `command`; the answer in their words.
  virtual std::string preference(const std::string& command) = 0;
  /// The features they tick among the types and textures shown (active LGA).
  virtual RelevantFeatures features(const std::string& command, const std::vector<std::string>& types,
                                    const std::vector<std::string>& textures) = 0;
};

/// Words in a typed answer: the effort of telling a preference.
int words_typed(const std::string& answer);
/// Boxes ticked: each type and each texture once, "any texture" as one box.
int features_ticked(const RelevantFeatures& features);

/// The simulated human of `scenario`: its participant (personalised) or the hidden preference (generic).
std::unique_ptr<Human> simulated_human(const Scenario& scenario, const Participants& participants);
/// A person at the terminal: questions to `out`, answers read from `in`.
std::unique_ptr<Human> tty_human(std::istream& in, std::ostream& out);

/// Who answers the active methods: `simulated` (the participants' files), `tty` (a person at the terminal).
enum class HumanKind { simulated, tty };
/// The names an experiment's `human:` and `--human` take, in HumanKind's order.
const std::vector<std::string>& human_kinds();
const std::string& name_of(HumanKind kind);
/// The kind of that name; a UserError "<where> 'x' is not known (did you mean ...); allowed: ..." otherwise.
HumanKind parse_human(const std::string& name, const std::string& where);
/// The human of that kind for `scenario` (tty: asked on `out`, answering on `in`).
std::unique_ptr<Human> make_human(HumanKind kind, const Scenario& scenario, std::istream& in, std::ostream& out);

}  // namespace plga::abstraction
