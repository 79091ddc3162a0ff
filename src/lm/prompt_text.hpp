#pragma once
// Reading the suite's prompts as text (the offline model reads them rather than matching them): lists of
// things, the text between two markers, and the two scenes of a preference prompt.
#include <optional>
#include <string>
#include <vector>

namespace plga::lm {

/// "a, b (x, y), c" -> {"a", "b (x, y)", "c"}: commas inside parentheses do not split; "(none)" is empty.
std::vector<std::string> split_list(const std::string& text);
/// The text after the first `from` up to the next `to` (or the end); "" when `from` is not there.
std::string between(const std::string& text, const std::string& from, const std::string& to);
/// ASCII lower case.
std::string lower(const std::string& text);

/// The preference prompt, read rather than matched: the command is the quoted text after "command", the
/// first scene's list follows "first scene" (after its '-' or ':'), the second's follows "second scene" up
/// to the next blank line or question; `shared` is what both scenes have.
struct Scenes {
  std::string command, shared, first, second;
};
std::optional<Scenes> read_scenes(const std::string& text);

}  // namespace plga::lm
