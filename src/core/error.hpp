#pragma once
// Three tiers of errors: assert() for internal invariants in debug builds, PLGA_CHECK for conditions that
// must never happen (always on), and UserError for bad input, whose message names the file, line, field,
// value and what is allowed. The CLI turns a UserError into one line on stderr and exit status 2.
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace plga {

/// Bad input from a user: a file, a flag, a reply. The message is complete and meant to be shown as is.
class UserError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A language model that gave no reply (refused connection, HTTP error, timeout). The work item becomes a
/// recorded failure, retried by --retry-failed: numbers computed without a model are no result. Its
/// message starts with kLmUnavailable, which the runner looks for in the records of its workers.
inline constexpr std::string_view kLmUnavailable = "language model unavailable: ";
class LmUnavailable : public std::runtime_error {
 public:
  explicit LmUnavailable(const std::string& why) : std::runtime_error(std::string(kLmUnavailable) + why) {}
};

/// A broken internal invariant: a bug in plga, not in the input.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

[[noreturn]] void fail_check(const char* condition, std::string_view message, const char* file, int line);

/// The closest candidate to `word` by edit distance, or "" when none is close enough to suggest.
std::string closest_match(std::string_view word, const std::vector<std::string>& candidates);

/// " (did you mean 'x'?)" for a closest match `hint` from closest_match(), "" when there is none.
std::string did_you_mean(const std::string& hint);

/// "a, b, c" for a list of allowed values; long lists are cut with a count of the rest.
std::string join_allowed(const std::vector<std::string>& allowed, std::size_t max_shown = 60);

}  // namespace plga

#define PLGA_CHECK(cond, message)                                          \
  do {                                                                     \
    if (!(cond)) ::plga::fail_check(#cond, (message), __FILE__, __LINE__); \
  } while (false)
