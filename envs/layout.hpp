#pragma once
// Drawing a scene from a context: types, textures and slots uniformly from the rule's lists, each object on
// its own slot, with a small position and yaw jitter. All draws come from the generator passed in.
#include "config/scenario.hpp"
#include "core/rng.hpp"
#include "core/types.hpp"

namespace plga::envs {

Scene sample_scene(const Scenario& scenario, const ContextSpec& context, Rng& rng);

}  // namespace plga::envs
