#include "server/report/report_figures.h"

#include <algorithm>
#include <boost/math/distributions/students_t.hpp>
#include <cmath>
#include <numeric>
#include <set>

#include "agent/util/proportion.h"
#include "server/store/hit_tables.h"

namespace gda::report {
namespace {

double Mean(const std::vector<double>& v) {
  return v.empty() ? 0.0 : std::accumulate(v.begin(), v.end(), 0.0) / v.size();
}

double Variance(const std::vector<double>& v) {  // sample variance (n - 1)
  if (v.size() < 2) return 0;
  double m = Mean(v), s = 0;
  for (double x : v) s += (x - m) * (x - m);
  return s / (v.size() - 1);
}

std::string KeyOf(const learning::RecordedDialog& d) {
  auto it = d.drawn.find(dialog::Role::kAction);
  return it == d.drawn.end() ? "" : it->second;
}

template <typename F>
void EachLabel(const nlohmann::json& record, F&& f) {
  auto it = record.find("labels");
  if (it == record.end() || !it->is_array()) return;
  for (const auto& l : *it)
    if (l.is_object() && l.contains("predicate") && l["predicate"].is_string() && l.contains("oidx") &&
        l["oidx"].is_number_integer())
      f(l["predicate"].get<std::string>(), l["oidx"].get<int>(), l.value("label", false));
}

}  // namespace

std::pair<double, double> SuccessCell::Interval() const { return WilsonInterval(succeeded, acted); }

double SuccessCell::MeanClarification() const { return Mean(clarification); }

nlohmann::json SuccessCell::ToJson() const {
  auto [low, high] = Interval();
  return {{"dialogs", dialogs},
          {"acted", acted},
          {"abandoned", abandoned},
          {"succeeded", succeeded},
          {"success", Success()},
          {"success_low", low},
          {"success_high", high},
          {"clarification_questions", MeanClarification()}};
}

Welch WelchTest(const std::vector<double>& a, const std::vector<double>& b) {
  Welch w;
  if (a.size() < 2 || b.size() < 2) return w;
  const double va = Variance(a) / a.size(), vb = Variance(b) / b.size();
  if (va + vb <= 0) return w;
  w.t = (Mean(a) - Mean(b)) / std::sqrt(va + vb);
  w.df = (va + vb) * (va + vb) /
         ((va * va) / (a.size() - 1) + (vb * vb) / (b.size() - 1));  // Welch-Satterthwaite
  boost::math::students_t dist(w.df);
  w.p = 2 * boost::math::cdf(boost::math::complement(dist, std::fabs(w.t)));
  w.valid = true;
  return w;
}

int ClarificationQuestions(const learning::RecordedDialog& d) {
  int n = 0;
  for (const nlohmann::json& r : d.turns) {
    auto out = r.find("output");
    if (out == r.end() || !out->is_object()) continue;
    auto q = out->find("question");
    if (q == out->end() || !q->is_object()) continue;
    const std::string kind = q->value("kind", "");
    if (!kind.empty() && kind != "concept_show" && kind != "concept_yes_no" && kind != "done") ++n;
  }
  return n;
}

const ConditionFigures* ReportFigures::Find(const std::string& phase, const std::string& condition) const {
  for (const ConditionFigures& c : conditions)
    if (c.phase == phase && c.condition == condition) return &c;
  return nullptr;
}

nlohmann::json ReportFigures::PhasesJson() const {
  nlohmann::json phases = nlohmann::json::object();
  for (const ConditionFigures& c : conditions) {
    nlohmann::json cells = nlohmann::json::object();
    for (const char* key : kTaskKeys) {
      auto it = c.cells.find(key);
      cells[key] = it == c.cells.end() ? SuccessCell().ToJson() : it->second.ToJson();
    }
    nlohmann::json& p = phases[c.phase];
    if (c.condition == "*") {
      for (auto& [k, v] : cells.items()) p[k] = v;
    } else {
      p["conditions"][c.condition] = cells;
    }
  }
  return {{"phases", phases}};
}

ReportFigures ComputeFigures(const store::ResearchData& data, const std::vector<std::string>& phase_order,
                             const FigureOptions& options) {
  ReportFigures out;
  // Rows: (phase, condition) in phase order, conditions in order of appearance, then the phase's "*".
  std::map<std::pair<std::string, std::string>, size_t> row;
  auto ensure = [&](const std::string& phase, const std::string& condition) -> ConditionFigures& {
    auto [it, fresh] = row.emplace(std::make_pair(phase, condition), out.conditions.size());
    if (fresh) out.conditions.push_back({phase, condition, {}, {}, 0, {}});
    return out.conditions[it->second];
  };
  std::map<std::string, std::vector<std::string>> conditions_of;
  for (const store::StoredAssignment& a : data.assignments) {
    auto& list = conditions_of[a.phase];
    if (std::find(list.begin(), list.end(), a.condition) == list.end()) list.push_back(a.condition);
  }
  for (const std::string& phase : phase_order) {
    auto it = conditions_of.find(phase);
    if (it == conditions_of.end()) continue;
    for (const std::string& c : it->second) ensure(phase, c);
    ensure(phase, "*");
  }
  for (const store::StoredAssignment& a : data.assignments) {
    ensure(a.phase, a.condition).assignments++;
    ensure(a.phase, "*").assignments++;
  }
  for (const learning::RecordedDialog& d : data.dialogs) {
    const std::string key = KeyOf(d);
    for (ConditionFigures* c : {&ensure(d.phase, d.condition), &ensure(d.phase, "*")}) {
      for (const std::string& k : {key, std::string("all")}) {
        SuccessCell& cell = c->cells[k];
        ++cell.dialogs;
        if (d.Acted()) {
          ++cell.acted;
          cell.outcomes.push_back(d.Succeeded() ? 1.0 : 0.0);
          if (d.Succeeded()) {
            ++cell.succeeded;
            cell.clarification.push_back(ClarificationQuestions(d));
          }
        } else if (d.status != "answered") {
          ++cell.abandoned;
        }
      }
    }
  }
  for (const store::StoredSurvey& s : data.surveys)
    for (ConditionFigures* c : {&ensure(s.phase, s.condition), &ensure(s.phase, "*")})
      for (size_t i = 0; i < s.likert.size(); ++i)
        if (s.likert[i]) c->likert[i].push_back(*s.likert[i]);

  // The baseline and the tests against it.
  const ConditionFigures* base = nullptr;
  if (!options.baseline.empty()) {
    auto slash = options.baseline.find('/');
    base = out.Find(options.baseline.substr(0, slash),
                    slash == std::string::npos ? "initial" : options.baseline.substr(slash + 1));
  } else {
    // The first "initial" condition that acted at all (an init phase has no dialogs to compare), else the first that did.
    auto acted = [](const ConditionFigures& c) {
      auto it = c.cells.find("all");
      return it != c.cells.end() && it->second.acted > 0;
    };
    for (const ConditionFigures& c : out.conditions)
      if (!base && c.condition == "initial" && acted(c)) base = &c;
    for (const ConditionFigures& c : out.conditions)
      if (!base && c.condition != "*" && acted(c)) base = &c;
  }
  if (base) {
    out.baseline = base->phase + "/" + base->condition;
    const ConditionFigures baseline = *base;  // a copy: the loop below writes into the vector
    auto cell = [](const ConditionFigures& c, const char* key) {
      auto it = c.cells.find(key);
      return it == c.cells.end() ? SuccessCell() : it->second;
    };
    for (ConditionFigures& c : out.conditions) {
      if (c.condition == "*" && c.phase == baseline.phase) continue;
      c.welch["success"] = WelchTest(cell(c, "all").outcomes, cell(baseline, "all").outcomes);
      c.welch["clarification"] = WelchTest(cell(c, "all").clarification, cell(baseline, "all").clarification);
      for (size_t i = 0; i < store::kSurveyItems.size(); ++i)
        c.welch[store::kSurveyItems[i]] = WelchTest(c.likert[i], baseline.likert[i]);
    }
  }

  // Workers: every concept answer against the other workers' majority.
  std::map<std::pair<std::string, int>, std::pair<int, int>> votes;
  for (const learning::RecordedDialog& d : data.dialogs)
    for (const nlohmann::json& r : d.turns)
      EachLabel(r, [&](const std::string& p, int o, bool yes) {
        auto& v = votes[{p, o}];
        (yes ? v.first : v.second)++;
      });
  std::map<std::string, WorkerFigures> workers;
  for (const learning::RecordedDialog& d : data.dialogs) {
    WorkerFigures& w = workers[d.worker];
    w.worker = d.worker;
    if (std::find(w.phases.begin(), w.phases.end(), d.phase) == w.phases.end()) w.phases.push_back(d.phase);
    ++w.dialogs;
    w.acted += d.Acted();
    w.succeeded += d.Succeeded();
    w.turns += d.WorkerTurns();
    for (const nlohmann::json& r : d.turns)
      EachLabel(r, [&](const std::string& p, int o, bool yes) {
        auto [pos, neg] = votes[{p, o}];
        (yes ? pos : neg)--;
        const int majority = pos > neg ? 1 : neg > pos ? -1 : 0;
        w.labels.push_back({p, o, yes, majority});
        if (majority != 0) {
          ++w.decided;
          w.agreeing += (majority > 0) == yes;
        }
      });
  }
  for (auto& [id, w] : workers) {
    w.flagged = w.decided >= options.min_labels && w.Agreement() < options.min_agreement;
    out.workers.push_back(std::move(w));
  }
  return out;
}

}  // namespace gda::report
