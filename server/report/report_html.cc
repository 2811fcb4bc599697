#include "server/report/report_html.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "server/report/csv_file.h"
#include "server/report/svg_plot.h"
#include "server/store/hit_tables.h"

namespace gda::report {
namespace {

namespace fs = std::filesystem;

std::string Fixed(double x, int digits) {
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*f", digits, x);
  return buf;
}

std::string PValue(const Welch& w) {
  if (!w.valid) return "";
  if (w.p < 0.001) return "<0.001";
  return Fixed(w.p, 3);
}

double Mean(const std::vector<double>& v) {
  double s = 0;
  for (double x : v) s += x;
  return v.empty() ? 0 : s / v.size();
}

double Sd(const std::vector<double>& v) {
  if (v.size() < 2) return 0;
  double m = Mean(v), s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return std::sqrt(s / (v.size() - 1));
}

// A phase's "(all)" row is shown only when the phase has more than one condition.
bool Shown(const ReportFigures& f, const ConditionFigures& c) {
  if (c.condition != "*") return true;
  int n = 0;
  for (const ConditionFigures& o : f.conditions) n += o.phase == c.phase && o.condition != "*";
  return n > 1;
}

std::string RowName(const ConditionFigures& c) {
  return c.condition == "*" ? c.phase + " (all)" : c.phase + " / " + c.condition;
}

std::string Photo(const ReportInputs& in, int oidx, const std::string& caption, const std::string& cls = "") {
  auto name = in.object_names.find(oidx);
  const std::string alt = "oidx_" + std::to_string(oidx) + (name == in.object_names.end() ? "" : " " + name->second);
  std::string img = in.object_photos.count(oidx) ? "<img src=\"img/oidx_" + std::to_string(oidx) + ".jpg\" alt=\"" +
                                                       HtmlEscape(alt) + "\" title=\"" + HtmlEscape(alt) + "\">"
                                                 : "<div class=\"nophoto\">" + HtmlEscape(alt) + "</div>";
  return "<figure class=\"obj " + cls + "\">" + img + "<figcaption>" + caption + "</figcaption></figure>";
}

const char* kStyle = R"(body{font:14px/1.4 system-ui,sans-serif;margin:24px;color:#222;max-width:1400px}
table{border-collapse:collapse;margin:8px 0 20px}td,th{border:1px solid #ccc;padding:3px 6px;text-align:right;white-space:nowrap}
th{background:#f3f3f3}td.l,th.l{text-align:left}h2{margin-top:32px;border-bottom:1px solid #ccc}
figure.obj{display:inline-block;margin:2px;text-align:center;width:72px;vertical-align:top}
figure.obj img{width:72px;height:54px;object-fit:cover;border:2px solid #ccc}figure.yes img{border-color:#2a2}
figure.no img{border-color:#c33}figure.obj figcaption{font-size:10px}.nophoto{width:72px;height:54px;background:#eee;font-size:9px}
.flag{color:#c33;font-weight:bold}.note{color:#555;font-size:12px}svg.plot{margin:4px 16px 4px 0}
details{margin:2px 0}summary{cursor:pointer})";

}  // namespace

Status WriteReport(const ReportInputs& in, const std::string& out_dir) {
  const ReportFigures& f = *in.figures;
  std::error_code ec;
  fs::create_directories(out_dir + "/img", ec);
  if (ec) return Status::IoError("cannot create " + out_dir + "/img: " + ec.message());
  for (const auto& [oidx, path] : in.object_photos) {
    fs::copy_file(path, out_dir + "/img/oidx_" + std::to_string(oidx) + ".jpg", fs::copy_options::overwrite_existing, ec);
    if (ec) return Status::IoError("cannot copy " + path + ": " + ec.message());
  }
  std::ostringstream h;
  h << "<!DOCTYPE html><html lang=\"en\"><head><meta charset=\"utf-8\"><title>gda report</title>"
    << "<meta http-equiv=\"Content-Security-Policy\" content=\"default-src 'none'; img-src 'self'; style-src "
       "'unsafe-inline'\"><style>"
    << kStyle << "</style></head><body><h1>gda report</h1>";
  std::string phase_list;
  for (const std::string& p : in.phases) phase_list += (phase_list.empty() ? "" : ", ") + p;
  h << "<p>Phases: " << HtmlEscape(phase_list) << ". Welch's t-tests against <b id=\"baseline\">"
    << HtmlEscape(f.baseline) << "</b>.</p>";

  // Table II: success and clarification questions.
  CsvFile cond(out_dir + "/conditions.csv",
               {"phase", "condition", "task", "dialogs", "acted", "abandoned", "succeeded", "success", "success_low",
                "success_high", "clarification_questions", "p_success_vs_baseline", "p_clarification_vs_baseline"});
  h << "<h2 id=\"success\">Success and clarification questions (Table II)</h2><p class=\"note\">Success: among dialogs "
       "that ended with an action, the share whose action and roles equal the drawn task, with its 95 % Wilson "
       "interval; abandoned dialogs (no action) are counted apart. Questions: mean clarification questions in "
       "successful dialogs. p: Welch's t-test of all tasks against the baseline.</p>";
  h << "<table id=\"conditions\"><tr><th class=\"l\">phase / condition</th>";
  for (const char* k : kTaskKeys) h << "<th>" << k << " n</th><th>acted</th><th>abandoned</th><th>success [95 %]</th><th>questions</th>";
  h << "<th>p success</th><th>p questions</th></tr>";
  std::vector<Bar> success_bars, question_bars;
  for (const ConditionFigures& c : f.conditions) {
    if (!Shown(f, c)) continue;
    const std::string key = c.phase + "/" + c.condition;
    h << "<tr data-row=\"" << HtmlEscape(key) << "\"><td class=\"l\">" << HtmlEscape(RowName(c)) << "</td>";
    int series = 0;
    for (const char* k : kTaskKeys) {
      auto it = c.cells.find(k);
      const SuccessCell cell = it == c.cells.end() ? SuccessCell() : it->second;
      auto [low, high] = cell.Interval();
      const std::string cell_key = key + "/" + k;
      h << "<td data-k=\"" << HtmlEscape(cell_key) << "/dialogs\">" << cell.dialogs << "</td><td>" << cell.acted
        << "</td><td>" << cell.abandoned << "</td>";
      if (cell.acted) {
        h << "<td data-k=\"" << HtmlEscape(cell_key) << "/success\">" << Fixed(cell.Success(), 3) << " ["
          << Fixed(low, 2) << ", " << Fixed(high, 2) << "]</td>";
      } else {
        h << "<td>–</td>";
      }
      h << "<td data-k=\"" << HtmlEscape(cell_key) << "/questions\">"
        << (cell.succeeded ? Fixed(cell.MeanClarification(), 2) : "–") << "</td>";
      auto welch = [&](const char* name) {
        auto w = c.welch.find(name);
        return w == c.welch.end() ? std::string() : PValue(w->second);
      };
      cond.Row({c.phase, c.condition, k, std::to_string(cell.dialogs), std::to_string(cell.acted),
                std::to_string(cell.abandoned), std::to_string(cell.succeeded), Fixed(cell.Success(), 6),
                Fixed(low, 6), Fixed(high, 6), Fixed(cell.MeanClarification(), 6),
                std::string(k) == "all" ? welch("success") : "", std::string(k) == "all" ? welch("clarification") : ""});
      {
        if (std::string(k) != "all" && cell.acted) {
          // One label per condition, under its middle (bring) bar; every bar's hover text names it.
          const std::string label = std::string(k) == "bring" ? RowName(c) : "";
          const std::string tip = RowName(c) + " " + k;
          success_bars.push_back({label, tip, cell.Success(), low, high, series});
          if (cell.succeeded) question_bars.push_back({label, tip, cell.MeanClarification(), 0, 0, series});
        }
      }
      ++series;
    }
    auto p = [&](const char* name) {
      auto w = c.welch.find(name);
      return w == c.welch.end() ? std::string("–") : (w->second.valid ? PValue(w->second) : "n/a");
    };
    h << "<td>" << p("success") << "</td><td>" << p("clarification") << "</td></tr>";
  }
  h << "</table>";
  GDA_RETURN_IF_ERROR(cond.Close());
  double max_questions = 1;
  for (const Bar& b : question_bars) max_questions = std::max(max_questions, b.value * 1.15);
  h << "<div>" << BarChart("Success per condition and task (95 % interval)", success_bars, 1.0, {"walk", "bring", "move"})
    << BarChart("Clarification questions in successful dialogs", question_bars, max_questions, {"walk", "bring", "move"})
    << "</div>";

  // Table III: surveys.
  CsvFile surveys(out_dir + "/surveys.csv", {"phase", "condition", "item", "n", "mean", "sd", "p_vs_baseline"});
  h << "<h2 id=\"surveys\">Survey (Table III)</h2><p class=\"note\">Likert items on the 1–7 scale the worker saw "
       "(stored 0–6): mean ± sd (n); p: Welch's t-test against the baseline.</p><table id=\"survey\"><tr><th "
       "class=\"l\">phase / condition</th>";
  for (const char* item : store::kSurveyItems) h << "<th>" << item << "</th>";
  h << "</tr>";
  for (const ConditionFigures& c : f.conditions) {
    if (!Shown(f, c)) continue;
    h << "<tr><td class=\"l\">" << HtmlEscape(RowName(c)) << "</td>";
    for (size_t i = 0; i < store::kSurveyItems.size(); ++i) {
      const auto& v = c.likert[i];
      auto w = c.welch.find(store::kSurveyItems[i]);
      const std::string p = w == c.welch.end() ? "" : PValue(w->second);
      h << "<td data-k=\"" << HtmlEscape(c.phase + "/" + c.condition + "/" + store::kSurveyItems[i]) << "\">";
      if (v.empty()) h << "–";
      else h << Fixed(Mean(v), 2) << " ± " << Fixed(Sd(v), 2) << " (" << v.size() << ")" << (p.empty() ? "" : " p=" + p);
      h << "</td>";
      surveys.Row({c.phase, c.condition, store::kSurveyItems[i], std::to_string(v.size()), Fixed(Mean(v), 6),
                   Fixed(Sd(v), 6), p});
    }
    h << "</tr>";
  }
  h << "</table>";
  GDA_RETURN_IF_ERROR(surveys.Close());

  // Simulations.
  if (!in.simulations.empty()) {
    CsvFile sims(out_dir + "/simulations.csv",
                 {"source", "task", "dialogs", "abandoned", "success", "success_low", "success_high", "success_of_all",
                  "clarification_questions"});
    h << "<h2 id=\"simulations\">Simulated workers</h2><p class=\"note\">gda simulate summaries: success among dialogs "
         "that ended with an action, with its 95 % interval, and of all dialogs.</p><table id=\"simulation-table\"><tr>"
         "<th class=\"l\">source</th><th class=\"l\">task</th><th>dialogs</th><th>abandoned</th><th>success [95 %]</th>"
         "<th>of all</th><th>questions</th></tr>";
    for (const SimulationSummary& s : in.simulations)
      for (const char* type : {"walking", "delivery", "relocation", "all"}) {
        if (!s.summary.contains(type)) continue;
        const auto& r = s.summary[type];
        auto num = [&](const char* k) { return r.contains(k) && r[k].is_number() ? r[k].get<double>() : 0.0; };
        h << "<tr><td class=\"l\">" << HtmlEscape(s.source) << "</td><td class=\"l\">" << type << "</td><td>"
          << static_cast<int>(num("dialogs")) << "</td><td>" << static_cast<int>(num("abandoned")) << "</td><td>"
          << Fixed(num("success"), 3) << " [" << Fixed(num("success_low"), 2) << ", " << Fixed(num("success_high"), 2)
          << "]</td><td>" << Fixed(num("success_rate"), 3) << "</td><td>" << Fixed(num("clarification_questions"), 2)
          << "</td></tr>";
        sims.Row({s.source, type, std::to_string(static_cast<int>(num("dialogs"))),
                  std::to_string(static_cast<int>(num("abandoned"))), Fixed(num("success"), 6),
                  Fixed(num("success_low"), 6), Fixed(num("success_high"), 6), Fixed(num("success_rate"), 6),
                  Fixed(num("clarification_questions"), 6)});
      }
    h << "</table>";
    GDA_RETURN_IF_ERROR(sims.Close());
  }

  // Learning curve.
  if (!in.curve.empty()) {
    CsvFile curve(out_dir + "/learning_curve.csv",
                  {"snapshot", "id", "validation_commands", "full_task", "action", "parsed", "concept_auc"});
    h << "<h2 id=\"curve\">Learning curve</h2><p class=\"note\">Each snapshot's validation figures from its manifest "
         "(the first turn of the held-out workers' commands; the Initial agent's from its child's parent_validation). "
         "Each retrain holds out workers of its own phases, so the validation sets differ in size."
         "</p><table id=\"learning-curve\"><tr><th class=\"l\">snapshot</th><th class=\"l\">id</th><th>commands</th>"
         "<th>full task</th><th>action</th><th>parsed</th><th>concept AUC</th></tr>";
    std::vector<std::string> labels;
    Series full{"full task", {}}, action{"action", {}}, parsed{"parsed", {}}, auc{"concept AUC", {}};
    for (const CurvePoint& p : in.curve) {
      h << "<tr><td class=\"l\">" << HtmlEscape(p.label) << "</td><td class=\"l\">" << HtmlEscape(p.id) << "</td>";
      if (p.has_validation) {
        h << "<td>" << p.commands << "</td><td>" << Fixed(p.full_task, 3) << "</td><td>" << Fixed(p.action, 3)
          << "</td><td>" << Fixed(p.parsed, 3) << "</td><td>" << Fixed(p.concept_auc, 3) << "</td></tr>";
        curve.Row({p.label, p.id, std::to_string(p.commands), Fixed(p.full_task, 6), Fixed(p.action, 6),
                   Fixed(p.parsed, 6), Fixed(p.concept_auc, 6)});
        labels.push_back(p.label);
        full.values.push_back(p.full_task);
        action.values.push_back(p.action);
        parsed.values.push_back(p.parsed);
        auc.values.push_back(p.concept_auc);
      } else {
        h << "<td colspan=\"5\">no validation recorded</td></tr>";
        curve.Row({p.label, p.id, "", "", "", "", ""});
      }
    }
    h << "</table>" << LineChart("Validation across the snapshot chain", labels, {full, action, parsed, auc}, 0, 1);
    GDA_RETURN_IF_ERROR(curve.Close());
  }

  // Learned concepts (Figure 4).
  if (!in.concepts.empty()) {
    CsvFile concepts(out_dir + "/concepts.csv", {"predicate", "rank", "oidx", "object", "confidence"});
    h << "<h2 id=\"concepts\">Learned concepts (Figure 4)</h2><p class=\"note\">For each predicate of "
      << HtmlEscape(in.concepts_from) << ", the objects ranked by the snapshot's confidence (top "
      << in.concepts_shown << " shown; concepts.csv has all).</p><table id=\"concept-table\">";
    for (const ConceptRanking& r : in.concepts) {
      const bool untrained = std::all_of(r.objects.begin(), r.objects.end(),
                                         [](const auto& o) { return std::fabs(o.second - 0.5) < 1e-6; });
      h << "<tr><th class=\"l\">" << HtmlEscape(r.predicate) << "</th><td class=\"l\">"
        << (untrained ? "<span class=\"note\">no model: every object 0.50</span>" : "");
      for (size_t i = 0; i < r.objects.size(); ++i) {
        const auto [oidx, conf] = r.objects[i];
        auto name = in.object_names.find(oidx);
        concepts.Row({r.predicate, std::to_string(i + 1), std::to_string(oidx),
                      name == in.object_names.end() ? "" : name->second, Fixed(conf, 6)});
        if (!untrained && static_cast<int>(i) < in.concepts_shown) h << Photo(in, oidx, Fixed(conf, 2), conf > 0.5 ? "yes" : "");
      }
      h << "</td></tr>";
    }
    h << "</table>";
    GDA_RETURN_IF_ERROR(concepts.Close());
  }

  // Workers.
  CsvFile workers(out_dir + "/workers.csv", {"worker", "phases", "dialogs", "acted", "succeeded", "turns", "labels",
                                             "labels_with_majority", "agreement", "flagged"});
  CsvFile answers(out_dir + "/worker_labels.csv", {"worker", "predicate", "oidx", "label", "majority"});
  int flagged = 0;
  for (const WorkerFigures& w : f.workers) flagged += w.flagged;
  h << "<h2 id=\"workers\">Workers</h2><p class=\"note\">Agreement: the share of a worker's concept answers that "
       "agree with the other workers' majority label (ties left out). Flagged: <span id=\"flagged-count\">"
    << flagged << "</span> of " << f.workers.size()
    << " workers (see workers.csv). Photo borders: green the worker said the word applies, red not; the caption "
       "gives the word and the majority (+, −, = tied). Caution: a \"none of them\" answer labels every nearby "
       "object negative, so majorities lean negative and workers who point at objects agree less; read the flag as "
       "a reason to look, not a verdict.</p><table id=\"worker-table\"><tr><th class=\"l\">worker</th>"
       "<th class=\"l\">phases</th><th>dialogs</th><th>success</th><th>turns</th><th>labels</th><th>agreement</th>"
       "<th class=\"l\">answers</th></tr>";
  std::vector<const WorkerFigures*> order;
  for (const WorkerFigures& w : f.workers) order.push_back(&w);
  std::stable_sort(order.begin(), order.end(), [](const WorkerFigures* a, const WorkerFigures* b) {
    if (a->flagged != b->flagged) return a->flagged;
    return a->worker < b->worker;
  });
  for (const WorkerFigures* w : order) {
    std::string phases;
    for (const std::string& p : w->phases) phases += (phases.empty() ? "" : " ") + p;
    workers.Row({w->worker, phases, std::to_string(w->dialogs), std::to_string(w->acted), std::to_string(w->succeeded),
                 std::to_string(w->turns), std::to_string(w->labels.size()), std::to_string(w->decided),
                 Fixed(w->Agreement(), 6), w->flagged ? "1" : "0"});
    for (const LabelAnswer& l : w->labels)
      answers.Row({w->worker, l.predicate, std::to_string(l.oidx), l.label ? "1" : "0", std::to_string(l.majority)});
    h << "<tr" << (w->flagged ? " class=\"flagged\"" : "") << "><td class=\"l\">" << HtmlEscape(w->worker)
      << (w->flagged ? " <span class=\"flag\">flagged</span>" : "") << "</td><td class=\"l\">" << HtmlEscape(phases)
      << "</td><td>" << w->dialogs << "</td><td>" << w->succeeded << "/" << w->acted << "</td><td>" << w->turns
      << "</td><td>" << w->labels.size() << "</td><td>" << (w->decided ? Fixed(w->Agreement(), 2) : "–")
      << "</td><td class=\"l\">";
    if (!w->labels.empty()) {
      h << "<details" << (w->flagged ? " open" : "") << "><summary>" << w->labels.size() << " answers</summary>";
      for (const LabelAnswer& l : w->labels)
        h << Photo(in, l.oidx, HtmlEscape(l.predicate) + " " + (l.majority > 0 ? "+" : l.majority < 0 ? "−" : "="),
                   l.label ? "yes" : "no");
      h << "</details>";
    }
    h << "</td></tr>";
  }
  h << "</table></body></html>\n";
  GDA_RETURN_IF_ERROR(workers.Close());
  GDA_RETURN_IF_ERROR(answers.Close());
  std::ofstream page(out_dir + "/index.html");
  page << h.str();
  page.close();
  if (!page) return Status::IoError("cannot write " + out_dir + "/index.html");
  return Status::Ok();
}

}  // namespace gda::report
