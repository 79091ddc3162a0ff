#include "results/results.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <sstream>

#include "core/error.hpp"
#include "core/io.hpp"
#include "core/json.hpp"
#include "harness/run_dir.hpp"
#include "results/report.hpp"

namespace plga::results {
using harness::has_error;
using harness::kRecordSchemaVersion;
namespace results_layout = harness::results_layout;
namespace fs = std::filesystem;
using nlohmann::json;

const Cell* Aggregate::cell(const std::string& scenario, const std::string& method) const {
  for (const Cell& c : cells)
    if (c.scenario == scenario && c.method == method) return &c;
  return nullptr;
}

namespace {

// numbers in CSV and text: fixed digits, so the bytes do not depend on the platform's shortest repr
std::string fixed(double v, int digits = 4) {
  if (std::isnan(v)) return "";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

nlohmann::json number(double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); }

std::vector<double> sample(const Cell* c) { return c ? c->rates : std::vector<double>{}; }

void add_test(std::vector<TestRow>& rows, const std::string& family, const std::string& scenario, const std::string& a,
              const std::string& b, const std::vector<double>& xa, const std::vector<double>& xb) {
  TestRow t;
  t.family = family;
  t.scenario = scenario;
  t.a = a;
  t.b = b;
  t.n_a = xa.size();
  t.n_b = xb.size();
  t.mean_a = stats::mean(xa);
  t.mean_b = stats::mean(xb);
  t.test = stats::welch_greater(xa, xb);
  rows.push_back(t);
}

std::vector<std::string> sorted_set(const std::set<std::string>& s) { return {s.begin(), s.end()}; }

// the first top-level field in which two experiment.json differ, "" when they agree
std::string first_difference(const json& a, const json& b) {
  for (const auto& [key, value] : a.items())
    if (!b.contains(key) || b[key] != value) return key;
  for (const auto& [key, value] : b.items())
    if (!a.contains(key)) return key;
  return "";
}

json read_experiment(const fs::path& file) {
  const json e = read_json_file(file, "experiment");
  const harness::FileShape shape{file};
  using T = json::value_t;
  if (!e.is_object()) shape.refuse("it is not a JSON object");
  shape.need(e, "name", T::string);
  const json& items = shape.need(e, "items", T::array);
  const json& runs = shape.need(e, "runs", T::array);
  if (shape.need(e, "seeds", T::array).empty()) shape.refuse("its seed list is empty");
  shape.need(shape.need(e, "abstraction", T::object), "epsilon", T::number_float, "abstraction");
  for (const char* key : {"lm", "human"})
    if (!e.contains(key)) shape.refuse(std::string("it has no '") + key + "'");
  std::set<std::pair<std::string, std::string>> cells;
  for (const auto& run : runs) {
    const std::string scenario = shape.need(run, "scenario", T::string, "a run");
    shape.need(run, "family", T::string, "run " + scenario);
    shape.need(run, "personal", T::boolean, "run " + scenario);
    shape.need(
        shape.need(shape.need(run, "effective", T::object, "run " + scenario), "counts", T::object, "run " + scenario),
        "test_states", T::number_integer, "run " + scenario);
    const json& people = shape.need(run, "participants", T::array, "run " + scenario);
    if (run["personal"].get<bool>() && people.empty())
      shape.refuse("personalised run " + scenario + " has no participants");
    for (const auto& method : shape.need(run, "methods", T::array, "run " + scenario)) {
      if (!method.is_string()) shape.refuse("run " + scenario + " has a method that is not a name");
      cells.emplace(scenario, method.get<std::string>());
    }
  }
  std::set<std::string> ids;
  for (const auto& item : items) {
    const std::string id = shape.need(item, "id", T::string, "an item");
    const bool safe =
        !id.empty() && id.size() <= 200 && id[0] != '.' &&
        id.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789._-") == std::string::npos;
    if (!safe) shape.refuse("item id '" + id.substr(0, 80) + "' is not a file name plga writes");
    if (!ids.insert(id).second) shape.refuse("item id '" + id + "' is listed twice");
    const std::string scenario = shape.need(item, "scenario", T::string, "item " + id);
    const std::string method = shape.need(item, "method", T::string, "item " + id);
    shape.need(item, "seed", T::number_integer, "item " + id);
    shape.need(item, "participant", T::string, "item " + id);
    if (!cells.count({scenario, method})) shape.refuse("item " + id + " belongs to no run");
  }
  return e;
}

// a timing file, with the fields the context reads
json read_timing(const fs::path& file) {
  const json t = read_json_file(file, "timing");
  const harness::FileShape shape{file};
  shape.need(t, "build", json::value_t::object);
  shape.need(t, "seconds", json::value_t::object);
  return t;
}

// a field missing or of the wrong type in a file plga wrote: the file was edited or is not ours
template <class F>
auto translating_json_errors(const fs::path& dir, const char* what, F&& f) {
  try {
    return f();
  } catch (const json::exception& e) {
    throw UserError(std::string(what) + ": a file in " + dir.string() +
                    " does not have the fields plga-bench writes (" + e.what() + "); rerun the experiment there");
  }
}

// Reads the run back in item order (records, timings, runs.jsonl) and builds the cells, the tests and the
// context in one pass; long because the cells' sums, the tests' families and the context share the loop.
Aggregate aggregate_unchecked(const fs::path& out) {
  Aggregate a;
  a.experiment = read_experiment(out / "experiment.json");
  std::vector<std::string> missing;
  for (const auto& item : a.experiment["items"]) {
    const std::string id = item["id"];
    const fs::path record = results_layout::record(out, id);
    if (!fs::exists(record)) {
      missing.push_back(id);
      continue;
    }
    a.records.push_back(harness::ItemRecord::parse(read_json_file(record, "record"), record));
    const fs::path timing = results_layout::timing(out, id);
    a.timings.push_back(fs::exists(timing) ? read_timing(timing) : nlohmann::json(nullptr));
  }
  if (!missing.empty())
    throw UserError(out.string() + " is missing " + std::to_string(missing.size()) + " of " +
                    std::to_string(a.experiment["items"].size()) + " items (first: " + missing.front() +
                    "); run the experiment (or the missing shards) again, or merge the shard directories");

  // cells, in run order
  for (const auto& run : a.experiment["runs"])
    for (const auto& method : run["methods"]) {
      Cell c;
      c.scenario = run["scenario"];
      c.method = method;
      c.family = run["family"];
      c.personal = run["personal"];
      a.cells.push_back(c);
    }
  std::map<std::string, int> test_states;
  for (const auto& run : a.experiment["runs"]) test_states[run["scenario"]] = run["effective"]["counts"]["test_states"];
  const auto& items = a.experiment["items"];
  for (std::size_t i = 0; i < a.records.size(); ++i) {
    const harness::ItemRecord& r = a.records[i];
    Cell* c = const_cast<Cell*>(a.cell(items[i]["scenario"], items[i]["method"]));
    if (!c) throw InternalError("item without a cell: " + items[i]["id"].get<std::string>());
    c->rates.push_back(r.success_rate);
    c->errors += r.error.has_value();
    for (bool success : r.tests) c->successes += success;
    // an item that failed before its tests counts all of them as failed trials, as its rate counts 0
    c->trials += r.error && r.tests.empty() ? test_states.at(c->scenario) : static_cast<int>(r.tests.size());
    if (r.entropy_bits) c->entropies.push_back(*r.entropy_bits);
    if (r.asked_human) {
      ++c->asked;
      c->words.push_back(r.words_typed);
      c->ticks.push_back(r.features_ticked);
    }
  }
  for (Cell& c : a.cells) {
    c.mean = stats::mean(c.rates);
    c.se = stats::standard_error(c.rates);
    c.wilson = stats::wilson(c.successes, c.trials);
  }

  // tests: PLGA > LGA per generic scenario; the personalised comparisons; the entropy gap
  std::vector<double> generic_entropy, personal_entropy;
  for (const auto& run : a.experiment["runs"]) {
    const std::string s = run["scenario"];
    for (const Comparison& c : kComparisons)
      if (c.personal == run["personal"].get<bool>() && a.cell(s, c.a) && a.cell(s, c.b))
        add_test(a.tests, c.family, s, c.a, c.b, sample(a.cell(s, c.a)), sample(a.cell(s, c.b)));
    if (const Cell* p = a.cell(s, "plga"); p && !p->entropies.empty())
      (run["personal"] ? personal_entropy : generic_entropy).push_back(stats::mean(p->entropies));
  }
  // each external method against the built-in ones beside it, one family per pair
  for (const auto& external : a.experiment.value("external", json::array()))
    for (const char* built_in : kExternalComparisons)
      for (const auto& run : a.experiment["runs"]) {
        const std::string s = run["scenario"], x = external["name"];
        if (a.cell(s, x) && a.cell(s, built_in))
          add_test(a.tests, "external: " + x + " > " + built_in, s, x, built_in, sample(a.cell(s, x)),
                   sample(a.cell(s, built_in)));
      }
  if (!generic_entropy.empty() || !personal_entropy.empty())
    add_test(a.tests, "entropy: personalised > generic", "(per-scenario mean, plga)", "personalised", "generic",
             personal_entropy, generic_entropy);
  std::map<std::string, std::vector<std::size_t>> families;
  for (std::size_t i = 0; i < a.tests.size(); ++i) families[a.tests[i].family].push_back(i);
  for (const auto& [family, rows] : families) {
    std::vector<double> p;
    for (auto i : rows) p.push_back(a.tests[i].test.p);
    const std::vector<double> adjusted = stats::holm(p);
    for (std::size_t k = 0; k < rows.size(); ++k) a.tests[rows[k]].p_holm = adjusted[k];
  }

  // context and timing
  std::set<std::string> revisions, builds, renderers, hosts, models;
  std::map<std::string, double> totals;
  std::size_t timed = 0, reused = 0;
  for (const auto& t : a.timings) {
    if (t.is_null()) continue;
    ++timed;
    revisions.insert(t["build"].value("git_revision", "unknown"));
    builds.insert(t["build"].value("build_type", "unknown"));
    if (!t.value("renderer", "").empty()) renderers.insert(t["renderer"]);
    hosts.insert(t.value("host", "unknown"));
    for (const char* s : kStages) totals[s] += t["seconds"].value(s, 0.0);
    reused += t.value("policy_reused", false);
  }
  std::set<int> workers;
  double wall_seconds = 0;
  std::size_t invocations = 0;
  if (fs::exists(out / "runs.jsonl")) {
    std::istringstream lines(read_text_file(out / "runs.jsonl", "run log"));
    for (std::string line; std::getline(lines, line);) {
      const json run = json_too_deep_at(line) == std::string::npos ? json::parse(line, nullptr, false) : json();
      if (!run.is_object() || run.value("ran", 0) == 0) continue;  // a torn line, or a rerun with nothing left
      ++invocations;
      workers.insert(run.value("workers", 0));
      wall_seconds += run.value("wall_seconds", 0.0);
    }
  }
  for (const auto& r : a.records)
    if (r.written.contains("lm")) models.insert(r.backend + "/" + r.model);
  a.timing = {{"items_timed", timed}, {"policies_reused", reused}};
  for (const char* s : kStages)
    a.timing[s] = {{"total_s", totals[s]}, {"mean_s", timed ? totals[s] / static_cast<double>(timed) : 0.0}};
  a.context = {{"schema_version", kRecordSchemaVersion},
               {"experiment", a.experiment["name"]},
               {"git_revisions", sorted_set(revisions)},
               {"build_types", sorted_set(builds)},
               {"renderers", sorted_set(renderers)},
               {"language_models", sorted_set(models)},
               {"lm", a.experiment["lm"]},
               {"human", a.experiment["human"]},
               {"hosts", sorted_set(hosts)},
               {"workers", workers},
               {"invocations", invocations},
               {"wall_seconds", wall_seconds},
               {"item_seconds", totals["total"]},
               {"items", a.records.size()}};
  return a;
}

}  // namespace

Aggregate aggregate(const fs::path& out) {
  return translating_json_errors(out, "results", [&] { return aggregate_unchecked(out); });
}

namespace {
// One column of summary.csv and summary.json: its name, its CSV text (fixed digits) and its JSON value.
struct SummaryColumn {
  const char* name;
  std::string (*csv)(const Cell&);
  nlohmann::json (*json)(const Cell&);
};

double mean_or_nan(const std::vector<double>& v) { return v.empty() ? NAN : stats::mean(v); }

const std::vector<SummaryColumn>& summary_columns() {
  using J = nlohmann::json;
  static const std::vector<SummaryColumn> columns = {
      {"scenario", [](const Cell& c) { return c.scenario; }, [](const Cell& c) { return J(c.scenario); }},
      {"kind", [](const Cell& c) { return std::string(c.personal ? "personalised" : "generic"); },
       [](const Cell& c) { return J(c.personal ? "personalised" : "generic"); }},
      {"family", [](const Cell& c) { return c.family; }, [](const Cell& c) { return J(c.family); }},
      {"method", [](const Cell& c) { return c.method; }, [](const Cell& c) { return J(c.method); }},
      {"n", [](const Cell& c) { return std::to_string(c.rates.size()); },
       [](const Cell& c) { return J(c.rates.size()); }},
      {"errors", [](const Cell& c) { return std::to_string(c.errors); }, [](const Cell& c) { return J(c.errors); }},
      {"trials", [](const Cell& c) { return std::to_string(c.trials); }, [](const Cell& c) { return J(c.trials); }},
      {"successes", [](const Cell& c) { return std::to_string(c.successes); },
       [](const Cell& c) { return J(c.successes); }},
      {"mean", [](const Cell& c) { return fixed(c.mean); }, [](const Cell& c) { return J(c.mean); }},
      {"se", [](const Cell& c) { return fixed(c.se); }, [](const Cell& c) { return J(c.se); }},
      {"wilson_low", [](const Cell& c) { return fixed(c.wilson.low); }, [](const Cell& c) { return J(c.wilson.low); }},
      {"wilson_high", [](const Cell& c) { return fixed(c.wilson.high); },
       [](const Cell& c) { return J(c.wilson.high); }},
      {"entropy_bits", [](const Cell& c) { return fixed(mean_or_nan(c.entropies)); },
       [](const Cell& c) { return number(mean_or_nan(c.entropies)); }},
      {"asked", [](const Cell& c) { return std::to_string(c.asked); }, [](const Cell& c) { return J(c.asked); }},
      {"words_typed", [](const Cell& c) { return fixed(mean_or_nan(c.words), 2); },
       [](const Cell& c) { return number(mean_or_nan(c.words)); }},
      {"features_ticked", [](const Cell& c) { return fixed(mean_or_nan(c.ticks), 2); },
       [](const Cell& c) { return number(mean_or_nan(c.ticks)); }},
  };
  return columns;
}

void write_results_unchecked(const fs::path& out, const Aggregate& a) {
  std::string records, timings;
  for (const auto& r : a.records) records += r.written.dump() + "\n";
  for (const auto& t : a.timings) timings += t.dump() + "\n";
  write_file_atomic(out / "records.jsonl", records);
  write_file_atomic(out / "timing.jsonl", timings);

  // summary.csv and summary.json have the same columns (summary.json adds each cell's per-item rates)
  std::ostringstream csv;
  for (const SummaryColumn& column : summary_columns())
    csv << (&column == &summary_columns()[0] ? "" : ",") << column.name;
  csv << "\n";
  nlohmann::json rows = nlohmann::json::array();
  for (const Cell& c : a.cells) {
    nlohmann::json row = {{"rates", c.rates}};
    for (const SummaryColumn& column : summary_columns()) {
      csv << (&column == &summary_columns()[0] ? "" : ",") << column.csv(c);
      row[column.name] = column.json(c);
    }
    csv << "\n";
    rows.push_back(row);
  }
  write_file_atomic(out / "summary.csv", csv.str());
  write_json_atomic(out / "summary.json", {{"schema_version", kRecordSchemaVersion},
                                           {"experiment", a.experiment["name"]},
                                           {"context", a.context},
                                           {"timing", a.timing},
                                           {"cells", rows}});

  std::ostringstream st;
  st << "family,scenario,a,b,n_a,n_b,mean_a,mean_b,t,df,p,p_holm,note\n";
  for (const TestRow& t : a.tests)
    st << t.family << "," << t.scenario << "," << t.a << "," << t.b << "," << t.n_a << "," << t.n_b << ","
       << fixed(t.mean_a) << "," << fixed(t.mean_b) << "," << fixed(t.test.t) << "," << fixed(t.test.df, 2) << ","
       << fixed(t.test.p, 5) << "," << fixed(t.p_holm, 5) << "," << t.test.note << "\n";
  // effort: what each active method asked of the participants (the paper's user study measured NASA-TLX)
  for (const auto& run : a.experiment["runs"]) {
    const Cell* ap = a.cell(run["scenario"], "active-plga");
    const Cell* al = a.cell(run["scenario"], "active-lga");
    if (!ap || !al) continue;
    st << "effort: active-plga words typed vs active-lga features ticked," << run["scenario"].get<std::string>()
       << ",active-plga,active-lga," << ap->rates.size() << "," << al->rates.size() << ","
       << fixed(ap->words.empty() ? 0.0 : stats::mean(ap->words) * ap->asked / double(ap->rates.size()), 2) << ","
       << fixed(al->ticks.empty() ? 0.0 : stats::mean(al->ticks) * al->asked / double(al->rates.size()), 2) << ",,,,,"
       << "per item; active-plga asked in " << ap->asked << " of " << ap->rates.size() << " items and active-lga in "
       << al->asked << " of " << al->rates.size() << "; different units: no test\n";
  }
  write_file_atomic(out / "stats.csv", st.str());
  write_report(out, a);
}

}  // namespace

void write_results(const fs::path& out, const Aggregate& a) {
  translating_json_errors(out, "results", [&] { write_results_unchecked(out, a); });
}

namespace {
std::size_t merge_unchecked(const std::vector<fs::path>& inputs, const fs::path& out) {
  if (inputs.empty()) throw UserError("merge: give the shard directories to join");
  nlohmann::json experiment;
  fs::path first;
  for (const fs::path& in : inputs) {
    if (!fs::exists(in / "experiment.json"))
      throw UserError("merge: " + in.string() +
                      " has no experiment.json; is it a results directory of plga-bench run?");
    nlohmann::json e = read_experiment(in / "experiment.json");
    if (experiment.is_null()) {
      experiment = e;
      first = in;
    } else if (const std::string key = first_difference(e, experiment); !key.empty()) {
      throw UserError("merge: " + in.string() + " holds experiment '" + e.value("name", "?") + "' whose '" + key +
                      "' differs from " + first.string() + " ('" + experiment.value("name", "?") +
                      "'); only shards of one experiment can be merged");
    }
  }
  ensure_output_dir(out);
  if (fs::exists(out / "experiment.json"))
    if (const std::string key = first_difference(read_json_file(out / "experiment.json", "experiment"), experiment);
        !key.empty())
      throw UserError("merge: " + out.string() + " holds a different experiment (its '" + key +
                      "' differs); give another --out");
  ensure_output_dir(out / "items");
  ensure_output_dir(out / "images");
  write_json_atomic(out / "experiment.json", experiment);
  std::size_t have = 0;
  std::string runs_log;
  for (const auto& item : experiment["items"]) {
    const std::string id = item["id"];
    std::optional<nlohmann::json> chosen;
    for (const fs::path& in : inputs) {
      const fs::path record = results_layout::record(in, id);
      if (!fs::exists(record)) continue;
      nlohmann::json r = harness::ItemRecord::parse(read_json_file(record, "record"), record).written;
      if (chosen && r != *chosen)
        throw UserError("merge: " + id + " has two different records (" + record.string() +
                        " and another input); rerun that item in one place");
      if (!chosen) {
        chosen = r;
        if (fs::equivalent(in, out)) continue;
        write_json_atomic(results_layout::record(out, id), r);
        if (fs::exists(results_layout::timing(in, id)))
          write_json_atomic(results_layout::timing(out, id), read_timing(results_layout::timing(in, id)));
        for (const char* what : {"obs", "input", "action"})
          if (fs::exists(results_layout::image(in, id, what)))
            fs::copy_file(results_layout::image(in, id, what), results_layout::image(out, id, what),
                          fs::copy_options::overwrite_existing);
      }
    }
    have += chosen.has_value();
  }
  // the invocations of every input, each line once, so merging twice counts nothing twice
  std::vector<fs::path> logs = {out};
  logs.insert(logs.end(), inputs.begin(), inputs.end());
  std::set<std::string> seen_lines;
  for (const fs::path& dir : logs) {
    if (!fs::exists(dir / "runs.jsonl")) continue;
    std::istringstream lines(read_text_file(dir / "runs.jsonl", "run log"));
    for (std::string line; std::getline(lines, line);)
      if (!line.empty() && seen_lines.insert(line).second) runs_log += line + "\n";
  }
  if (!runs_log.empty()) write_file_atomic(out / "runs.jsonl", runs_log);
  return have;
}
}  // namespace

std::size_t merge_results(const std::vector<fs::path>& inputs, const fs::path& out) {
  return translating_json_errors(inputs.empty() ? out : inputs.front(), "merge",
                                 [&] { return merge_unchecked(inputs, out); });
}

}  // namespace plga::results
