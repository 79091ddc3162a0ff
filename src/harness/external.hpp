#pragma once
// An external method: a policy that runs outside the suite (a user's Python code, or any program) and
// leaves its answers per test state in one answers file per work item (plga_bench.evaluate writes them;
// docs/python.md has the format). The suite executes each answer in Bullet and judges it by the scenario's
// rule, as it does a built-in method's choice: whatever success a file claims, the score is the suite's.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "config/scenario.hpp"
#include "envs/env.hpp"
#include "harness/train_eval.hpp"

namespace plga::harness {

/// Answers files of this size or more are refused unread.
inline constexpr std::size_t kMaxAnswersBytes = 64u << 20;

/// An answer grounded on a scene: the choose head's {role: thing index (or [indices] for a many-things
/// role)} through the family's routine, or the regress head's vector of action_dim numbers decoded.
/// UserError ("action: ...") naming what is wrong: a role, an index out of range, a vector's length.
Action ground_answer(const envs::Env& env, const Scene& scene, const nlohmann::json& answer, const std::string& family);

/// One test state's entry of an answers file: the policy's action, or none and why (it raised, say).
struct Answer {
  nlohmann::json action;  ///< null when the policy gave none
  std::string why_none;
};

/// An answers file as read: one answer per test state, and the SHA-256 of what the run executes (method,
/// scenario, participant, seed, configuration and the actions; not why an answer is missing, nor the file's
/// other fields or formatting).
struct Answers {
  std::vector<Answer> answers;
  std::string sha256;
};

/// The answers of an answers file, one per test state, after checking that the file is for this item:
/// method, scenario, participant, seed, the scenario's configuration (config_sha256) and the number of
/// states. UserError naming the file, the field and what was expected. An `outcome` over 1000 bytes is cut.
Answers read_answers(const std::filesystem::path& file, const Scenario& scenario, const std::string& method,
                     std::uint64_t seed, std::size_t states);

/// Answers::sha256 of an item's answers file; "missing" without one, "unreadable: why" for one that does not
/// fit the item (never throws: it is part of the item's configuration).
std::string answers_digest(const std::filesystem::path& file, const Scenario& scenario, const std::string& method,
                           std::uint64_t seed);

/// "action: the regress head's vector must have DIM numbers for the FAMILY family, got N".
std::string regress_length_message(int dim, std::size_t got, const std::string& family);

/// The SHA-256 of a scenario's configuration, as answers files and plga_bench's spec() carry it.
std::string scenario_sha256(const Scenario& scenario);

/// An external method's work item: the seed's test states observed, each answer executed and judged (an
/// answer that is missing or malformed fails its state, saying why). The record has a built-in method's
/// keys (head "external"; no lm, human or policy); a file that does not fit the item is the item's error.
TrainEvalResult evaluate_external(const Scenario& scenario, const std::string& method, std::uint64_t seed,
                                  const std::filesystem::path& answers);

}  // namespace plga::harness
