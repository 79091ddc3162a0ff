#include "harness/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>

#include "core/error.hpp"
#include "core/io.hpp"
#include "harness/figures.hpp"
#include "harness/results.hpp"
#include "render/image_io.hpp"

namespace plga::harness {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

// the report is a list of blocks, written once as Markdown and once as HTML
struct Block {
  enum Kind { heading, paragraph, table, image } kind = paragraph;
  int level = 2;
  std::string text;                         ///< heading, paragraph, image caption
  std::vector<std::vector<std::string>> rows;  ///< table: the first row is the header
  std::string file;                         ///< image, relative to OUT
};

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
  if (m == "gcbc") return {160, 160, 160};
  if (m == "lga") return {86, 180, 233};
  if (m == "plga") return {230, 159, 0};
  if (m == "active-plga") return {213, 94, 0};
  if (m == "active-lga") return {0, 158, 115};
  if (m == "floor") return {60, 60, 60};
  if (m == "ceiling") return {204, 121, 167};
  static const cv::Scalar palette[] = {{0, 114, 178}, {240, 228, 66}, {120, 60, 160}, {140, 90, 40}, {20, 20, 20}};
  const auto at = static_cast<std::size_t>(std::find(external.begin(), external.end(), m) - external.begin());
  return palette[at % std::size(palette)];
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

std::string html_escape(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<') out += "&lt;";
    else if (c == '>') out += "&gt;";
    else if (c == '&') out += "&amp;";
    else if (c == '"') out += "&quot;";
    else out += c;
  }
  return out;
}

std::string base64(const std::string& bytes) {
  static const char* table = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const unsigned v = (static_cast<unsigned char>(bytes[i]) << 16) | (static_cast<unsigned char>(bytes[i + 1]) << 8) |
                       static_cast<unsigned char>(bytes[i + 2]);
    for (int k = 18; k >= 0; k -= 6) out += table[(v >> k) & 63];
  }
  if (i < bytes.size()) {
    unsigned v = static_cast<unsigned char>(bytes[i]) << 16;
    if (i + 1 < bytes.size()) v |= static_cast<unsigned char>(bytes[i + 1]) << 8;
    out += table[(v >> 18) & 63];
    out += table[(v >> 12) & 63];
    out += i + 1 < bytes.size() ? table[(v >> 6) & 63] : '=';
    out += '=';
  }
  return out;
}

std::string markdown(const std::vector<Block>& blocks) {
  std::ostringstream md;
  for (const Block& b : blocks) {
    if (b.kind == Block::heading) md << std::string(static_cast<std::size_t>(b.level), '#') << " " << b.text << "\n\n";
    if (b.kind == Block::paragraph) md << b.text << "\n\n";
    if (b.kind == Block::image) md << "![" << b.text << "](" << b.file << ")\n\n";
    if (b.kind == Block::table) {
      for (std::size_t r = 0; r < b.rows.size(); ++r) {
        md << "|";
        for (const auto& c : b.rows[r]) md << " " << c << " |";
        md << "\n";
        if (r == 0) {
          md << "|";
          for (std::size_t k = 0; k < b.rows[0].size(); ++k) md << "---|";
          md << "\n";
        }
      }
      md << "\n";
    }
  }
  return md.str();
}

