#include "results/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "abstraction/methods.hpp"
#include "core/error.hpp"
#include "core/io.hpp"
#include "harness/run_dir.hpp"
#include "render/image_io.hpp"
#include "results/document.hpp"
#include "results/figures.hpp"
#include "results/results.hpp"

namespace plga::results {
namespace results_layout = harness::results_layout;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

std::string num(double v, int digits = 2) {
  if (std::isnan(v)) return "n/a";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string p_text(double p) {
  if (std::isnan(p)) return "n/a";
  return p < 0.0001 ? "<0.0001" : num(p, 4);
}

// the external methods of the run, in the experiment file's order
std::vector<std::string> external_names(const Aggregate& a) {
  std::vector<std::string> out;
  for (const auto& m : a.experiment.value("external", json::array())) out.push_back(m["name"]);
  return out;
}

cv::Scalar method_color(const std::string& m, const std::vector<std::string>& external) {
  if (const abstraction::MethodInfo* info = abstraction::find_method(m))
    return {double(info->colour[0]), double(info->colour[1]), double(info->colour[2])};
  static const cv::Scalar palette[] = {{0, 114, 178}, {240, 228, 66}, {120, 60, 160}, {140, 90, 40}, {20, 20, 20}};
  const auto at = static_cast<std::size_t>(std::find(external.begin(), external.end(), m) - external.begin());
  return palette[at % std::size(palette)];
}

// the built-in methods a results table has a column for, in the table's order of methods.cpp (the bounds
// frame them: floor first, ceiling last)
std::vector<const abstraction::MethodInfo*> table_methods(bool personal) {
  std::vector<const abstraction::MethodInfo*> out;
  for (const auto& m : abstraction::methods())
    if (!m.bound && (personal || m.generic)) out.push_back(&m);
  return out;
}

std::string cell_text(const Cell* c) {
  if (!c) return "";
  return num(c->mean) + " ± " + num(c->se) + " [" + num(c->wilson.low) + ", " + num(c->wilson.high) + "]" +
         (c->errors ? " (" + std::to_string(c->errors) + " errors)" : "");
}

const TestRow* find_test(const Aggregate& a, const std::string& family, const std::string& scenario) {
  for (const TestRow& t : a.tests)
    if (t.family == family && t.scenario == scenario) return &t;
  return nullptr;
}

std::string mark_of(const TestRow* t) {
  if (!t || !t->test.testable) return "";
  if (t->p_holm < 0.05) return "**";
  return t->test.p < 0.05 ? "*" : "";
}

// two images one above the other, the narrower padded with white on the right
cv::Mat stacked(const cv::Mat& top, const cv::Mat& bottom) {
  const int width = std::max(top.cols, bottom.cols);
  cv::Mat out(top.rows + bottom.rows, width, CV_8UC3, figures::kWhite);
  top.copyTo(out(cv::Rect(0, 0, top.cols, top.rows)));
  bottom.copyTo(out(cv::Rect(0, top.rows, bottom.cols, bottom.rows)));
  return out;
}

void write_chart(const fs::path& file, const figures::BarChart& chart) {
  render::write_png(file, figures::draw_bar_chart(chart));
}

// one bar group per scenario with a bar per method; significance of the test family on `marked`
figures::BarChart success_chart(const Aggregate& a, bool personal, const std::string& title) {
  figures::BarChart chart;
  chart.title = title;
  chart.y_label = "test success";
  std::vector<std::string> methods, known = abstraction::method_names();
  const std::vector<std::string> external = external_names(a);
  known.insert(known.end(), external.begin(), external.end());
  for (const auto& m : known)
    for (const Cell& c : a.cells)
      if (c.personal == personal && c.method == m) {
        methods.push_back(m);
        break;
      }
  for (const auto& m : methods) chart.series.push_back({m, method_color(m, external)});
  for (const auto& run : a.experiment["runs"]) {
    if (run["personal"] != personal) continue;
    figures::BarGroup g;
    g.label = run["scenario"];
    for (const auto& m : methods) {
      const Cell* c = a.cell(g.label, m);
      figures::Bar bar;
      bar.present = c != nullptr;
      if (c) {
        bar.value = c->mean;
        bar.error = c->se;
      }
      const std::string marked = personal ? "active-plga" : "plga";
      if (m == marked) bar.mark = mark_of(find_test(a, personal ? kActiveOverLga : kPlgaOverLga, g.label));
      g.bars.push_back(bar);
    }
    chart.groups.push_back(g);
  }
  chart.footnote = std::string("mean +- standard error over items; ") +
                   (personal ? "active PLGA > LGA" : "PLGA > LGA") +
                   ", one-sided Welch: * p < 0.05, ** also after Holm";
  return chart;
}

// The report's document, built section by section (write_report calls them in order): each section is a
// member function appending headings, paragraphs, tables and images to `doc`.
struct ReportWriter {
  const fs::path& out;
  const Aggregate& a;
  json paper;
  std::string name;
  std::vector<std::string> externals;
  bool any_generic = false, any_personal = false;
  std::vector<Block> doc;

  ReportWriter(const fs::path& out_dir, const Aggregate& aggregate);
  void heading(const std::string& t, int level = 2) { doc.push_back({Block::heading, level, t, {}, ""}); }
  void para(const std::string& t) { doc.push_back({Block::paragraph, 0, t, {}, ""}); }
  void table(std::vector<std::vector<std::string>> rows) { doc.push_back({Block::table, 0, "", std::move(rows), ""}); }
  void image(const std::string& file, const std::string& caption) {
    doc.push_back({Block::image, 0, caption, {}, file});
  }

  void introduction();
  void claims();
  void generic_claims(std::vector<std::vector<std::string>>& rows) const;
  void personalised_claims(std::vector<std::vector<std::string>>& rows) const;
  void warnings();
  void generic_scenarios();
  void personalised_scenarios();
  void effort();
  void external_methods();
  void floors_and_ceilings();
  void entropy();
  void panels();
  void failures_timing_context();
};

// holds: as often as the paper; partly: at least half as often; otherwise it does not hold
std::string verdict(int ours, int of, int paper_k) {
  if (of == 0) return std::string("not run");
  if (ours >= paper_k) return std::string("holds");
  return 2 * ours >= paper_k && ours > 0 ? std::string("partly") : std::string("does not hold");
}

ReportWriter::ReportWriter(const fs::path& out_dir, const Aggregate& aggregate)
    : out(out_dir),
      a(aggregate),
      paper(json::parse(read_text_file(assets_dir() / "paper" / "results.json", "the paper's numbers"))),
      name(a.experiment["name"]),
      externals(external_names(a)) {
  for (const Cell& c : a.cells) (c.personal ? any_personal : any_generic) = true;
}

// title, description and how to read the numbers
void ReportWriter::introduction() {
  heading("plga-bench results: " + name, 1);
  if (!a.experiment.value("description", "").empty()) para(a.experiment["description"]);
  para(
      "Success is the mean over items (scenario x method x seed, and participant for the personalised scenarios) of "
      "the "
      "share of test states solved; ± is the standard error as in the paper (std/sqrt(n), n = items); brackets give "
      "the 95% Wilson interval over all test trials. p values are one-sided Welch t-tests, with Holm's correction "
      "within each family of tests beside them (the paper corrected nothing). Paper: " +
      paper["source"].get<std::string>() + ".");
}

// the paper's claims, each with this run's count and a verdict
void ReportWriter::claims() {
  // rows and verdicts
  heading("Claims");
  std::vector<std::vector<std::string>> rows = {{"claim", "this run", "paper", "verdict"}};
  generic_claims(rows);
  personalised_claims(rows);
  if (const TestRow* t = find_test(a, "entropy: personalised > generic", "(per-scenario mean, plga)")) {
    const bool holds = t->test.testable && t->test.p < 0.05;
    rows.push_back({"LM preference entropy higher on personalised than generic scenarios",
                    num(t->mean_a) + " vs " + num(t->mean_b) + " bits, one-sided Welch p " + p_text(t->test.p),
                    "1.38 vs 0.89 bits, t(10) = -3.49, p 0.0057 (Student)",
                    t->test.testable ? (holds ? "holds" : "does not hold") : "not testable"});
  }
  table(rows);
}

// PLGA against LGA and GCBC over the generic scenarios the paper reports
void ReportWriter::generic_claims(std::vector<std::vector<std::string>>& rows) const {
  if (any_generic) {
    int n = 0, paper_sig = 0, higher = 0, sig = 0, sig_holm = 0, testable = 0, over_gcbc = 0, lga_over_gcbc = 0;
    std::string untestable;
    for (const auto& [s, numbers] : paper["generic"].items()) {
      const Cell *p = a.cell(s, "plga"), *l = a.cell(s, "lga"), *g = a.cell(s, "gcbc");
      if (!p || !l) continue;
      ++n;
      paper_sig += numbers["p_plga_gt_lga"].get<double>() < 0.05;
      if (const TestRow* t = find_test(a, kPlgaOverLga, s); t && !t->test.testable) untestable = t->test.note;
      higher += p->mean > l->mean;
      if (const TestRow* t = find_test(a, kPlgaOverLga, s); t && t->test.testable) {
        ++testable;
        sig += t->test.p < 0.05;
        sig_holm += t->p_holm < 0.05;
      }
      if (g) {
        over_gcbc += p->mean > g->mean;
        lga_over_gcbc += l->mean > g->mean;
      }
    }
    const std::string of = " of " + std::to_string(n);
    rows.push_back({"PLGA > LGA in mean success (generic)", std::to_string(higher) + of, std::to_string(n) + of,
                    verdict(higher, n, n)});
    rows.push_back({"PLGA > LGA significant, p < 0.05 (generic)",
                    std::to_string(sig) + of + " (" + std::to_string(sig_holm) + " after Holm; " +
                        std::to_string(testable) + " testable)",
                    std::to_string(paper_sig) + of,
                    testable ? verdict(sig, n, paper_sig) : "not testable: " + untestable});
    rows.push_back({"PLGA > GCBC in mean success (generic)", std::to_string(over_gcbc) + of, std::to_string(n) + of,
                    verdict(over_gcbc, n, n)});
    rows.push_back({"LGA > GCBC in mean success (generic)", std::to_string(lga_over_gcbc) + of, std::to_string(n) + of,
                    verdict(lga_over_gcbc, n, n)});
  }
}

// active PLGA against LGA and passive PLGA over the personalised scenarios
void ReportWriter::personalised_claims(std::vector<std::vector<std::string>>& rows) const {
  if (any_personal) {
    int n = 0, sig = 0, testable = 0, over_passive = 0;
    std::string untestable;
    for (const auto& [s, numbers] : paper["personalised"].items()) {
      const Cell *ap = a.cell(s, "active-plga"), *pp = a.cell(s, "plga");
      if (!ap) continue;
      ++n;
      if (pp) over_passive += ap->mean > pp->mean;
      if (const TestRow* t = find_test(a, kActiveOverLga, s); t && t->test.testable) {
        ++testable;
        sig += t->test.p < 0.05;
      } else if (t) {
        untestable = t->test.note;
      }
    }
    const std::string of = " of " + std::to_string(n);
    rows.push_back({"active PLGA > LGA significant, p < 0.05 (personalised)",
                    std::to_string(sig) + of + " (" + std::to_string(testable) + " testable)", std::to_string(n) + of,
                    testable ? verdict(sig, n, n) : "not testable: " + untestable});
    rows.push_back({"active PLGA > passive PLGA in mean success (personalised)", std::to_string(over_passive) + of,
                    std::to_string(n) + of, verdict(over_passive, n, n)});
  }
}

// failed items, mixed builds, pooled participants
void ReportWriter::warnings() {
  int errors = 0;
  for (const Cell& c : a.cells) errors += c.errors;
  if (errors)
    para("Warning: " + std::to_string(errors) +
         " items failed with an error and count as 0 success in everything above "
         "(listed under Failed items; plga-bench run --retry-failed reruns them).");
  if (a.context["git_revisions"].size() > 1)
    para("Warning: the items were made by " + std::to_string(a.context["git_revisions"].size()) +
         " builds (git revisions " + a.context["git_revisions"].dump() +
         "): a rerun resumed a directory with a newer build.");
  if (any_personal)
    para(
        "The personalised cells pool participants and seeds (n = participants x seeds), treating the seeds of one "
        "participant as independent; their standard errors and p values are therefore on the optimistic side.");
}

// the generic table (a column per method, the paper beside) and its chart
void ReportWriter::generic_scenarios() {
  if (any_generic) {
    heading("Generic scenarios");
    std::vector<std::vector<std::string>> rows = {{"scenario", "floor"}};
    for (const auto* m : table_methods(false)) rows[0].push_back(m->label);
    for (const auto& x : externals) rows[0].push_back(x);
    for (const char* c : {"ceiling", "p PLGA > LGA (Holm)", "paper GCBC / LGA / PLGA", "paper p"}) rows[0].push_back(c);
    for (const auto& run : a.experiment["runs"]) {
      if (run["personal"]) continue;
      const std::string s = run["scenario"];
      const TestRow* t = find_test(a, kPlgaOverLga, s);
      const json* pn = paper["generic"].contains(s) ? &paper["generic"][s] : nullptr;
      std::vector<std::string> row = {s, cell_text(a.cell(s, "floor"))};
      for (const auto* m : table_methods(false)) row.push_back(cell_text(a.cell(s, m->name)));
      for (const auto& x : externals) row.push_back(cell_text(a.cell(s, x)));
      for (std::string c :
           {cell_text(a.cell(s, "ceiling")),
            t ? (t->test.testable ? p_text(t->test.p) + " (" + p_text(t->p_holm) + ")" : t->test.note) : "",
            pn ? num((*pn)["gcbc"]) + " / " + num((*pn)["lga"]) + " / " + num((*pn)["plga"]) : "",
            pn ? p_text((*pn)["p_plga_gt_lga"]) : ""})
        row.push_back(c);
      rows.push_back(row);
    }
    table(rows);
    write_chart(out / "figures" / "success_generic.png",
                success_chart(a, false, name + ": success on the generic scenarios"));
    image("figures/success_generic.png", "Success on the generic scenarios (mean ± SE)");
  }
}

// the personalised table and its chart
void ReportWriter::personalised_scenarios() {
  if (any_personal) {
    heading("Personalised scenarios");
    std::vector<std::vector<std::string>> rows = {{"scenario", "floor"}};
    for (const auto* m : table_methods(true)) rows[0].push_back(m->personal_label);
    for (const auto& x : externals) rows[0].push_back(x);
    for (const char* c : {"ceiling", "p active PLGA > LGA (Holm)", "p active > passive PLGA (Holm)",
                          "paper active / passive / LGA / GCBC", "paper p"})
      rows[0].push_back(c);
    for (const auto& run : a.experiment["runs"]) {
      if (!run["personal"]) continue;
      const std::string s = run["scenario"];
      auto p_of = [&](const std::string& family) {
        const TestRow* t = find_test(a, family, s);
        return t ? (t->test.testable ? p_text(t->test.p) + " (" + p_text(t->p_holm) + ")" : t->test.note)
                 : std::string();
      };
      const json* pn = paper["personalised"].contains(s) ? &paper["personalised"][s] : nullptr;
      const std::size_t people = run["participants"].size();
      std::vector<std::string> row = {
          s + " (" + std::to_string(people) + (people == 1 ? " participant)" : " participants)"),
          cell_text(a.cell(s, "floor"))};
      for (const auto* m : table_methods(true)) row.push_back(cell_text(a.cell(s, m->name)));
      for (const auto& x : externals) row.push_back(cell_text(a.cell(s, x)));
      for (std::string c : {cell_text(a.cell(s, "ceiling")), p_of(kActiveOverLga), p_of(kActiveOverPassive),
                            pn ? num((*pn)["active-plga"]) + " / " + num((*pn)["plga"]) + " / " + num((*pn)["lga"]) +
                                     " / " + num((*pn)["gcbc"])
                               : "",
                            pn ? p_text((*pn)["p_active_plga_gt_lga"]) : ""})
        row.push_back(c);
      rows.push_back(row);
    }
    table(rows);
    write_chart(out / "figures" / "success_personalised.png",
                success_chart(a, true, name + ": success on the personalised scenarios"));
    image("figures/success_personalised.png", "Success on the personalised scenarios (mean ± SE)");
  }
}

// what active PLGA and active LGA asked of the participants
void ReportWriter::effort() {
  if (any_personal) {
    heading("Effort of the participants", 3);
    std::vector<std::vector<std::string>> rows = {
        {"scenario", "active PLGA asked", "words typed when asked", "active LGA asked", "features ticked"}};
    for (const auto& run : a.experiment["runs"]) {
      const Cell *ap = a.cell(run["scenario"], "active-plga"), *al = a.cell(run["scenario"], "active-lga");
      if (!run["personal"] || !ap || !al) continue;
      rows.push_back({run["scenario"], std::to_string(ap->asked) + " of " + std::to_string(ap->rates.size()),
                      ap->words.empty() ? "n/a" : num(stats::mean(ap->words), 1),
                      std::to_string(al->asked) + " of " + std::to_string(al->rates.size()),
                      al->ticks.empty() ? "n/a" : num(stats::mean(al->ticks), 1)});
    }
    table(rows);
    para(
        "Active PLGA asks only when the entropy exceeds epsilon and takes one sentence; active LGA asks every time and "
        "has "
        "the participant tick every relevant feature. The paper measured the difference in a user study (" +
        paper["effort"].get<std::string>() +
        "); simulated participants cannot fill in a questionnaire, so this run reports the work asked of them "
        "instead.");
  }
}

// each external method beside the built-in ones: its score and the one-sided tests against them
void ReportWriter::external_methods() {
  // each external method beside the built-in ones: its score and the one-sided tests against them
  if (!externals.empty()) {
    heading("External methods");
    para(
        "Methods that ran outside the suite: their answers files were executed in Bullet and judged by each scenario's "
        "rule, like the built-in methods' choices, between the floor and the ceiling where the run has them. p: "
        "one-sided "
        "Welch, the method > the built-in one, with Holm's correction over the scenarios of each pair.");
    for (const auto& m : a.experiment["external"]) {
      const std::string x = m["name"];
      heading(x + (m.value("description", "").empty() ? "" : ": " + m["description"].get<std::string>()), 3);
      std::vector<std::vector<std::string>> rows = {{"scenario", "floor", x, "ceiling"}};
      for (const char* b : kExternalComparisons) rows[0].push_back("p > " + std::string(b) + " (Holm)");
      for (const auto& run : a.experiment["runs"]) {
        const std::string s = run["scenario"];
        if (!a.cell(s, x)) continue;
        std::vector<std::string> row = {s, cell_text(a.cell(s, "floor")), cell_text(a.cell(s, x)),
                                        cell_text(a.cell(s, "ceiling"))};
        for (const char* b : kExternalComparisons) {
          const TestRow* t = find_test(a, "external: " + x + " > " + b, s);
          row.push_back(!t ? "" : t->test.testable ? p_text(t->test.p) + " (" + p_text(t->p_holm) + ")" : t->test.note);
        }
        rows.push_back(row);
      }
      table(rows);
    }
  }
}

// what bounds every score: policies that ignore the preference, and the oracle mask in distribution
void ReportWriter::floors_and_ceilings() {
  // what bounds every score: policies that ignore the preference, and the oracle mask in distribution
  {
    std::map<std::string, std::map<std::string, std::vector<double>>> constants;  // scenario -> constant -> rates
    std::vector<std::string> order;
    for (const auto& r : a.records) {
      if (r.method != "floor") continue;
      for (const auto& [constant, rate] : r.constants) {
        constants[r.scenario][constant].push_back(rate);
        if (std::find(order.begin(), order.end(), constant) == order.end()) order.push_back(constant);
      }
    }
    const bool bounded = std::any_of(a.cells.begin(), a.cells.end(),
                                     [](const Cell& c) { return c.method == "floor" || c.method == "ceiling"; });
    if (bounded) {
      heading("Floors and ceilings");
      para(
          "A floor is a policy that ignores the preference: the choice the command alone allows (for pick and place "
          "the "
          "nearest and the farthest candidate, for sweeps the straight way) and, for sweeps, the detour around "
          "whatever "
          "lies on the way. The floor column above is the first of them. The ceiling is a mask policy given the oracle "
          "mask (the scenario's ground-truth relevant features), tested on fresh states of the training contexts: the "
          "best a method can do in distribution. A score means something only between the two. The outline floor, "
          "where the run has it, is learned: the choose head trained on a mask of the held thing and the goal "
          "alone, so that it tells the candidates apart by silhouette and place; it shows what outlines decide "
          "without any abstraction.");
      const bool outlines =
          std::any_of(a.cells.begin(), a.cells.end(), [](const Cell& c) { return c.method == "outline"; });
      std::vector<std::vector<std::string>> rows = {{"scenario"}};
      for (const auto& constant : order) rows[0].push_back(constant);
      if (outlines) rows[0].push_back("outline (learned)");
      rows[0].push_back("ceiling (in distribution)");
      for (const auto& run : a.experiment["runs"]) {
        const std::string s = run["scenario"];
        std::vector<std::string> row = {s};
        for (const auto& constant : order) {
          const auto it = constants.find(s);
          const bool has = it != constants.end() && it->second.count(constant);
          row.push_back(has ? num(stats::mean(it->second.at(constant))) : "");
        }
        if (outlines) row.push_back(cell_text(a.cell(s, "outline")));
        row.push_back(cell_text(a.cell(s, "ceiling")));
        rows.push_back(row);
      }
      table(rows);
    }
  }
}

// the entropy of the preference inference per scenario, and its test
void ReportWriter::entropy() {
  // entropy
  {
    heading("Entropy of the preference inference");
    figures::BarChart chart;
    chart.title = name + ": entropy of the language model's preference distribution (PLGA)";
    chart.y_label = "entropy (bits)";
    chart.series = {{"generic", {86, 180, 233}}, {"personalised", {213, 94, 0}}};
    double top = 2.0;
    std::vector<std::vector<std::string>> rows = {
        {"scenario", "kind", "mean entropy (bits)", "items with a Delta pair"}};
    for (const auto& run : a.experiment["runs"]) {
      const Cell* p = a.cell(run["scenario"], "plga");
      if (!p) continue;
      const bool personal = run["personal"];
      const double e = p->entropies.empty() ? NAN : stats::mean(p->entropies);
      rows.push_back({run["scenario"], personal ? "personalised" : "generic", num(e),
                      std::to_string(p->entropies.size()) + " of " + std::to_string(p->rates.size())});
      figures::BarGroup g;
      g.label = run["scenario"];
      figures::Bar bar;
      bar.present = !std::isnan(e);
      bar.value = bar.present ? e : 0;
      bar.error = stats::standard_error(p->entropies);
      if (bar.present) top = std::max(top, e + bar.error);
      figures::Bar none;
      none.present = false;
      g.bars = personal ? std::vector<figures::Bar>{none, bar} : std::vector<figures::Bar>{bar, none};
      chart.groups.push_back(g);
    }
    chart.y_max = std::ceil(top * 2.0) / 2.0;
    chart.y_tick = 0.5;
    chart.reference_line = a.experiment["abstraction"]["epsilon"].get<double>();
    chart.reference_label = "epsilon";
    chart.footnote = "mean +- standard error over the PLGA items that found a Delta pair";
    table(rows);
    if (const TestRow* t = find_test(a, "entropy: personalised > generic", "(per-scenario mean, plga)"))
      para("Personalised > generic, one-sided Welch over per-scenario means: t = " + num(t->test.t) + ", df = " +
           num(t->test.df, 1) + ", p = " + p_text(t->test.p) + (t->test.testable ? "" : " (" + t->test.note + ")") +
           ". Paper: t(10) = -3.49, p = 0.0057 (1.38 vs 0.89 bits).");
    if (!chart.groups.empty()) {
      write_chart(out / "figures" / "entropy.png", chart);
      image("figures/entropy.png", "Entropy per scenario, with the threshold epsilon");
    }
  }
}

// one panel per scenario: what each method kept, and what it did
void ReportWriter::panels() {
  // one panel per scenario: what LGA and PLGA kept, and what they did
  heading("Per-scenario panels");
  para(
      "Test state 0 of the first seed (and first participant): the observation, each mask-based method's policy input, "
      "and "
      "each method's executed action (circle: pick, cross: place, line: the effector's path).");
  for (const auto& run : a.experiment["runs"]) {
    const std::string s = run["scenario"];
    std::vector<figures::Tile> inputs, actions;
    for (const auto& item : a.experiment["items"]) {
      if (item["scenario"] != s || item["seed"] != a.experiment["seeds"][0]) continue;
      if (run["personal"] && item["participant"] != run["participants"][0]) continue;
      const std::string id = item["id"], method = item["method"];
      const fs::path obs = results_layout::image(out, id, "obs");
      if (!fs::exists(obs)) continue;
      if (inputs.empty()) inputs.push_back({render::read_png(obs), "observation"});
      const auto& built_in = abstraction::method_names();
      const bool mask = std::find(built_in.begin(), built_in.end(), method) != built_in.end() &&
                        abstraction::uses_mask(abstraction::parse_method(method));
      if (mask) inputs.push_back({render::read_png(results_layout::image(out, id, "input")), method + " mask"});
      actions.push_back({render::read_png(results_layout::image(out, id, "action")), method + " action"});
    }
    if (inputs.empty()) continue;
    const std::string file = "figures/panel_" + s + ".png";
    const std::string title = s + (run["personal"] ? " (" + run["participants"][0].get<std::string>() + ")" : "");
    render::write_png(out / file, stacked(figures::draw_panel(title, inputs, 1), figures::draw_panel("", actions, 1)));
    image(file, s);
  }
}

// failed items, wall time per stage, the run context
void ReportWriter::failures_timing_context() {
  std::vector<std::vector<std::string>> failures = {{"item", "error"}};
  for (const auto& r : a.records)
    if (r.error) failures.push_back({r.item, *r.error});
  heading("Failed items");
  if (failures.size() == 1)
    para("None: every item ran to the end.");
  else
    table(failures);

  heading("Wall time per stage");
  std::vector<std::vector<std::string>> times = {{"stage", "total (s)", "mean per item (s)"}};
  for (const char* stage : kStages)
    times.push_back({stage, num(a.timing[stage]["total_s"], 1), num(a.timing[stage]["mean_s"], 3)});
  table(times);
  if (const auto reused = a.timing.value("policies_reused", std::size_t(0)); reused > 0)
    para(std::to_string(reused) + (reused == 1 ? " item" : " items") +
         " loaded the policy an earlier item had trained on the same inputs (the same data, mask, settings "
         "and seed give the same weights), so their training time is the load's.");

  heading("Context");
  std::vector<std::vector<std::string>> context = {{"field", "value"}};
  for (const auto& [k, v] : a.context.items()) context.push_back({k, v.is_string() ? v.get<std::string>() : v.dump()});
  table(context);
  para(
      "Files: records.jsonl (one record per item), summary.csv and summary.json, stats.csv, timing.jsonl, figures/; "
      "schema in docs/results.md.");
}

}  // namespace

void write_report(const fs::path& out, const Aggregate& a) {
  ensure_output_dir(out / "figures");
  ReportWriter w(out, a);
  w.introduction();
  w.claims();
  w.warnings();
  w.generic_scenarios();
  w.personalised_scenarios();
  w.effort();
  w.external_methods();
  w.floors_and_ceilings();
  w.entropy();
  w.panels();
  w.failures_timing_context();
  write_file_atomic(out / "report.md", markdown(w.doc));
  write_file_atomic(out / "report.html", html(w.doc, out, "plga-bench results: " + w.name));
}

}  // namespace plga::results
