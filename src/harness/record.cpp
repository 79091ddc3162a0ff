#include "harness/record.hpp"

#include "core/error.hpp"

namespace plga::harness {
using nlohmann::json;

json RecordHead::to_json() const {
  json out = {
      {"scenario", scenario}, {"participant", participant}, {"family", family}, {"method", method}, {"seed", seed}};
  if (!head.empty()) out["head"] = head;
  if (lm) out["lm"] = {{"backend", lm->first}, {"model", lm->second}};
  return out;
}

namespace {

// the field `key` of `object` with `type` (any number for a float, any integer for an integer); `where`
// names the object in the message
const json& need(const json& object, const char* key, json::value_t type, const std::filesystem::path& file,
                 const std::string& where = "") {
  const bool found = object.is_object() && object.contains(key);
  const json* v = found ? &object[key] : nullptr;
  const bool fits = v && (v->type() == type || (type == json::value_t::number_float && v->is_number()) ||
                          (type == json::value_t::number_integer && v->is_number_integer()));
  if (!fits)
    throw UserError(file.string() + " is not a file written by plga-bench run: " + (where.empty() ? "" : where + " ") +
                    "has no " + json(type).type_name() + " '" + key + "'");
  return *v;
}

}  // namespace

ItemRecord ItemRecord::parse(json record, const std::filesystem::path& file) {
  using T = json::value_t;
  if (!record.is_object())
    throw UserError(file.string() + " is not a file written by plga-bench run: it is not a JSON object");
  ItemRecord r;
  r.scenario = need(record, "scenario", T::string, file);
  r.method = need(record, "method", T::string, file);
  r.success_rate = need(record, "success_rate", T::number_float, file);
  if (record.contains("error") && !record["error"].is_null()) r.error = need(record, "error", T::string, file);
  if (record.contains("item")) r.item = need(record, "item", T::string, file);
  if (record.contains("tests"))  // an item that failed before its tests may have none
    for (const json& t : need(record, "tests", T::array, file))
      r.tests.push_back(need(t, "success", T::boolean, file, "a test").get<bool>());
  if (record.contains("lm")) {
    const json& lm = need(record, "lm", T::object, file);
    r.backend = need(lm, "backend", T::string, file, "lm");
    r.model = need(lm, "model", T::string, file, "lm");
  }
  if (record.contains("abstraction")) {
    const json& ab = need(record, "abstraction", T::object, file);
    if (ab.contains("inference") && ab["inference"].is_object())
      r.entropy_bits = need(ab["inference"], "entropy_bits", T::number_float, file, "abstraction.inference");
    r.asked_human = ab.value("asked_human", false);
    if (r.asked_human) {
      r.words_typed = need(ab, "words_typed", T::number_float, file, "abstraction");
      r.features_ticked = need(ab, "features_ticked", T::number_float, file, "abstraction");
    }
  }
  if (record.contains("constants")) {
    const json& constants = need(record, "constants", T::object, file);
    for (const json& name : need(record, "constant_order", T::array, file)) {
      if (!name.is_string())
        throw UserError(file.string() + " is not a file written by plga-bench run: a constant policy is not named");
      const std::string n = name;
      r.constants.emplace_back(n, need(need(constants, n.c_str(), T::object, file, "constants"), "success_rate",
                                       T::number_float, file, "constant " + n)
                                      .get<double>());
    }
  }
  r.written = std::move(record);
  return r;
}

}  // namespace plga::harness
