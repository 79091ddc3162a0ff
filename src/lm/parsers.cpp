#include "lm/parsers.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

#include <nlohmann/json.hpp>

#include "core/error.hpp"

namespace plga::lm {
namespace {

std::string lower(std::string_view s) {
  std::string out(s);
  for (auto& c : out) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return out;
}

// the first word of `s` once markdown, quotes and punctuation are stripped: "**Yes.**" -> "yes"
std::optional<bool> leading_yes_no(std::string_view s) {
  std::size_t i = 0;
  while (i < s.size() && !std::isalpha(static_cast<unsigned char>(s[i]))) ++i;
  std::size_t j = i;
  while (j < s.size() && std::isalpha(static_cast<unsigned char>(s[j]))) ++j;
  const std::string word = lower(s.substr(i, j - i));
  if (word == "yes") return true;
  if (word == "no") return false;
  return std::nullopt;
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r\n");
  if (b == std::string_view::npos) return "";
  const auto e = s.find_last_not_of(" \t\r\n");
  return std::string(s.substr(b, e - b + 1));
}

// Python-style lists use single quotes: turn quoted strings into JSON strings, leave apostrophes in words
std::string python_quotes_to_json(std::string_view s) {
  std::string out;
  bool in_double = false, in_single = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (in_double) {
      out += c;
      if (c == '\\' && i + 1 < s.size())
        out += s[++i];
      else if (c == '"')
        in_double = false;
    } else if (in_single) {
      const bool closes =
          c == '\'' && (i + 1 == s.size() || std::string_view(",] \n\t").find(s[i + 1]) != std::string_view::npos);
      if (closes) {
        out += '"';
        in_single = false;
      } else if (c == '"') {
        out += "\\\"";
      } else {
        out += c;
      }
    } else if (c == '"') {
      out += c;
      in_double = true;
    } else if (c == '\'') {
      out += '"';
      in_single = true;
    } else {
      out += c;
    }
  }
  return out;
}

std::optional<PreferenceList> from_json(const nlohmann::json& j) {
  if (!j.is_array() || j.empty()) return std::nullopt;
  PreferenceList list;
  double sum = 0.0;
  for (const auto& item : j) {
    std::string text;
    double score = 0.0;
    if (item.is_array() && item.size() == 2 && item[0].is_string() && item[1].is_number()) {
      text = item[0].get<std::string>();
      score = item[1].get<double>();
    } else if (item.is_array() && item.size() == 2 && item[0].is_string() && item[1].is_string()) {
      // "0.8" as a string: accepted, it is unambiguous
      try {
        std::size_t used = 0;
        score = std::stod(item[1].get<std::string>(), &used);
        if (used != item[1].get<std::string>().size()) return std::nullopt;
      } catch (const std::exception&) {
        return std::nullopt;
      }
      text = item[0].get<std::string>();
    } else {
      return std::nullopt;
    }
    if (!std::isfinite(score) || score < 0.0 || trim(text).empty()) return std::nullopt;
    list.items.emplace_back(trim(text), score);
    sum += score;
  }
  if (sum <= 0.0) return std::nullopt;
  list.raw_sum = sum;
  list.normalised = std::abs(sum - 1.0) > 1e-6;
  for (auto& [text, score] : list.items) score /= sum;
  return list;
}

}  // namespace

std::optional<bool> parse_final_answer(std::string_view reply) {
  const std::string low = lower(reply);
  const std::string marker = "final answer";
  const auto at = low.rfind(marker);
  if (at != std::string::npos) {
    std::string_view rest = reply.substr(at + marker.size());
    if (auto answer = leading_yes_no(rest)) return answer;
  }
  // no marker: accept a last line that is only yes or no
  std::string text = trim(reply);
  const auto newline = text.find_last_of('\n');
  const std::string last = trim(newline == std::string::npos ? text : text.substr(newline + 1));
  std::string letters;
  for (char c : last)
    if (std::isalpha(static_cast<unsigned char>(c)))
      letters += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (letters == "yes") return true;
  if (letters == "no") return false;
  return std::nullopt;
}

std::optional<PreferenceList> parse_preferences(std::string_view reply) {
  // try every '[' as the start of a list, balanced up to its matching ']', outermost first
  for (std::size_t start = reply.find('['); start != std::string_view::npos; start = reply.find('[', start + 1)) {
    int depth = 0;
    bool in_string = false, single_quote = false;
    char quote = 0;
    std::size_t end = std::string_view::npos;
    for (std::size_t i = start; i < reply.size(); ++i) {
      const char c = reply[i];
      if (in_string) {
        if (c == '\\')
          ++i;
        else if (c == quote)
          in_string = false;
        continue;
      }
      if (c == '"')
        in_string = true, quote = c;
      else if (c == '\'')
        single_quote = true;
      // deeper than a list ([[text, score], ...]) with no single quote before it, which the Python reading
      // could make a string: neither reading of this candidate is a list
      else if (c == '[' && ++depth > 2 && !single_quote)
        break;
      else if (c == ']' && --depth == 0) {
        end = i;
        break;
      }
    }
    if (end == std::string_view::npos) continue;
    const std::string_view candidate = reply.substr(start, end - start + 1);
    for (const std::string& text : {std::string(candidate), python_quotes_to_json(candidate)}) {
      const nlohmann::json j = nlohmann::json::parse(text, nullptr, false);
      if (j.is_discarded()) continue;
      if (auto list = from_json(j)) return list;
    }
  }
  return std::nullopt;
}

std::vector<double> PreferenceList::scores() const {
  std::vector<double> out;
  for (const auto& item : items) out.push_back(item.second);
  return out;
}

double entropy_bits(const std::vector<double>& p) {
  double sum = 0.0, h = 0.0;
  for (double x : p) {
    PLGA_CHECK(x >= 0.0, "probabilities are non-negative");
    sum += x;
    if (x > 0.0) h -= x * std::log2(x);
  }
  PLGA_CHECK(std::abs(sum - 1.0) < 1e-6, "probabilities sum to 1");
  return h;
}

}  // namespace plga::lm
