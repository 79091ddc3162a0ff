#include "harness/experiment.hpp"

#include <algorithm>
#include <set>

#include "config/fields.hpp"
#include "config/participants.hpp"
#include "core/error.hpp"
#include "core/hash.hpp"
#include "core/io.hpp"
#include "envs/registry.hpp"
#include "harness/external.hpp"
#include "lm/embeddings.hpp"
#include "lm/openai.hpp"
#include "lm/wordnet.hpp"

namespace plga::harness {
namespace fs = std::filesystem;

std::string WorkItem::id() const {
  return scenario + (participant.empty() ? "" : "." + participant) + "." + method + ".s" + std::to_string(seed);
}

namespace {

std::uint64_t parse_u64(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  try {
    if (!text.empty() && std::isdigit(static_cast<unsigned char>(text[0]))) {
      const unsigned long long n = std::stoull(text, &used);
      if (used == text.size()) return n;
    }
  } catch (const std::exception&) {
  }
  throw UserError(what + ": '" + text + "' is not a non-negative integer");
}

std::vector<std::uint64_t> checked_seeds(std::vector<std::uint64_t> seeds, const std::string& what) {
  if (seeds.empty())
    throw UserError(what + ": the seed list is empty; give at least one seed (e.g. 3 for seeds 0, 1, 2)");
  std::set<std::uint64_t> seen;
  for (auto s : seeds)
    if (!seen.insert(s).second) throw UserError(what + ": seed " + std::to_string(s) + " is listed twice");
  return seeds;
}

std::vector<std::uint64_t> load_seeds(const YamlView& v) {
  if (v.is_scalar()) {
    const int n = v.as_int();
    if (n < 1 || n > 10000) v.fail("a seed count must be in 1..10000 (seeds 0..n-1), or give a list");
    std::vector<std::uint64_t> seeds(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) seeds[static_cast<std::size_t>(i)] = static_cast<std::uint64_t>(i);
    return seeds;
  }
  std::vector<std::uint64_t> seeds;
  for (const auto& s : v.items()) {
    const int n = s.as_int();
    if (n < 0) s.fail("a seed is a non-negative integer");
    seeds.push_back(static_cast<std::uint64_t>(n));
  }
  return checked_seeds(seeds, v.where() + ": field '" + v.path() + "'");
}

lm::BackendSpec load_lm(const YamlView& v) {
  v.expect_keys({"backend", "model", "base_url", "api_key_env", "timeout", "retries", "cache", "cache_mode"});
  lm::BackendSpec spec;
  spec.backend = v["backend"].as_choice(lm::known_backends());
  for (auto [key, field] :
       {std::pair{"model", &spec.model}, {"base_url", &spec.base_url}, {"api_key_env", &spec.api_key_env}})
    if (auto x = v.get(key)) {
      if (spec.backend != "openai") x->fail("belongs to the openai backend, not '" + spec.backend + "'");
      *field = x->as_string();
    }
  read_fields(spec, v);  // timeout, retries
  if (auto x = v.get("cache"))
    spec.cache = (fs::path(v.file()).parent_path() / x->as_string()).lexically_normal().string();
  if (auto x = v.get("cache_mode")) {
    if (spec.cache.empty()) x->fail("needs 'cache' (a response cache file or directory)");
    spec.cache_mode = lm::parse_cache_mode(x->as_choice({"read_write", "replay", "off"}));
  }
  return spec;
}

void load_train(policy::TrainSettings& t, const YamlView& v) {
  v.expect_keys({"epochs", "batch", "learning_rate", "threads"});
  if (auto x = v.get("epochs")) t.epochs = x->as_int();
  if (auto x = v.get("batch")) t.batch = x->as_int();
  if (auto x = v.get("learning_rate")) t.learning_rate = x->as_double();
  if (auto x = v.get("threads")) t.threads = x->as_int();
  try {
    t.validate();
  } catch (const UserError& e) {
    v.fail(e.what());
  }
}

// the bounded fields of an experiment file (config/fields.hpp)
struct Abstraction {
  abstraction::AbstractionSettings& a;
};
template <class V>
void visit(Abstraction& x, V&& v) {
  v("kappa", x.a.kappa, {0.0, 10.0, "m"});
  v("epsilon", x.a.epsilon, {0.0, 64.0, "bits"});
}

struct Limits {
  Experiment& x;
};
template <class V>
void visit(Limits& l, V&& v) {
  v("workers", l.x.workers, {0, 256, "", false, "0: one per core"});
  v("item_timeout", l.x.item_timeout_s, {0.0, 1e6, "s", false, "0: no limit"});
}

// a name from scenario_dir (ripe -> DIR/ripe.yaml) or a path relative to the experiment file
fs::path scenario_path(const YamlView& v, const fs::path& base, const fs::path& scenario_dir) {
  const std::string text = v.as_string();
  const fs::path path = (text.ends_with(".yaml") ? base / text : scenario_dir / (text + ".yaml")).lexically_normal();
  try {
    if (fs::is_regular_file(path_status(path, "scenario file", "a scenario .yaml file"))) return path;
  } catch (const UserError& e) {
    v.fail(e.what());
  }
  std::vector<std::string> known;
  std::error_code ec;
  if (fs::is_directory(scenario_dir, ec))
    for (auto it = fs::directory_iterator(scenario_dir, ec); !ec && it != fs::directory_iterator(); it.increment(ec))
      if (it->path().extension() == ".yaml") known.push_back(it->path().stem().string());
  std::sort(known.begin(), known.end());
  v.fail(
      "scenario '" + text + "' is not known (no file " + path.string() + ")" +
      did_you_mean(closest_match(text, known)) + "; allowed: " +
      (known.empty() ? "none (scenario_dir " + scenario_dir.string() + " holds no .yaml file)" : join_allowed(known)) +
      ", or a path ending in .yaml");
}

// `external: {NAME: {answers: DIR, description: TEXT}}`; DIR relative to the experiment file
std::vector<ExternalMethod> load_external(const YamlView& v) {
  std::vector<ExternalMethod> out;
  for (const auto& [name, block] : v.entries()) {
    const auto& built_in = abstraction::method_names();
    // a file name as every name here, in lower case as the built-in methods' (and plga_bench's rule)
    const bool valid =
        YamlView::is_name(name) && std::none_of(name.begin(), name.end(), [](char c) { return c >= 'A' && c <= 'Z'; });
    if (!valid)
      block.fail("external method '" + name +
                 "': a name is 1..64 of a-z, 0-9, '-' and '_', starting with a letter or digit");
    if (std::find(built_in.begin(), built_in.end(), name) != built_in.end())
      block.fail("external method '" + name +
                 "' has a built-in method's name; allowed: any other name (built-in: " + join_allowed(built_in) + ")");
    block.expect_keys({"answers", "description"});
    ExternalMethod m;
    m.name = name;
    m.given = block["answers"].as_string();
    if (m.given.empty())
      block["answers"].fail("expected a directory of answers files, relative to the experiment file");
    m.answers = (fs::path(v.file()).parent_path() / m.given).lexically_normal();
    if (auto d = block.get("description")) {
      m.description = d->as_string();
      if (m.description.size() > 200 || m.description.find_first_of("\r\n") != std::string::npos)
        d->fail("a description is one line of at most 200 characters (it heads the method's section of the report)");
    }
    out.push_back(std::move(m));
  }
  return out;
}

std::vector<std::string> participant_names() {
  std::vector<std::string> names;
  for (const auto& p : Participants::standard().all()) names.push_back(p.name);
  return names;
}

}  // namespace

std::vector<std::uint64_t> parse_seeds(const std::string& text, const std::string& what) {
  std::vector<std::uint64_t> seeds;
  if (const auto dash = text.find('-'); dash != std::string::npos) {
    const auto lo = parse_u64(text.substr(0, dash), what), hi = parse_u64(text.substr(dash + 1), what);
    if (hi < lo || hi - lo >= 10000)
      throw UserError(what + ": range '" + text + "' must be LOW-HIGH with at most 10000 seeds");
    for (std::uint64_t k = 0; k <= hi - lo; ++k) seeds.push_back(lo + k);
  } else if (text.find(',') != std::string::npos) {
    std::size_t start = 0;
    while (start <= text.size()) {
      const std::size_t comma = std::min(text.find(',', start), text.size());
      seeds.push_back(parse_u64(text.substr(start, comma - start), what));
      start = comma + 1;
    }
  } else {
    const auto n = parse_u64(text, what);
    if (n > 10000) throw UserError(what + ": a seed count must be in 1..10000");
    for (std::uint64_t s = 0; s < n; ++s) seeds.push_back(s);
  }
  return checked_seeds(seeds, what);
}

// A strict loader: every key of the experiment file in order, then the runs expanded and cross-checked
// (scenarios, methods, participants, overrides) before any work; one function so the order of the
// checks, which decides which message a bad file gets, is in one place.
Experiment load_experiment(const fs::path& file, const ExperimentOverrides& overrides) {
  const YamlView root = YamlView::load_file(file);
  root.expect_keys({"name", "description", "scenario_dir", "lm", "human", "workers", "item_timeout", "seeds", "train",
                    "policy", "abstraction", "external", "runs", "overrides"});
  const Catalog& catalog = Catalog::standard();
  const fs::path base = file.parent_path();
  Experiment x;
  x.file = file;
  x.name = root["name"].as_name();  // it names the results directory
  if (auto d = root.get("description")) x.description = d->as_string();
  if (auto v = root.get("lm")) x.lm = load_lm(*v);
  if (auto v = root.get("human")) x.human = abstraction::parse_human(v->as_choice(abstraction::human_kinds()), "human");
  Limits limits{x};
  read_fields(limits, root);  // workers, item_timeout
  x.seeds = load_seeds(root["seeds"]);
  if (auto v = root.get("train")) load_train(x.train, *v);
  if (auto v = root.get("policy")) {
    v->expect_keys({"head"});
    if (auto h = v->get("head"))
      x.head = static_cast<Head>(std::find(head_names().begin(), head_names().end(), h->as_choice(head_names())) -
                                 head_names().begin());
  }
  if (auto v = root.get("abstraction")) {
    Abstraction fields{x.abstraction};
    load_fields(fields, *v);
  }
  if (overrides.seeds) x.seeds = *overrides.seeds;
  if (overrides.workers) x.workers = *overrides.workers;
  if (x.human == abstraction::HumanKind::tty && x.workers != 1)
    root["human"].fail("a person at the terminal answers one item at a time: set workers: 1 (or --workers 1)");

  // without scenario_dir: the scenarios beside bench/ (the source tree, share/plga-bench), else the installed ones
  // (an experiment file of one's own, anywhere)
  fs::path scenario_dir = base / ".." / "scenarios";
  if (auto v = root.get("scenario_dir")) {
    scenario_dir = base / v->as_string();
    try {
      (void)path_status(scenario_dir, "scenario_dir", "a directory of scenario .yaml files");
    } catch (const UserError& e) {
      v->fail(e.what());
    }
  } else if (std::error_code ec; !fs::is_directory(scenario_dir, ec)) {
    try {
      scenario_dir = scenarios_dir();
    } catch (const UserError&) {  // no installed ones either: a scenario named by its path still loads
    }
  }
  std::map<std::string, YamlView> scenario_overrides;
  if (auto v = root.get("overrides"))
    for (const auto& [name, block] : v->entries()) scenario_overrides.emplace(name, block);

  if (auto v = root.get("external")) x.external = load_external(*v);
  std::vector<std::string> method_names = abstraction::method_names();
  for (const auto& m : x.external) method_names.push_back(m.name);

  const YamlView runs = root["runs"];
  if (runs.items().empty()) runs.fail("expected at least one run (scenarios and methods)");
  std::set<std::string> used_overrides, used_external, seen;
  for (const YamlView& run : runs.items()) {
    run.expect_keys({"scenarios", "methods", "participants"});
    std::vector<std::string> methods;
    const YamlView method_list = run["methods"];
    for (const auto& m : method_list.is_sequence() ? method_list.items() : std::vector<YamlView>{method_list}) {
      methods.push_back(m.as_choice(method_names));
      used_external.insert(methods.back());
    }
    if (methods.empty()) method_list.fail("expected at least one method; allowed: " + join_allowed(method_names));
    const YamlView scenario_list = run["scenarios"];
    const auto scenario_items =
        scenario_list.is_sequence() ? scenario_list.items() : std::vector<YamlView>{scenario_list};
    if (scenario_items.empty()) scenario_list.fail("expected at least one scenario");
    for (const YamlView& entry : scenario_items) {
      const fs::path path = scenario_path(entry, base, scenario_dir);
      const std::string stem = path.stem().string();
      const auto over = scenario_overrides.find(stem);
      ScenarioRun r;
      r.scenario = Scenario::load(path, catalog, over == scenario_overrides.end() ? nullptr : &over->second);
      (void)envs::make_env(r.scenario, catalog);  // its family and rules, before any work
      if (over != scenario_overrides.end()) used_overrides.insert(stem);
      r.methods = methods;
      r.given = entry.as_string();
      if (!seen.insert(r.scenario.name).second)
        entry.fail("scenario '" + r.scenario.name + "' is in two runs; give it one run with all its methods");
      for (std::size_t i = 0; i < methods.size(); ++i)
        for (std::size_t j = 0; j < i; ++j)
          if (methods[i] == methods[j]) method_list.fail("method '" + methods[i] + "' is listed twice");
      if (auto p = run.get("participants")) {
        if (!r.scenario.personal)
          p->fail("scenario '" + r.scenario.name +
                  "' is generic; participants belong to personalised scenarios (give them a run of their own)");
        const auto names = participant_names();
        if (p->is_scalar() && p->as_string() == "all") {
          r.participants = names;
        } else {
          for (const auto& who : p->items()) {
            r.participants.push_back(who.as_choice(names));
            if (std::count(r.participants.begin(), r.participants.end(), r.participants.back()) > 1)
              who.fail("participant '" + r.participants.back() + "' is listed twice");
          }
          if (r.participants.empty()) p->fail("expected at least one participant, or 'all'");
        }
      } else if (r.scenario.personal) {
        r.participants = participant_names();  // every simulated participant, as the paper's user study
      }
      for (const auto& who : r.participants) {
        try {
          (void)for_participant(r.scenario, Participants::standard(), who);
        } catch (const UserError& e) {
          entry.fail("participant '" + who + "': " + e.what());
        }
      }
      x.runs.push_back(std::move(r));
    }
  }
  for (const auto& [name, block] : scenario_overrides)
    if (!used_overrides.count(name)) block.fail("overrides scenario '" + name + "', which no run uses");
  for (const auto& m : x.external)
    if (!used_external.count(m.name))
      root["external"][m.name].fail("external method '" + m.name + "' is in no run's methods");
  if (x.items().empty()) root.fail("the experiment has no work items");
  // names hold no '.', and scenarios, participants, methods and seeds are each unique: so are the IDs
  std::set<std::string> ids;
  for (const auto& item : x.items())
    PLGA_CHECK(ids.insert(item.id()).second, "item ID " + item.id() + " is made twice");
  return x;
}

std::vector<WorkItem> Experiment::items() const {
  std::vector<WorkItem> out;
  for (const ScenarioRun& r : runs) {
    const std::vector<std::string> who = r.participants.empty() ? std::vector<std::string>{""} : r.participants;
    for (const auto& p : who)
      for (const auto& m : r.methods)
        for (auto s : seeds) {
          WorkItem w;
          w.index = out.size();
          w.scenario = r.scenario.name;
          w.family = r.scenario.family;
          w.participant = p;
          w.method = m;
          w.built_in = external_method(m) ? std::nullopt : std::optional(abstraction::parse_method(m));
          w.seed = s;
          out.push_back(w);
        }
  }
  return out;
}

const ExternalMethod* Experiment::external_method(const std::string& method) const {
  for (const auto& m : external)
    if (m.name == method) return &m;
  return nullptr;
}

fs::path Experiment::answers_file(const WorkItem& item) const {
  const ExternalMethod* m = external_method(item.method);
  PLGA_CHECK(m != nullptr, "answers_file of the built-in item " + item.id());
  return m->answers / (item.id() + ".json");
}

Scenario Experiment::scenario_for(const WorkItem& item) const {
  for (const ScenarioRun& r : runs)
    if (r.scenario.name == item.scenario)
      return item.participant.empty() ? r.scenario
                                      : for_participant(r.scenario, Participants::standard(), item.participant);
  throw InternalError("work item " + item.id() + " names a scenario the experiment does not have");
}

namespace {
nlohmann::json train_json(const policy::TrainSettings& t) {
  return {{"epochs", t.epochs}, {"batch", t.batch}, {"learning_rate", t.learning_rate}, {"threads", t.threads}};
}
}  // namespace

nlohmann::json Experiment::item_config(const WorkItem& item) const {
  const Scenario s = scenario_for(item);
  if (!item.built_in) {
    // an external method's result is decided by its answers and the states (and how they are judged)
    return {{"scenario", plga::to_json(s)},
            {"method", item.method},
            {"seed", item.seed},
            {"answers_sha256", answers_digest(answers_file(item), s, item.method, item.seed)},
            {"assets", {{"catalog", file_sha256(Catalog::standard().file())}}}};
  }
  // the files answers come from; the cache, timeouts and retries change how, never what
  nlohmann::json assets = {{"catalog", file_sha256(Catalog::standard().file())},
                           {"prompts", file_sha256(assets_dir() / "prompts" / "plga.yaml")}};
  if (!item.participant.empty())
    assets["participant"] = file_sha256(Participants::standard().get(item.participant).file);
  nlohmann::json model = {
      {"backend", lm.backend}, {"model", lm.model}, {"base_url", lm::url_without_credentials(lm.base_url)}};
  if (lm.backend == "offline") {
    // the offline model's knowledge: answers from another lexicon are other answers
    if (path_exists(lm::Embeddings::standard_path().string() + ".sha256", "vector checksum",
                    "a file made by plga-bench data prepare, or none"))
      model["vectors_sha256"] =
          read_text_file(lm::Embeddings::standard_path().string() + ".sha256", "vector checksum", 4096);
    model["wordnet_sha256"] = lm::WordNet::standard().sha256();
  }
  return {{"scenario", plga::to_json(s)},
          {"method", item.method},
          {"seed", item.seed},
          {"lm", model},
          {"human", abstraction::name_of(human)},
          {"train", train_json(train)},
          {"policy", {{"head", head_names()[static_cast<std::size_t>(head)]}}},
          {"abstraction", {{"kappa", abstraction.kappa}, {"epsilon", abstraction.epsilon}}},
          {"assets", assets}};
}

nlohmann::json Experiment::to_json() const {
  nlohmann::json run_list = nlohmann::json::array(), item_list = nlohmann::json::array();
  for (const ScenarioRun& r : runs) {
    run_list.push_back({{"scenario", r.scenario.name},
                        {"given_as", r.given},
                        {"personal", r.scenario.personal},
                        {"family", r.scenario.family},
                        {"methods", r.methods},
                        {"participants", r.participants},
                        {"scenario_sha256", sha256_hex(plga::to_json(r.scenario).dump())},
                        {"effective", plga::to_json(r.scenario)}});
  }
  for (const WorkItem& w : items())
    item_list.push_back({{"id", w.id()},
                         {"scenario", w.scenario},
                         {"participant", w.participant},
                         {"method", w.method},
                         {"seed", w.seed}});
  nlohmann::json out = {{"name", name},
                        {"description", description},
                        {"file", file.filename().string()},
                        {"lm", lm::to_json(lm)},
                        {"human", abstraction::name_of(human)},
                        {"item_timeout_s", item_timeout_s},
                        {"seeds", seeds},
                        {"train", train_json(train)},
                        {"policy", {{"head", head_names()[static_cast<std::size_t>(head)]}}},
                        {"abstraction", {{"kappa", abstraction.kappa}, {"epsilon", abstraction.epsilon}}},
                        {"runs", run_list},
                        {"items", item_list}};
  // only when there are any: experiment.json stays as it was for the experiments before external methods
  for (const auto& m : external)
    out["external"].push_back({{"name", m.name}, {"answers", m.given}, {"description", m.description}});
  return out;
}

}  // namespace plga::harness
