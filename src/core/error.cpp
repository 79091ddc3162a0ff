#include "core/error.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>

namespace plga {

void fail_check(const char* condition, std::string_view message, const char* file, int line) {
  throw InternalError(std::string(file) + ":" + std::to_string(line) + ": check failed (" + condition +
                      "): " + std::string(message));
}

namespace {

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  std::iota(row.begin(), row.end(), std::size_t{0});
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      const std::size_t cost =
          (std::tolower(static_cast<unsigned char>(a[i - 1])) == std::tolower(static_cast<unsigned char>(b[j - 1])))
              ? 0
              : 1;
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + cost});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace

std::string closest_match(std::string_view word, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(2, word.size() / 3) + 1;
  for (const auto& candidate : candidates) {
    const std::size_t d = edit_distance(word, candidate);
    if (d < best_distance) {
      best_distance = d;
      best = candidate;
    }
  }
  return best;
}

std::string did_you_mean(const std::string& hint) { return hint.empty() ? "" : " (did you mean '" + hint + "'?)"; }

std::string join_allowed(const std::vector<std::string>& allowed, std::size_t max_shown) {
  std::string out;
  for (std::size_t i = 0; i < allowed.size() && i < max_shown; ++i) {
    if (i) out += ", ";
    out += allowed[i];
  }
  if (allowed.size() > max_shown) out += ", ... (" + std::to_string(allowed.size() - max_shown) + " more)";
  return out;
}

}  // namespace plga

#if defined(__SANITIZE_ADDRESS__)
// LeakSanitizer's default suppressions, for -DPLGA_SANITIZE=ON builds: Mesa allocates per-context state in
// OSMesaMakeCurrent that it never frees; that is not ours to fix. (error.cpp is linked into every binary.)
extern "C" const char* __lsan_default_suppressions() { return "leak:libOSMesa.so\n"; }
#endif
