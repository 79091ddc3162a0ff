#pragma once
// The action layout a policy outputs, per task family. Pick and place: the paper's 12 numbers, pick
// position (x, y), pick quaternion, place position, place quaternion (rotations about z only). Sweep: the
// whole path, x and y of each of its points (never the first step only, a defect of the original code).
#include <string>
#include <vector>

#include "core/types.hpp"

namespace plga::harness {

/// Numbers in the family's action vector.
int action_dim(const std::string& family);
std::vector<float> encode_action(const std::string& family, const Action& action);
/// The inverse of encode_action; quaternions are renormalised (a predicted one need not be unit length).
Action decode_action(const std::string& family, const std::vector<float>& values);

}  // namespace plga::harness
