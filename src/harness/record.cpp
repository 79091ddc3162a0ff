#include "harness/record.hpp"

#include "core/error.hpp"
#include "core/json.hpp"

namespace plga::harness {
using nlohmann::json;

json RecordHead::to_json() const {
  json out = {
      {"scenario", scenario}, {"participant", participant}, {"family", family}, {"method", method}, {"seed", seed}};
  if (!head.empty()) out["head"] = head;
  if (lm) out["lm"] = {{"backend", lm->first}, {"model", lm->second}};
  return out;
}

void FileShape::refuse(const std::string& why) const {
  throw UserError(file.string() + " is not a file written by plga-bench run: " + why);
}

const json& FileShape::need(const json& j, const char* key, json::value_t type, const std::string& where) const {
  const auto kind = [](json::value_t t) {
    return t == json::value_t::number_unsigned || t == json::value_t::number_integer ? json::value_t::number_float : t;
  };
  if (!j.is_object() || !j.contains(key) || kind(j[key].type()) != kind(type))
    refuse((where.empty() ? "" : where + " ") + "has no " + json(type).type_name() + " '" + key + "'");
  return j[key];
}

ItemRecord ItemRecord::parse(json record, const std::filesystem::path& file) {
  using T = json::value_t;
  const FileShape shape{file};
  if (!record.is_object()) shape.refuse("it is not a JSON object");
  // `written` is dumped and compared, both recursive: a value parsed elsewhere is bounded here too
  if (json_deeper_than(record)) shape.refuse(json_too_deep_message());
  ItemRecord r;
  r.scenario = shape.need(record, "scenario", T::string);
  r.method = shape.need(record, "method", T::string);
  r.success_rate = shape.need(record, "success_rate", T::number_float);
  if (record.contains("error") && !record["error"].is_null()) r.error = shape.need(record, "error", T::string);
  if (record.contains("item")) r.item = shape.need(record, "item", T::string);
  if (record.contains("tests"))  // an item that failed before its tests may have none
    for (const json& t : shape.need(record, "tests", T::array))
      r.tests.push_back(shape.need(t, "success", T::boolean, "a test").get<bool>());
  if (record.contains("lm")) {
    const json& lm = shape.need(record, "lm", T::object);
    r.backend = shape.need(lm, "backend", T::string, "lm");
    r.model = shape.need(lm, "model", T::string, "lm");
  }
  if (record.contains("abstraction")) {
    const json& ab = shape.need(record, "abstraction", T::object);
    if (ab.contains("inference") && ab["inference"].is_object())
      r.entropy_bits = shape.need(ab["inference"], "entropy_bits", T::number_float, "abstraction.inference");
    r.asked_human = ab.value("asked_human", false);
    if (r.asked_human) {
      r.words_typed = shape.need(ab, "words_typed", T::number_float, "abstraction");
      r.features_ticked = shape.need(ab, "features_ticked", T::number_float, "abstraction");
    }
  }
  if (record.contains("constants")) {
    const json& constants = shape.need(record, "constants", T::object);
    for (const json& name : shape.need(record, "constant_order", T::array)) {
      if (!name.is_string()) shape.refuse("a constant policy is not named");
      const std::string n = name;
      r.constants.emplace_back(n, shape
                                      .need(shape.need(constants, n.c_str(), T::object, "constants"), "success_rate",
                                            T::number_float, "constant " + n)
                                      .get<double>());
    }
  }
  r.written = std::move(record);
  return r;
}

}  // namespace plga::harness
