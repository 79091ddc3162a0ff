// The regression gate: a finished run's summary against a reference (docs/results.md, "Reference files"),
// and the reference made from a run. A reference is read as strictly as any input: a tolerance of 1e9 or
// -1 would pass or fail everything, and a cell it leaves out would go unchecked.
#include <cmath>
#include <cstdio>
#include <map>
#include <optional>
#include <set>
#include <utility>

#include "core/error.hpp"
#include "core/io.hpp"
#include "core/json.hpp"
#include "harness/run_dir.hpp"
#include "results/results.hpp"

namespace plga::results {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// numbers in text: fixed digits, so the bytes do not depend on the platform's shortest repr
std::string fixed(double v, int digits) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

nlohmann::json make_reference_unchecked(const fs::path& out, double tolerance) {
  if (!(tolerance >= 0 && tolerance <= 1)) throw UserError("--tolerance must be in [0, 1], got " + fixed(tolerance, 4));
  const nlohmann::json summary = read_json_file(out / "summary.json", "summary");
  nlohmann::json cells = nlohmann::json::array();
  double total = 0;
  // at(), not operator[]: a const json's operator[] on a missing key is undefined
  for (const auto& c : summary.at("cells")) {
    cells.push_back(
        {{"scenario", c.at("scenario")}, {"method", c.at("method")}, {"success", c.at("mean")}, {"n", c.at("n")}});
    total += c.at("mean").get<double>();
  }
  const double overall = cells.empty() ? 0.0 : total / static_cast<double>(cells.size());
  return {{"schema_version", harness::kRecordSchemaVersion},
          {"experiment", summary.at("experiment")},
          {"tolerance", tolerance},
          // one flipped trial per cell passes the per-cell tolerance; a broad slide shows in the mean of all cells
          {"overall", {{"success", overall}, {"tolerance", std::min(tolerance, 0.05)}}},
          {"made_from",
           {{"git_revisions", summary.at("context").at("git_revisions")},
            {"hosts", summary.at("context").at("hosts")},
            {"language_models", summary.at("context").at("language_models")}}},
          {"cells", cells}};
}

// a value of the reference for a message: a number as written, a string quoted and cut, else its type
std::string shown(const json& v) {
  if (v.is_number() || v.is_boolean() || v.is_null()) return v.dump();
  if (v.is_structured() && v.empty()) return v.is_array() ? "[]" : "{}";
  if (!v.is_string()) return std::string("a JSON ") + v.type_name();
  const std::string& text = v.get_ref<const std::string&>();
  std::string out;
  std::size_t i = 0;
  while (i < text.size() && out.size() < 40) {
    const std::size_t len = std::max<std::size_t>(1, utf8_sequence_length(text, i));
    out += static_cast<unsigned char>(text[i]) < 0x20 ? std::string(" ") : text.substr(i, len);
    i += len;
  }
  return "'" + out + (i < text.size() ? "...'" : "'");
}

[[noreturn]] void refuse(const fs::path& file, const std::string& field, const json* value,
                         const std::string& allowed) {
  throw UserError("check: " + file.string() + ": field '" + field + "' " +
                  (value ? "is " + shown(*value) : std::string("is missing")) + "; allowed: " + allowed);
}

const json* field(const json& j, const char* key) {
  const auto it = j.find(key);
  return it == j.end() ? nullptr : &*it;
}

double fraction(const fs::path& file, const json* v, const std::string& name) {
  if (!v || !v->is_number() || !(v->get<double>() >= 0.0 && v->get<double>() <= 1.0))
    refuse(file, name, v, "a number in [0, 1]");
  return v->get<double>();
}

struct ReferenceCell {
  std::string scenario, method;
  double success = 0, tolerance = 0;
};

struct Reference {
  std::string experiment;
  std::optional<std::pair<double, double>> overall;  ///< success and tolerance of the mean over all cells
  std::vector<ReferenceCell> cells;
};

// the reference, every field as docs/results.md states it; a UserError names the file and the field
Reference read_reference(const fs::path& file) {
  const json ref = read_json_file(file, "reference");
  if (!ref.is_object())
    throw UserError("check: " + file.string() +
                    " is not a reference (a JSON object); write one with plga-bench check RUN --write-reference FILE");
  Reference r;
  const json* version = field(ref, "schema_version");
  if (!version || !version->is_number_integer() || *version != harness::kRecordSchemaVersion)
    refuse(file, "schema_version", version,
           std::to_string(harness::kRecordSchemaVersion) + " (as plga-bench check --write-reference writes it)");
  const json* experiment = field(ref, "experiment");
  if (!experiment || !experiment->is_string()) refuse(file, "experiment", experiment, "the experiment's name");
  r.experiment = *experiment;
  const double tolerance = fraction(file, field(ref, "tolerance"), "tolerance");
  if (const json* overall = field(ref, "overall")) {
    if (!overall->is_object()) refuse(file, "overall", overall, "an object {success, tolerance}");
    r.overall = {fraction(file, field(*overall, "success"), "overall.success"),
                 fraction(file, field(*overall, "tolerance"), "overall.tolerance")};
  }
  const json* cells = field(ref, "cells");
  const std::string a_cell = "{scenario, method, success, n[, tolerance]}";
  if (!cells || !cells->is_array() || cells->empty()) refuse(file, "cells", cells, "a non-empty list of " + a_cell);
  std::map<std::pair<std::string, std::string>, std::size_t> seen;
  for (std::size_t i = 0; i < cells->size(); ++i) {
    const json& c = (*cells)[i];
    const std::string at = "cells[" + std::to_string(i) + "]";
    if (!c.is_object()) refuse(file, at, &c, "an object " + a_cell);
    ReferenceCell cell;
    for (const auto& [key, into] : {std::pair{"scenario", &cell.scenario}, std::pair{"method", &cell.method}}) {
      const json* v = field(c, key);
      if (!v || !v->is_string()) refuse(file, at + "." + key, v, std::string("the ") + key + "'s name");
      *into = *v;
    }
    cell.success = fraction(file, field(c, "success"), at + ".success");
    const json* own = field(c, "tolerance");
    cell.tolerance = own ? fraction(file, own, at + ".tolerance") : tolerance;
    const json* n = field(c, "n");
    if (!n || !n->is_number_unsigned() || *n == 0) refuse(file, at + ".n", n, "a positive integer (the cell's items)");
    const auto [first, fresh] = seen.emplace(std::pair{cell.scenario, cell.method}, i);
    if (!fresh)
      throw UserError("check: " + file.string() + ": field '" + at + "' is " + cell.scenario + " " + cell.method +
                      " again (as cells[" + std::to_string(first->second) + "]); allowed: each scenario x method once");
    r.cells.push_back(std::move(cell));
  }
  return r;
}

CheckOutcome check_summary(const fs::path& out, const fs::path& reference, bool allow_unchecked) {
  if (!fs::exists(out / "summary.json"))
    throw UserError("check: " + (out / "summary.json").string() + " does not exist; is " + out.string() +
                    " a finished run?");
  const Reference ref = read_reference(reference);
  // a field of the summary missing or of the wrong type throws json's errors, which check_against reports
  const json summary = read_json_file(out / "summary.json", "summary");
  const std::string ran = summary.at("experiment");
  if (ref.experiment != ran)
    throw UserError("check: " + reference.string() + " is a reference for experiment '" + ref.experiment + "', but " +
                    out.string() + " ran '" + ran + "'");
  const json& cells = summary.at("cells");
  CheckOutcome outcome;
  std::vector<std::string>& problems = outcome.problems;
  const auto errors = [&](const json& c, const std::string& cell) {
    if (c.value("errors", 0) > 0)
      problems.push_back(cell + ": " + std::to_string(c.at("errors").get<int>()) +
                         " item(s) failed with an error (see records.jsonl)");
  };
  std::set<std::pair<std::string, std::string>> checked;
  for (const ReferenceCell& want : ref.cells) {
    const std::string cell = want.scenario + " " + want.method;
    checked.emplace(want.scenario, want.method);
    const json* got = nullptr;
    for (const auto& c : cells)
      if (c.at("scenario") == want.scenario && c.at("method") == want.method) got = &c;
    if (!got) {
      problems.push_back(cell + ": missing from the run (the reference expects success " + fixed(want.success, 2) +
                         ")");
      continue;
    }
    const double actual = got->at("mean");
    if (std::abs(actual - want.success) > want.tolerance + 1e-9)
      problems.push_back(cell + ": success " + fixed(actual, 2) + ", reference " + fixed(want.success, 2) + " +- " +
                         fixed(want.tolerance, 2) +
                         (actual < want.success ? " (regression)" : " (better: update the reference)"));
    errors(*got, cell);
  }
  // the run's cells the reference leaves out: each would pass whatever it scored
  std::vector<std::string> unchecked;
  double total = 0;
  for (const auto& c : cells) {
    total += c.at("mean").get<double>();
    const std::string s = c.at("scenario"), m = c.at("method");
    if (checked.count({s, m})) continue;
    unchecked.push_back(s + " " + m);
    errors(c, s + " " + m);
  }
  if (ref.overall && !cells.empty()) {
    const double actual = total / static_cast<double>(cells.size());
    const auto [expected, tolerance] = *ref.overall;
    if (std::abs(actual - expected) > tolerance + 1e-9)
      problems.push_back("overall: mean success over all cells " + fixed(actual, 3) + ", reference " +
                         fixed(expected, 3) + " +- " + fixed(tolerance, 3) +
                         (actual < expected ? " (regression)" : " (better: update the reference)"));
  }
  if (!unchecked.empty()) {
    const std::string line = "the reference does not check " + join_allowed(unchecked, 20) + " (" +
                             std::to_string(unchecked.size()) + " of the run's " + std::to_string(cells.size()) +
                             " cells)";
    if (allow_unchecked)
      outcome.warnings.push_back(line);
    else
      problems.push_back(line + "; --allow-unchecked makes this a warning");
  }
  return outcome;
}

}  // namespace

nlohmann::json make_reference(const fs::path& out, double tolerance) {
  try {
    return make_reference_unchecked(out, tolerance);
  } catch (const json::exception& e) {  // a field missing or of the wrong type in a file plga wrote
    throw UserError("check --write-reference: a file in " + out.string() +
                    " does not have the fields plga-bench writes (" + e.what() + "); rerun the experiment there");
  }
}

CheckOutcome check_against(const fs::path& out, const fs::path& reference, bool allow_unchecked) {
  try {
    return check_summary(out, reference, allow_unchecked);
  } catch (const json::exception& e) {  // a field of the summary missing or of the wrong type
    throw UserError("check: " + reference.string() + " or " + (out / "summary.json").string() +
                    " is not in the shape plga-bench writes (docs/results.md): " + e.what());
  }
}

}  // namespace plga::results
