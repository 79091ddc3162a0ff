#pragma once
// Drawing a scene from a context: each object's type and texture uniformly from its rule's lists, the slots
// uniformly over every layout that gives each object an allowed slot of its own, then a small position and
// yaw jitter. Features and places come from separate generators so that demonstration i of every training
// context can show the same objects in different places: the pairs Delta detection looks for. A rule with a
// count draws one feature and places that many bodies on a ring around its slot; an object `on: previous`
// takes the place of the object before it. Every draw comes from the two generators passed in.
#include <string>

#include "config/scenario.hpp"
#include "core/rng.hpp"
#include "core/types.hpp"

namespace plga::envs {

/// `features` draws each object's (type, texture), `rng` everything else (layout, jitter, yaw); they are two
/// distinct generators. `which` says which scene this is ("seed 3, test state 2", envs::scene_label) for the
/// UserError of a free object that finds no place.
Scene sample_scene(const Scenario& scenario, const ContextSpec& context, Rng& features, Rng& rng,
                   const std::string& which);

}  // namespace plga::envs
