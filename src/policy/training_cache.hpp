#pragma once
// Trained policies kept by everything that decides their weights: the training data, the settings, the
// seed and the CPU's vector unit (oneDNN picks its kernels by it). Training is deterministic, so two work
// items that train on the same inputs (LGA and PLGA when their masks agree, the ceiling and active LGA,
// which both see the oracle mask) get the same network; the second loads the first's instead of training
// it again, with the bytes a fresh run would have written.
#include <cstdint>
#include <filesystem>
#include <string>

#include "policy/policy.hpp"

namespace plga::policy {

/// SHA-256 over the data (sizes and values), the settings, the seed and the CPU family: the name of the
/// network that Policy::train(data, settings, seed) returns on this machine.
std::string training_key(const Dataset& data, const TrainSettings& settings, std::uint64_t seed);

/// A directory of trained policies, KEY.policy with KEY.json (the training report, written last). Several
/// processes may use one directory: writes are atomic and two that train the same key write the same bytes.
class TrainingCache {
 public:
  explicit TrainingCache(std::filesystem::path dir);

  /// Policy::train(data, settings, seed, report), loaded when an entry for the inputs reads back whole and
  /// trained (and stored) otherwise; `reused` says which. An entry that does not read back (edited, from an
  /// older format) is trained again and replaced; one that cannot be written is only not kept.
  Policy train(const Dataset& data, const TrainSettings& settings, std::uint64_t seed, TrainReport* report,
               bool* reused) const;

 private:
  std::filesystem::path dir_;
};

}  // namespace plga::policy