std::string html(const std::vector<Block>& blocks, const fs::path& out, const std::string& title) {
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>" << html_escape(title) << "</title>\n<style>"
    << "body{font-family:sans-serif;max-width:1400px;margin:2em auto;padding:0 1em;color:#222}"
    << "table{border-collapse:collapse;margin:1em 0}td,th{border:1px solid #ccc;padding:3px 8px;text-align:left}"
    << "th{background:#f3f3f3}img{max-width:100%}code{background:#f3f3f3;padding:0 3px}</style></head><body>\n";
  for (const Block& b : blocks) {
    if (b.kind == Block::heading) h << "<h" << b.level << ">" << html_escape(b.text) << "</h" << b.level << ">\n";
    if (b.kind == Block::paragraph) h << "<p>" << html_escape(b.text) << "</p>\n";
    if (b.kind == Block::image)
      h << "<figure><img alt=\"" << html_escape(b.text) << "\" src=\"data:image/png;base64,"
        << base64(read_text_file(out / b.file, "figure")) << "\"><figcaption>" << html_escape(b.text) << "</figcaption></figure>\n";
    if (b.kind == Block::table) {
      h << "<table>\n";
      for (std::size_t r = 0; r < b.rows.size(); ++r) {
        h << "<tr>";
        for (const auto& c : b.rows[r]) h << (r ? "<td>" : "<th>") << html_escape(c) << (r ? "</td>" : "</th>");
        h << "</tr>\n";
      }
      h << "</table>\n";
    }
  }
  h << "</body></html>\n";
  return h.str();
}

// two images one above the other, the narrower padded with white on the right
cv::Mat stacked(const cv::Mat& top, const cv::Mat& bottom) {
  const int width = std::max(top.cols, bottom.cols);
  cv::Mat out(top.rows + bottom.rows, width, CV_8UC3, figures::kWhite);
  top.copyTo(out(cv::Rect(0, 0, top.cols, top.rows)));
  bottom.copyTo(out(cv::Rect(0, top.rows, bottom.cols, bottom.rows)));
  return out;
}

void write_chart(const fs::path& file, const figures::BarChart& chart) { render::write_png(file, figures::draw_bar_chart(chart)); }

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
      if (m == marked) bar.mark = mark_of(find_test(a, personal ? "personalised: active-plga > lga" : "generic: plga > lga", g.label));
      g.bars.push_back(bar);
    }
    chart.groups.push_back(g);
  }
  chart.footnote = std::string("mean +- standard error over items; ") + (personal ? "active PLGA > LGA" : "PLGA > LGA") +
                   ", one-sided Welch: * p < 0.05, ** also after Holm";
  return chart;
}

}  // namespace

