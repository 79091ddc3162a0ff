#pragma once
// Reading language-model replies as they come: a yes/no after "Final answer:", and a preference list
// [["answer", score], ...] somewhere in prose or code fences.
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace plga::lm {

/// yes/no after the last "Final answer" (any case, markdown, punctuation, trailing text); a reply whose last
/// line is just yes or no counts too. nullopt when there is no answer to read.
std::optional<bool> parse_final_answer(std::string_view reply);

struct PreferenceList {
  std::vector<std::pair<std::string, double>> items;  ///< scores sum to 1 (normalised if the reply's did not)
  double raw_sum = 1.0;                               ///< what the reply's scores summed to
  bool normalised = false;                            ///< the scores were rescaled
  std::vector<double> scores() const;
};

/// The first well-formed list of [text, score] pairs in the reply (JSON or Python-style quotes), with
/// non-negative scores of positive sum. nullopt when none is found.
std::optional<PreferenceList> parse_preferences(std::string_view reply);

/// Shannon entropy in bits of a distribution (zeros allowed; must sum to about 1).
double entropy_bits(const std::vector<double>& p);

}  // namespace plga::lm
