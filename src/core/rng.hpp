#pragma once
// Seeded random numbers. Every random draw in plga goes through an Rng passed in by the caller; there is
// no global generator. The algorithm (xoshiro256**, seeded by splitmix64) and the conversions below are
// written out here rather than taken from <random>, whose distributions differ between standard libraries.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace plga {

class Rng {
 public:
  explicit Rng(std::uint64_t seed);

  /// Next raw 64-bit value.
  std::uint64_t next();
  /// Uniform in [0, 1), 53 bits of precision.
  double uniform();
  /// Uniform in [lo, hi).
  double uniform(double lo, double hi);
  /// Uniform integer in [0, n); n must be positive.
  std::size_t index(std::size_t n);

  /// An independent generator for a named sub-stream, derived from this one's seed (not its position),
  /// so adding draws to one stream never shifts another.
  Rng fork(std::string_view label) const;
  Rng fork(std::uint64_t label) const;

  std::uint64_t seed() const { return seed_; }

 private:
  std::uint64_t seed_;
  std::uint64_t s_[4];
};

/// FNV-1a 64-bit hash of a string, used to turn labels into seeds.
std::uint64_t fnv1a64(std::string_view text, std::uint64_t basis = 0xcbf29ce484222325ULL);

}  // namespace plga