void write_report(const fs::path& out, const Aggregate& a) {
  ensure_output_dir(out / "figures");
  const json paper = json::parse(read_text_file(assets_dir() / "paper" / "results.json", "the paper's numbers"));
  const std::string name = a.experiment["name"];
  const std::vector<std::string> externals = external_names(a);
  bool any_generic = false, any_personal = false;
  for (const Cell& c : a.cells) (c.personal ? any_personal : any_generic) = true;

  std::vector<Block> doc;
  auto heading = [&](const std::string& t, int level = 2) { doc.push_back({Block::heading, level, t, {}, ""}); };
  auto para = [&](const std::string& t) { doc.push_back({Block::paragraph, 0, t, {}, ""}); };
  auto table = [&](std::vector<std::vector<std::string>> rows) { doc.push_back({Block::table, 0, "", std::move(rows), ""}); };
  auto image = [&](const std::string& file, const std::string& caption) { doc.push_back({Block::image, 0, caption, {}, file}); };

  heading("plga-bench results: " + name, 1);
  if (!a.experiment.value("description", "").empty()) para(a.experiment["description"]);
  para("Success is the mean over items (scenario x method x seed, and participant for the personalised scenarios) of the "
       "share of test states solved; ± is the standard error as in the paper (std/sqrt(n), n = items); brackets give "
       "the 95% Wilson interval over all test trials. p values are one-sided Welch t-tests, with Holm's correction "
       "within each family of tests beside them (the paper corrected nothing). Paper: " + paper["source"].get<std::string>() + ".");

  // claims and verdicts
  heading("Claims");
  std::vector<std::vector<std::string>> claims = {{"claim", "this run", "paper", "verdict"}};
  // holds: as often as the paper; partly: at least half as often; otherwise it does not hold
  auto verdict = [](int ours, int of, int paper_k) {
    if (of == 0) return std::string("not run");
    if (ours >= paper_k) return std::string("holds");
    return 2 * ours >= paper_k && ours > 0 ? std::string("partly") : std::string("does not hold");
  };
  if (any_generic) {
    int n = 0, paper_sig = 0, higher = 0, sig = 0, sig_holm = 0, testable = 0, over_gcbc = 0, lga_over_gcbc = 0;
    std::string untestable;
    for (const auto& [s, numbers] : paper["generic"].items()) {
      const Cell *p = a.cell(s, "plga"), *l = a.cell(s, "lga"), *g = a.cell(s, "gcbc");
      if (!p || !l) continue;
      ++n;
      paper_sig += numbers["p_plga_gt_lga"].get<double>() < 0.05;
      if (const TestRow* t = find_test(a, "generic: plga > lga", s); t && !t->test.testable) untestable = t->test.note;
      higher += p->mean > l->mean;
      if (const TestRow* t = find_test(a, "generic: plga > lga", s); t && t->test.testable) {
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
    claims.push_back({"PLGA > LGA in mean success (generic)", std::to_string(higher) + of, std::to_string(n) + of, verdict(higher, n, n)});
    claims.push_back({"PLGA > LGA significant, p < 0.05 (generic)",
                      std::to_string(sig) + of + " (" + std::to_string(sig_holm) + " after Holm; " + std::to_string(testable) + " testable)",
                      std::to_string(paper_sig) + of, testable ? verdict(sig, n, paper_sig) : "not testable: " + untestable});
    claims.push_back({"PLGA > GCBC in mean success (generic)", std::to_string(over_gcbc) + of, std::to_string(n) + of, verdict(over_gcbc, n, n)});
    claims.push_back({"LGA > GCBC in mean success (generic)", std::to_string(lga_over_gcbc) + of, std::to_string(n) + of, verdict(lga_over_gcbc, n, n)});
  }
  if (any_personal) {
    int n = 0, sig = 0, testable = 0, over_passive = 0;
    std::string untestable;
    for (const auto& [s, numbers] : paper["personalised"].items()) {
      const Cell *ap = a.cell(s, "active-plga"), *pp = a.cell(s, "plga");
      if (!ap) continue;
      ++n;
      if (pp) over_passive += ap->mean > pp->mean;
      if (const TestRow* t = find_test(a, "personalised: active-plga > lga", s); t && t->test.testable) {
        ++testable;
        sig += t->test.p < 0.05;
      } else if (t) {
        untestable = t->test.note;
      }
    }
    const std::string of = " of " + std::to_string(n);
    claims.push_back({"active PLGA > LGA significant, p < 0.05 (personalised)", std::to_string(sig) + of + " (" + std::to_string(testable) + " testable)",
                      std::to_string(n) + of, testable ? verdict(sig, n, n) : "not testable: " + untestable});
    claims.push_back({"active PLGA > passive PLGA in mean success (personalised)", std::to_string(over_passive) + of, std::to_string(n) + of, verdict(over_passive, n, n)});
  }
  if (const TestRow* t = find_test(a, "entropy: personalised > generic", "(per-scenario mean, plga)")) {
    const bool holds = t->test.testable && t->test.p < 0.05;
    claims.push_back({"LM preference entropy higher on personalised than generic scenarios",
                      num(t->mean_a) + " vs " + num(t->mean_b) + " bits, one-sided Welch p " + p_text(t->test.p),
                      "1.38 vs 0.89 bits, t(10) = -3.49, p 0.0057 (Student)", t->test.testable ? (holds ? "holds" : "does not hold") : "not testable"});
  }
  table(claims);
  int errors = 0;
  for (const Cell& c : a.cells) errors += c.errors;
  if (errors)
    para("Warning: " + std::to_string(errors) + " items failed with an error and count as 0 success in everything above "
         "(listed under Failed items; plga-bench run --retry-failed reruns them).");
  if (a.context["git_revisions"].size() > 1)
    para("Warning: the items were made by " + std::to_string(a.context["git_revisions"].size()) +
         " builds (git revisions " + a.context["git_revisions"].dump() + "): a rerun resumed a directory with a newer build.");
  if (any_personal)
    para("The personalised cells pool participants and seeds (n = participants x seeds), treating the seeds of one "
         "participant as independent; their standard errors and p values are therefore on the optimistic side.");

  if (any_generic) {
    heading("Generic scenarios");
    std::vector<std::vector<std::string>> rows = {{"scenario", "floor", "GCBC", "LGA", "PLGA"}};
    for (const auto& x : externals) rows[0].push_back(x);
    for (const char* c : {"ceiling", "p PLGA > LGA (Holm)", "paper GCBC / LGA / PLGA", "paper p"}) rows[0].push_back(c);
    for (const auto& run : a.experiment["runs"]) {
      if (run["personal"]) continue;
      const std::string s = run["scenario"];
      const TestRow* t = find_test(a, "generic: plga > lga", s);
      const json* pn = paper["generic"].contains(s) ? &paper["generic"][s] : nullptr;
      std::vector<std::string> row = {s, cell_text(a.cell(s, "floor")), cell_text(a.cell(s, "gcbc")), cell_text(a.cell(s, "lga")),
                                      cell_text(a.cell(s, "plga"))};
      for (const auto& x : externals) row.push_back(cell_text(a.cell(s, x)));
      for (std::string c : {cell_text(a.cell(s, "ceiling")),
                            t ? (t->test.testable ? p_text(t->test.p) + " (" + p_text(t->p_holm) + ")" : t->test.note) : "",
                            pn ? num((*pn)["gcbc"]) + " / " + num((*pn)["lga"]) + " / " + num((*pn)["plga"]) : "",
                            pn ? p_text((*pn)["p_plga_gt_lga"]) : ""})
        row.push_back(c);
      rows.push_back(row);
    }
    table(rows);
    write_chart(out / "figures" / "success_generic.png", success_chart(a, false, name + ": success on the generic scenarios"));
    image("figures/success_generic.png", "Success on the generic scenarios (mean ± SE)");
  }
  if (any_personal) {
    heading("Personalised scenarios");
    std::vector<std::vector<std::string>> rows = {{"scenario", "floor", "GCBC", "LGA", "PLGA (passive)", "active PLGA", "active LGA"}};
    for (const auto& x : externals) rows[0].push_back(x);
    for (const char* c : {"ceiling", "p active PLGA > LGA (Holm)", "p active > passive PLGA (Holm)", "paper active / passive / LGA / GCBC", "paper p"})
      rows[0].push_back(c);
    for (const auto& run : a.experiment["runs"]) {
      if (!run["personal"]) continue;
      const std::string s = run["scenario"];
      auto p_of = [&](const std::string& family) {
        const TestRow* t = find_test(a, family, s);
        return t ? (t->test.testable ? p_text(t->test.p) + " (" + p_text(t->p_holm) + ")" : t->test.note) : std::string();
      };
      const json* pn = paper["personalised"].contains(s) ? &paper["personalised"][s] : nullptr;
      const std::size_t people = run["participants"].size();
      std::vector<std::string> row = {s + " (" + std::to_string(people) + (people == 1 ? " participant)" : " participants)"), cell_text(a.cell(s, "floor")),
                                      cell_text(a.cell(s, "gcbc")), cell_text(a.cell(s, "lga")), cell_text(a.cell(s, "plga")),
                                      cell_text(a.cell(s, "active-plga")), cell_text(a.cell(s, "active-lga"))};
      for (const auto& x : externals) row.push_back(cell_text(a.cell(s, x)));
      for (std::string c : {cell_text(a.cell(s, "ceiling")), p_of("personalised: active-plga > lga"), p_of("personalised: active-plga > plga"),
                            pn ? num((*pn)["active-plga"]) + " / " + num((*pn)["plga"]) + " / " + num((*pn)["lga"]) + " / " + num((*pn)["gcbc"]) : "",
                            pn ? p_text((*pn)["p_active_plga_gt_lga"]) : ""})
        row.push_back(c);
      rows.push_back(row);
    }
    table(rows);
    write_chart(out / "figures" / "success_personalised.png", success_chart(a, true, name + ": success on the personalised scenarios"));
    image("figures/success_personalised.png", "Success on the personalised scenarios (mean ± SE)");

    heading("Effort of the participants", 3);
    std::vector<std::vector<std::string>> effort = {{"scenario", "active PLGA asked", "words typed when asked", "active LGA asked", "features ticked"}};
    for (const auto& run : a.experiment["runs"]) {
      const Cell *ap = a.cell(run["scenario"], "active-plga"), *al = a.cell(run["scenario"], "active-lga");
      if (!run["personal"] || !ap || !al) continue;
      effort.push_back({run["scenario"], std::to_string(ap->asked) + " of " + std::to_string(ap->rates.size()),
                        ap->words.empty() ? "n/a" : num(stats::mean(ap->words), 1), std::to_string(al->asked) + " of " + std::to_string(al->rates.size()),
                        al->ticks.empty() ? "n/a" : num(stats::mean(al->ticks), 1)});
    }
    table(effort);
    para("Active PLGA asks only when the entropy exceeds epsilon and takes one sentence; active LGA asks every time and has "
         "the participant tick every relevant feature. The paper measured the difference in a user study (" +
         paper["effort"].get<std::string>() + "); simulated participants cannot fill in a questionnaire, so this run reports the work asked of them instead.");
  }

  // each external method beside the built-in ones: its score and the one-sided tests against them
  if (!externals.empty()) {
    heading("External methods");
    para("Methods that ran outside the suite: their answers files were executed in Bullet and judged by each scenario's "
         "rule, like the built-in methods' choices, between the floor and the ceiling where the run has them. p: one-sided "
         "Welch, the method > the built-in one, with Holm's correction over the scenarios of each pair.");
    for (const auto& m : a.experiment["external"]) {
      const std::string x = m["name"];
      heading(x + (m.value("description", "").empty() ? "" : ": " + m["description"].get<std::string>()), 3);
      std::vector<std::vector<std::string>> rows = {{"scenario", "floor", x, "ceiling"}};
      for (const char* b : kExternalComparisons) rows[0].push_back("p > " + std::string(b) + " (Holm)");
      for (const auto& run : a.experiment["runs"]) {
        const std::string s = run["scenario"];
        if (!a.cell(s, x)) continue;
        std::vector<std::string> row = {s, cell_text(a.cell(s, "floor")), cell_text(a.cell(s, x)), cell_text(a.cell(s, "ceiling"))};
        for (const char* b : kExternalComparisons) {
          const TestRow* t = find_test(a, "external: " + x + " > " + b, s);
          row.push_back(!t ? "" : t->test.testable ? p_text(t->test.p) + " (" + p_text(t->p_holm) + ")" : t->test.note);
        }
        rows.push_back(row);
      }
      table(rows);
    }
  }

  // what bounds every score: policies that ignore the preference, and the oracle mask in distribution
  {
    std::map<std::string, std::map<std::string, std::vector<double>>> constants;  // scenario -> constant -> rates
    std::vector<std::string> order;
    for (const auto& r : a.records) {
      if (r.value("method", "") != "floor" || !r.contains("constants")) continue;
      for (const auto& constant : r["constant_order"]) {
        constants[r["scenario"]][constant].push_back(r["constants"][constant.get<std::string>()]["success_rate"].get<double>());
        if (std::find(order.begin(), order.end(), constant) == order.end()) order.push_back(constant);
      }
    }
    const bool bounded = std::any_of(a.cells.begin(), a.cells.end(), [](const Cell& c) {
      return c.method == "floor" || c.method == "ceiling";
    });
    if (bounded) {
      heading("Floors and ceilings");
      para("A floor is a policy that ignores the preference: the choice the command alone allows (for pick and place the "
           "nearest and the farthest candidate, for sweeps the straight way) and, for sweeps, the detour around whatever "
           "lies on the way. The floor column above is the first of them. The ceiling is a mask policy given the oracle "
           "mask (the scenario's ground-truth relevant features), tested on fresh states of the training contexts: the "
           "best a method can do in distribution. A score means something only between the two.");
      std::vector<std::vector<std::string>> rows = {{"scenario"}};
      for (const auto& constant : order) rows[0].push_back(constant);
      rows[0].push_back("ceiling (in distribution)");
      for (const auto& run : a.experiment["runs"]) {
        const std::string s = run["scenario"];
        std::vector<std::string> row = {s};
        for (const auto& constant : order) {
          const auto it = constants.find(s);
          const bool has = it != constants.end() && it->second.count(constant);
          row.push_back(has ? num(stats::mean(it->second.at(constant))) : "");
        }
        row.push_back(cell_text(a.cell(s, "ceiling")));
        rows.push_back(row);
      }
      table(rows);
    }
  }

  // entropy
  {
    heading("Entropy of the preference inference");
    figures::BarChart chart;
    chart.title = name + ": entropy of the language model's preference distribution (PLGA)";
    chart.y_label = "entropy (bits)";
    chart.series = {{"generic", {86, 180, 233}}, {"personalised", {213, 94, 0}}};
    double top = 2.0;
    std::vector<std::vector<std::string>> rows = {{"scenario", "kind", "mean entropy (bits)", "items with a Delta pair"}};
    for (const auto& run : a.experiment["runs"]) {
      const Cell* p = a.cell(run["scenario"], "plga");
      if (!p) continue;
      const bool personal = run["personal"];
      const double e = p->entropies.empty() ? NAN : stats::mean(p->entropies);
      rows.push_back({run["scenario"], personal ? "personalised" : "generic", num(e), std::to_string(p->entropies.size()) + " of " + std::to_string(p->rates.size())});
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
      para("Personalised > generic, one-sided Welch over per-scenario means: t = " + num(t->test.t) + ", df = " + num(t->test.df, 1) +
           ", p = " + p_text(t->test.p) + (t->test.testable ? "" : " (" + t->test.note + ")") + ". Paper: t(10) = -3.49, p = 0.0057 (1.38 vs 0.89 bits).");
    if (!chart.groups.empty()) {
      write_chart(out / "figures" / "entropy.png", chart);
      image("figures/entropy.png", "Entropy per scenario, with the threshold epsilon");
    }
  }

  // one panel per scenario: what LGA and PLGA kept, and what they did
  heading("Per-scenario panels");
  para("Test state 0 of the first seed (and first participant): the observation, each mask-based method's policy input, and "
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

  // failures, timing, context
  std::vector<std::vector<std::string>> failures = {{"item", "error"}};
  for (const auto& r : a.records)
    if (!r.value("error", json(nullptr)).is_null()) failures.push_back({r.value("item", ""), r["error"]});
  heading("Failed items");
  if (failures.size() == 1) para("None: every item ran to the end.");
  else table(failures);

  heading("Wall time per stage");
  std::vector<std::vector<std::string>> times = {{"stage", "total (s)", "mean per item (s)"}};
  for (const char* stage : {"demos", "render", "lm", "train", "eval", "total"})
    times.push_back({stage, num(a.timing[stage]["total_s"], 1), num(a.timing[stage]["mean_s"], 3)});
  table(times);

  heading("Context");
  std::vector<std::vector<std::string>> context = {{"field", "value"}};
  for (const auto& [k, v] : a.context.items()) context.push_back({k, v.is_string() ? v.get<std::string>() : v.dump()});
  table(context);
  para("Files: records.jsonl (one record per item), summary.csv and summary.json, stats.csv, timing.jsonl, figures/; "
       "schema in docs/results.md.");

  write_file_atomic(out / "report.md", markdown(doc));
  write_file_atomic(out / "report.html", html(doc, out, "plga-bench results: " + name));
}

}  // namespace plga::harness
