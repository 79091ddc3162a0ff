#pragma once
// JSON from outside (language-model replies, answers files, run directories, references, cache lines) has
// its nesting bounded before it is parsed: nlohmann parses without recursion, but its dump, copy and
// comparison recurse once per level, so a value nested 200 000 deep would exhaust the stack.
#include <cstddef>
#include <filesystem>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

namespace plga {

/// The deepest nesting of arrays and objects plga reads: far above what it writes (a record nests about
/// 8 deep) or what a chat-completions reply holds (about 5).
inline constexpr int kMaxJsonDepth = 64;

/// The offset of the bracket that opens level `max_depth + 1` of JSON `text`, npos when none does. Brackets
/// inside strings do not count (a backslash escapes the next byte); a text that is not JSON is scanned the
/// same way, and a closing bracket at level 0 is ignored, so the depth found is never below the parser's.
std::size_t json_too_deep_at(std::string_view text, int max_depth = kMaxJsonDepth);

/// "JSON nested deeper than 64 levels; allowed: at most 64", for messages.
std::string json_too_deep_message(int max_depth = kMaxJsonDepth);

/// Whether a parsed value nests deeper than `max_depth` (walked without recursion).
bool json_deeper_than(const nlohmann::json& value, int max_depth = kMaxJsonDepth);

/// `text` parsed once its depth is checked: a UserError "WHAT:L:C: JSON nested deeper than 64 levels;
/// allowed: at most 64" when it nests deeper, a discarded value (is_discarded()) when it is not JSON.
nlohmann::json parse_json(std::string_view text, const std::string& what, int max_depth = kMaxJsonDepth);

/// The JSON file at `path` (read_text_file's bounds, parse_json's depth): a UserError "PATH is not valid
/// JSON (WHAT)" when it does not parse, "WHAT 'PATH':L:C: JSON nested deeper ..." when it nests too deep.
nlohmann::json read_json_file(const std::filesystem::path& path, const std::string& what);

}  // namespace plga
