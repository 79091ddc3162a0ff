#include "config/range.hpp"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "core/error.hpp"

namespace plga {
std::string number_text(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, x == std::floor(x) && std::fabs(x) < 1e15 ? "%.0f" : "%g", x);
  return buf;
}

std::string Range::text(bool integer) const {
  // appended piece by piece: g++ 12 warns falsely (-Wrestrict) on a chain that starts from a literal
  std::string out = integer ? number_text(lo) + ".." : std::string(open_below ? "(" : "[") + number_text(lo) + ", ";
  out += number_text(hi);
  if (!integer) out += "]";
  if (*unit) out.append(" ").append(unit);
  if (*note) out.append(" (").append(note).append(")");
  return out;
}

std::string out_of_range(const Range& range, bool integer, const std::string& got) {
  return "must be in " + range.text(integer) + (got.empty() ? "" : ", got " + got);
}

double parse_number(const std::string& text, const Range& range, bool integer, const std::string& what) {
  try {
    if (text.empty() || std::isspace(static_cast<unsigned char>(text[0]))) throw std::invalid_argument(text);
    std::size_t used = 0;
    const double x = integer ? static_cast<double>(std::stoll(text, &used)) : std::stod(text, &used);
    if (used == text.size() && std::isfinite(x) && range.contains(x)) return x;
  } catch (const std::exception&) {  // not a number, or beyond any range
  }
  throw UserError(what + " " + out_of_range(range, integer, "'" + text + "'"));
}

}  // namespace plga
