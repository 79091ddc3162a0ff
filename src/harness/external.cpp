#include "harness/external.hpp"

#include <chrono>
#include <cmath>

#include "config/catalog.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/io.hpp"
#include "core/json.hpp"
#include "envs/demos.hpp"
#include "envs/registry.hpp"
#include "harness/record.hpp"
#include "perception/observe.hpp"
#include "render/renderer.hpp"

namespace plga::harness {
namespace fs = std::filesystem;
using json = nlohmann::json;

namespace {

constexpr double kMaxActionValue = 10.0;   // the table is 1 m across: anything beyond is not an action
constexpr std::size_t kMaxOutcome = 1000;  // a failure's text from the file, kept in the record

std::string type_of(const json& v) { return v.is_number_integer() ? "int" : v.is_number() ? "float" : v.type_name(); }

// a value from the file, for a message: a string quoted and cut, anything else by its type (never dumped:
// a deeply nested value would exhaust the stack)
std::string shown(const json& v) {
  if (!v.is_string()) return std::string("a JSON ") + v.type_name();
  const std::string& text = v.get_ref<const std::string&>();
  std::string out;
  for (char c : text.substr(0, 64)) out += (c == '\n' || c == '\r') ? ' ' : c;
  return "'" + out + (text.size() > 64 ? "...'" : "'");
}

// at most `bytes` bytes of UTF-8 text, cut at a character boundary
std::string cut_utf8(const std::string& text, std::size_t bytes) {
  if (text.size() <= bytes) return text;
  std::size_t end = bytes;
  while (end > 0 && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) --end;
  return text.substr(0, end) + "...";
}

envs::Choice choice_of(const envs::Env& env, const Scene& scene, const json& answer, const std::string& family) {
  const auto roles = env.choice_roles();
  const std::size_t count = envs::things(scene).size();
  std::vector<std::string> names;
  for (const auto& r : roles) names.push_back(r.name);
  for (const auto& [key, value] : answer.items())
    if (std::find(names.begin(), names.end(), key) == names.end())
      throw UserError("action: role '" + key + "' is not one of the " + family +
                      " family's; allowed: " + join_allowed(names));
  envs::Choice c;
  for (const auto& r : roles) {
    c.chosen.emplace_back();
    if (!answer.contains(r.name)) {
      if (r.one)
        throw UserError("action: role '" + r.name + "' is missing (one thing index, 0.." + std::to_string(count - 1) +
                        ")");
      continue;
    }
    const json& v = answer[r.name];
    if (v.is_array() && r.one) throw UserError("action: role '" + r.name + "' takes one thing index, not a list");
    if (v.is_array() && v.size() > count)
      throw UserError("action: role '" + r.name + "' lists " + std::to_string(v.size()) + " things; the scene has " +
                      std::to_string(count));
    for (const json& item : v.is_array() ? v : json::array({v})) {
      if (!item.is_number_integer())
        throw UserError("action: role '" + r.name + "' must be an int, got " + type_of(item));
      const bool negative = !item.is_number_unsigned() && item.get<std::int64_t>() < 0;
      if (negative || item.get<std::uint64_t>() >= count)
        throw UserError("action: role '" + r.name + "': thing " + item.dump() + " is out of range; allowed: 0.." +
                        std::to_string(count - 1));
      if (std::find(c.chosen.back().begin(), c.chosen.back().end(), item.get<int>()) != c.chosen.back().end())
        throw UserError("action: role '" + r.name + "' lists thing " + item.dump() + " twice");
      c.chosen.back().push_back(item.get<int>());
    }
  }
  return c;
}

std::vector<float> vector_of(const envs::Env& env, const json& answer, const std::string& family) {
  const int dim = env.action_dim();
  if (answer.size() != static_cast<std::size_t>(dim))
    throw UserError(regress_length_message(dim, answer.size(), family));
  std::vector<float> out;
  for (std::size_t i = 0; i < answer.size(); ++i) {
    const json& v = answer[i];
    if (!v.is_number()) throw UserError("action: value " + std::to_string(i) + " must be a number, got " + type_of(v));
    const double x = v.get<double>();
    if (!std::isfinite(x)) throw UserError("action: value " + std::to_string(i) + " is not a finite number");
    if (std::abs(x) > kMaxActionValue)
      throw UserError("action: value " + std::to_string(i) +
                      " is out of range; allowed: -10..10 (m, or a quaternion part)");
    out.push_back(static_cast<float>(x));
  }
  return out;
}

using Clock = std::chrono::steady_clock;
double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

}  // namespace

std::string regress_length_message(int dim, std::size_t got, const std::string& family) {
  return "action: the regress head's vector must have " + std::to_string(dim) + " numbers for the " + family +
         " family, got " + std::to_string(got);
}

Action ground_answer(const envs::Env& env, const Scene& scene, const json& answer, const std::string& family) {
  if (answer.is_object()) return env.ground(scene, choice_of(env, scene, answer, family));
  if (answer.is_array()) return env.decode(vector_of(env, answer, family));
  throw UserError("action must be a dict {role: thing} (choose head) or " + std::to_string(env.action_dim()) +
                  " numbers (regress head), got " + type_of(answer));
}

std::string scenario_sha256(const Scenario& scenario) { return sha256_hex(plga::to_json(scenario).dump()); }

Answers read_answers(const fs::path& file, const Scenario& scenario, const std::string& method, std::uint64_t seed,
                     std::size_t states) {
  const std::string where = file.string();
  if (!path_exists(file, "answers file", "a JSON file written by plga_bench.evaluate or plga_bench.run"))
    throw UserError(where + ": no answers file for this item; write it with plga_bench.evaluate(..., name=\"" + method +
                    "\", out=DIR) or plga_bench.run(..., policies={\"" + method + "\": policy})");
  const std::string text = read_text_file(file, "answers file", kMaxAnswersBytes);
  // the answers are copied and serialised for their digest: their depth is bounded before they are parsed
  if (const std::size_t at = json_too_deep_at(text); at != std::string::npos)
    throw UserError(where + ":" + line_column(text, at) + ": " + json_too_deep_message());
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    throw UserError(where + ": not valid JSON (at byte " + std::to_string(e.byte) +
                    "); an answers file is a JSON object as plga_bench.evaluate writes it");
  }
  if (!j.is_object())
    throw UserError(where + ": not a JSON object (an answers file, as plga_bench.evaluate writes it)");
  auto field = [&](const char* key, bool (json::*is)() const noexcept, const char* what) -> const json& {
    if (!j.contains(key) || !(j[key].*is)()) throw UserError(where + ": field '" + key + "' must be " + what);
    return j[key];
  };
  auto expect = [&](const char* key, const json& got, const std::string& wanted) {
    if (got != wanted)
      throw UserError(where + ": field '" + key + "' is " + shown(got) + ", but this item's is '" + wanted + "'");
  };
  expect("method", field("method", &json::is_string, "the method's name"), method);
  expect("scenario", field("scenario", &json::is_string, "the scenario's name"), scenario.name);
  expect("participant", field("participant", &json::is_string, "the participant's name (\"\" for a generic scenario)"),
         scenario.participant);
  if (field("seed", &json::is_number_unsigned, "a non-negative integer").get<std::uint64_t>() != seed)
    throw UserError(where + ": field 'seed' is " + j["seed"].dump() + ", but this item's is " + std::to_string(seed));
  if (j.contains("split") && j["split"] != "test")
    throw UserError(where + ": field 'split' is " + shown(j["split"]) +
                    "; a run judges the test states (split 'test')");
  if (field("config_sha256", &json::is_string, "the SHA-256 of the scenario's configuration") !=
      scenario_sha256(scenario))
    throw UserError(where + ": field 'config_sha256' is not this item's scenario configuration (" +
                    scenario_sha256(scenario).substr(0, 12) +
                    "...): the answers are for other states; evaluate the policy on the experiment's scenario again");
  const json& tests = field("tests", &json::is_array, "a list with one entry per test state");
  if (tests.size() != states)
    throw UserError(where + ": field 'tests' has " + std::to_string(tests.size()) + " entries; this item has " +
                    std::to_string(states) + " test states");
  Answers out;
  // what the run executes, and only that, decides the digest: not a missing answer's text (which may hold
  // an address that differs per process), nor the file's other fields or formatting
  json canonical = json::array();
  for (std::size_t i = 0; i < tests.size(); ++i) {
    const json& t = tests[i];
    const std::string at = where + ": tests[" + std::to_string(i) + "]";
    if (!t.is_object() || !t.contains("answer"))
      throw UserError(at + " must be an object with 'answer' (the policy's action, or null where it gave none)");
    if (t.contains("outcome") && !t["outcome"].is_string()) throw UserError(at + ": field 'outcome' must be a text");
    Answer a{t["answer"], ""};
    if (a.action.is_null())
      a.why_none = cut_utf8(t.value("outcome", std::string("error: the policy gave no answer")), kMaxOutcome);
    canonical.push_back(a.action);
    out.answers.push_back(std::move(a));
  }
  out.sha256 = sha256_hex(json{
      {"method", method},
      {"scenario", scenario.name},
      {"participant", scenario.participant},
      {"seed", seed},
      {"config_sha256", scenario_sha256(scenario)},
      {"answers", canonical}}.dump());
  return out;
}

