#pragma once
// Oracle demonstrations and test states of a scenario, reproducible from one seed. Every demonstration and
// every test state draws from its own sub-stream, so one never shifts another.
#include <cstdint>
#include <string>
#include <vector>

#include "config/scenario.hpp"
#include "envs/env.hpp"

namespace plga::envs {

/// "seed 3, test state 2": which scene of a seed a message is about; `what` is "train demonstration" (the
/// index of demos_per_context x training contexts, as in make_demos), "test state" or "training-like state".
std::string scene_label(std::uint64_t seed, const std::string& what, int index);

/// The demonstration scenes: demos_per_context from each training context, in context order.
std::vector<Scene> demo_scenes(const Scenario& scenario, std::uint64_t seed);
/// The test scenes: test_states drawn from the test contexts, stratified (state i from context (i + seed) mod
/// the number of contexts), from a stream keyed by the scenario's name and participant.
std::vector<Scene> test_scenes(const Scenario& scenario, std::uint64_t seed);
/// In-distribution scenes for the ceiling: test_states fresh states of the training contexts, stratified the
/// same way, from a stream of their own (never a demonstration's).
std::vector<Scene> training_like_scenes(const Scenario& scenario, std::uint64_t seed);
/// Run the oracle on every demonstration scene and execute it physically.
std::vector<Demo> make_demos(const Scenario& scenario, const Env& env, std::uint64_t seed);

}  // namespace plga::envs
