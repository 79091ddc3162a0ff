#pragma once
// Asking until the reply can be read. As the authors did, an unreadable reply is asked again, at most 10
// times; each re-ask sets a different sampling seed (1, 2, ...) so that a cache never returns the same
// unreadable reply and a sampling backend may answer differently. What it cost is recorded either way.
#include <optional>
#include <string>
#include <vector>

#include "lm/language_model.hpp"
#include "lm/parsers.hpp"

namespace plga::lm {

inline constexpr int kMaxAsks = 10;

struct AskRecord {
  int asks = 0;                         ///< requests sent (1 + re-asks)
  int parse_failures = 0;               ///< replies that could not be read
  std::vector<std::string> cache_keys;  ///< one per ask (empty when no cache)
  Usage usage;                          ///< summed over the asks
  std::string failure;                  ///< "" on success; else why no answer came
  bool unanswered = false;              ///< the backend gave no reply at all (connection, HTTP, timeout)
  std::string last_reply;               ///< the last reply's text, for the record
};

struct YesNo {
  std::optional<bool> answer;
  AskRecord record;
};

struct Preferences {
  std::optional<PreferenceList> list;
  AskRecord record;
};

YesNo ask_yes_no(LanguageModel& model, const Request& request, int max_asks = kMaxAsks);
Preferences ask_preferences(LanguageModel& model, const Request& request, int max_asks = kMaxAsks);

/// The request of re-ask `k` (0 = the original): seed k for k > 0.
Request reask(const Request& request, int k);

}  // namespace plga::lm