std::string answers_digest(const fs::path& file, const Scenario& scenario, const std::string& method,
                           std::uint64_t seed) {
  if (!path_exists(file, "answers file", "a JSON file written by plga_bench.evaluate or plga_bench.run"))
    return "missing";
  try {
    return read_answers(file, scenario, method, seed, envs::test_scenes(scenario, seed).size()).sha256;
  } catch (const std::exception& e) {
    return std::string("unreadable: ") + e.what();
  }
}

TrainEvalResult evaluate_external(const Scenario& scenario, const std::string& method, std::uint64_t seed,
                                  const fs::path& answers) {
  TrainEvalResult r;
  r.record = RecordHead{scenario.name, scenario.participant, scenario.family, method, "external", seed, {}}.to_json();
  r.record["answers"] = {{"file", answers.filename().string()}, {"sha256", "missing"}};
  try {
    const Catalog& catalog = Catalog::standard();
    const auto env = envs::make_env(scenario, catalog);
    auto t = Clock::now();
    const std::vector<Scene> tests = envs::test_scenes(scenario, seed);
    const Answers read = read_answers(answers, scenario, method, seed, tests.size());
    const std::vector<Answer>& given = read.answers;
    r.record["answers"]["sha256"] = read.sha256;
    r.seconds.demos = since(t);
    render::Renderer renderer(catalog, scenario.settings.render, scenario.settings.workspace);
    r.renderer = renderer.gl_description();
    json test_json = json::array();
    int ok = 0;
    for (std::size_t i = 0; i < tests.size(); ++i) {
      t = Clock::now();
      Trial trial;
      trial.scene = tests[i];
      trial.rgb = perception::observe(renderer, tests[i], scenario.settings.workspace).rgb;
      trial.input = trial.rgb;  // what the policy saw is its own; the report shows the observation
      r.seconds.render += since(t);
      t = Clock::now();
      if (given[i].action.is_null()) {
        trial.outcome = given[i].why_none;  // the policy raised or returned nothing: the file says why
      } else {
        try {
          trial.action = ground_answer(*env, tests[i], given[i].action, scenario.family);
          if (given[i].action.is_object()) trial.choice = given[i].action;
          envs::Episode e = env->execute(tests[i], trial.action);
          trial.success = e.success;
          trial.outcome = e.outcome;
          trial.executed = std::move(e.trajectory);
        } catch (const std::exception& e) {  // a malformed answer fails its state, not the item
          trial.outcome = std::string("error: ") + e.what();
        }
      }
      r.seconds.eval += since(t);
      ok += trial.success;
      test_json.push_back(trial_json(trial));
      r.tests.push_back(std::move(trial));
    }
    r.success_rate = tests.empty() ? 0.0 : double(ok) / double(tests.size());
    r.record.update({{"tests", test_json}, {"success_rate", r.success_rate}, {"error", nullptr}});
  } catch (const std::exception& e) {  // a file that does not fit the item: a recorded failure
    r.tests.clear();
    r.error = e.what();
    r.record.update({{"success_rate", 0.0}, {"error", r.error}});
  }
  r.timing = {
      {"demos", r.seconds.demos}, {"render", r.seconds.render}, {"lm", 0.0}, {"train", 0.0}, {"eval", r.seconds.eval}};
  return r;
}

}  // namespace plga::harness
