#include "core/json.hpp"

#include <utility>
#include <vector>

#include "core/error.hpp"
#include "core/io.hpp"

namespace plga {

std::size_t json_too_deep_at(std::string_view text, int max_depth) {
  int depth = 0;
  bool in_string = false;
  for (std::size_t i = 0; i < text.size(); ++i) {
    const char c = text[i];
    if (in_string) {
      if (c == '\\')
        ++i;
      else if (c == '"')
        in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      if (++depth > max_depth) return i;
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return std::string_view::npos;
}

std::string json_too_deep_message(int max_depth) {
  const std::string n = std::to_string(max_depth);
  return "JSON nested deeper than " + n + " levels; allowed: at most " + n;
}

bool json_deeper_than(const nlohmann::json& value, int max_depth) {
  std::vector<std::pair<const nlohmann::json*, int>> open;
  if (value.is_structured()) open.emplace_back(&value, 1);
  while (!open.empty()) {
    const auto [node, depth] = open.back();
    open.pop_back();
    if (depth > max_depth) return true;
    for (const auto& child : *node)
      if (child.is_structured()) open.emplace_back(&child, depth + 1);
  }
  return false;
}

nlohmann::json parse_json(std::string_view text, const std::string& what, int max_depth) {
  if (const std::size_t at = json_too_deep_at(text, max_depth); at != std::string_view::npos)
    throw UserError(what + ":" + line_column(text, at) + ": " + json_too_deep_message(max_depth));
  return nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
}

nlohmann::json read_json_file(const std::filesystem::path& path, const std::string& what) {
  nlohmann::json j = parse_json(read_text_file(path, what), what + " '" + path.string() + "'");
  if (j.is_discarded()) throw UserError(path.string() + " is not valid JSON (" + what + ")");
  return j;
}

}  // namespace plga
