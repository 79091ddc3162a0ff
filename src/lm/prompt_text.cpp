#include "lm/prompt_text.hpp"

#include <algorithm>
#include <cctype>

namespace plga::lm {

std::vector<std::string> split_list(const std::string& text) {
  std::vector<std::string> out;
  if (text.find("(none)") != std::string::npos) return out;
  std::string item;
  int depth = 0;
  for (char c : text + ",") {
    if (c == '(') ++depth;
    if (c == ')') --depth;
    if (c == ',' && depth == 0) {
      const auto b = item.find_first_not_of(" \n"), e = item.find_last_not_of(" \n");
      if (b != std::string::npos) out.push_back(item.substr(b, e - b + 1));
      item.clear();
    } else {
      item += c;
    }
  }
  return out;
}

std::string between(const std::string& text, const std::string& from, const std::string& to) {
  const auto a = text.find(from);
  if (a == std::string::npos) return "";
  const auto b = text.find(to, a + from.size());
  return text.substr(a + from.size(), b == std::string::npos ? std::string::npos : b - a - from.size());
}

std::string lower(const std::string& text) {
  std::string out;
  for (char c : text) out += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

std::optional<Scenes> read_scenes(const std::string& text) {
  const std::string low = lower(text);
  // the last mentions: the paper's text speaks of "the first scene" before it lists it
  const auto one = low.rfind("first scene"), two = low.rfind("second scene");
  if (one == std::string::npos || two == std::string::npos || two < one) return std::nullopt;
  const auto cmd = low.find("command");
  if (cmd == std::string::npos) return std::nullopt;
  auto list_start = [&](std::size_t at) {
    const auto p = low.find_first_of("-:\n", at);
    return p == std::string::npos ? low.size() : p + 1;
  };
  Scenes s;
  const auto q1 = text.find('"', cmd), q2 = q1 == std::string::npos ? q1 : text.find('"', q1 + 1);
  if (q2 == std::string::npos) return std::nullopt;
  s.command = text.substr(q1 + 1, q2 - q1 - 1);
  const auto a = list_start(one + 11), b = list_start(two + 12);
  s.first = text.substr(a, two > a ? two - a : 0);
  std::size_t end = low.find("\n\n", b);
  for (const std::string question : {"\nwhat ", "\nwhich ", "\nwhy "}) end = std::min(end, low.find(question, b));
  s.second = text.substr(b, end == std::string::npos ? std::string::npos : end - b);
  // what both scenes have: the list after the last "both" before the first scene, up to the line that
  // says how they differ (or the first scene's)
  const auto both = low.rfind("both", one);
  if (both != std::string::npos) {
    const auto from = list_start(both), differ = low.find("differ", from);
    auto to = low.rfind('\n', differ < one ? differ : one);
    if (to == std::string::npos || to < from) to = one;
    if (from < to) s.shared = text.substr(from, to - from);
  }
  return s;
}

}  // namespace plga::lm
