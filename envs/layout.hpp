#pragma once
// Drawing a scene from a context: each object's type and texture uniformly from its rule's lists, the slots
// uniformly over every layout that gives each object an allowed slot of its own, then a small position and
// yaw jitter. A rule with a count draws one feature and places that many bodies on a ring around its slot. All draws come from the generator passed in.
#include "config/scenario.hpp"
#include "core/rng.hpp"
#include "core/types.hpp"

namespace plga::envs {

Scene sample_scene(const Scenario& scenario, const ContextSpec& context, Rng& rng);

}  // namespace plga::envs
