#pragma once
// The paper's two prompts (assets/prompts/plga.yaml) and the requests built from them.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "lm/language_model.hpp"

namespace plga::lm {

/// The preference query: features both scenes share and those each has alone.
struct PreferenceQuery {
  std::string rule;  ///< the command
  std::vector<std::string> intersection, scene1_only, scene2_only;
};

/// The abstraction query: may the target have this type (or colour), given the command (and preference)?
struct AbstractionQuery {
  std::string rule;
  std::optional<std::string> preference;  ///< set for PLGA, empty for LGA
  bool about_type = true;                 ///< object type, or object color
  std::string candidate;
  std::vector<std::string> object_list, object_colors;
  std::string group() const { return about_type ? "object type" : "object color"; }
};

class PromptTemplates {
 public:
  /// Load strictly; a slot the code does not know, or a missing template, is a UserError naming the file.
  static PromptTemplates load(const std::filesystem::path& file);
  static const PromptTemplates& standard();  ///< assets/prompts/plga.yaml

  /// "paper-1+3f2a9c1e": the file's version and the start of the SHA-256 of all template text.
  const std::string& version() const { return version_; }
  Request preference_request(const PreferenceQuery& query) const;
  Request abstraction_request(const AbstractionQuery& query) const;

 private:
  std::string version_;
  std::map<std::string, std::string> text_;  // "preference.system", "abstraction.user", ...
};

/// What an abstraction prompt asks, read back from its user message (the paper's wording). Backends that
/// answer from the text (offline, oracle) share this one reader.
struct AbstractionQuestion {
  std::string rule;
  std::optional<std::string> preference;
  bool about_type = true;
  std::string candidate;
};
std::optional<AbstractionQuestion> read_abstraction_question(const std::string& user_text);

/// Replace every {slot} of `text`; a slot without a value is an InternalError (the code fills them all).
std::string fill_slots(const std::string& text, const std::map<std::string, std::string>& values);

/// "a, b, c", or "(none)" for an empty list.
std::string list_text(const std::vector<std::string>& items);

}  // namespace plga::lm
