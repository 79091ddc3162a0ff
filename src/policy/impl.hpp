#pragma once
// What a Policy holds: the network and the action standardisation it was trained with (policy.cpp trains
// and runs it, policy_file.cpp saves and loads it).
#include "policy/network.hpp"
#include "policy/policy.hpp"

namespace plga::policy {

struct Policy::Impl {
  internal::Weights weights;
  internal::Normaliser normaliser;
};

}  // namespace plga::policy
