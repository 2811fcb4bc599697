// The figures of `gda report`, computed from a study read back from the store:
// per phase and condition the dialogs, success per task type with a 95 %
// interval (among dialogs that ended with an action; abandoned ones counted
// apart), clarification questions in successful dialogs (the paper's Table
// II), survey means and sds (Table III) and Welch's t-test p-values against a
// baseline condition; per worker the concept answers and their agreement with
// the other workers' majority, turns and success, flagged below a threshold.
// Pure (values in, values out).
#ifndef GDA_SERVER_REPORT_REPORT_FIGURES_H_
#define GDA_SERVER_REPORT_REPORT_FIGURES_H_

#include <array>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "server/store/research_tables.h"

namespace gda::report {

// The task types by the drawn action, and "all".
inline constexpr std::array<const char*, 4> kTaskKeys = {"walk", "bring", "move", "all"};

struct SuccessCell {
  int dialogs = 0;
  int acted = 0;      // ended with an action
  int abandoned = 0;  // ended (or stopped) without one; init-phase answers are neither
  int succeeded = 0;  // the action and its roles equal the drawn task
  std::vector<double> outcomes;       // 1/0 per acted dialog (for Welch)
  std::vector<double> clarification;  // questions per successful dialog
  double Success() const { return acted ? static_cast<double>(succeeded) / acted : 0.0; }
  std::pair<double, double> Interval() const;  // 95 % Wilson
  double MeanClarification() const;
  nlohmann::json ToJson() const;
};

struct Welch {
  double t = 0, df = 0, p = 1;
  bool valid = false;  // both samples have two values and some variance
};
// Welch's unequal-variance t-test, two-sided p from Boost.Math's Student's t.
Welch WelchTest(const std::vector<double>& a, const std::vector<double>& b);

struct ConditionFigures {
  std::string phase, condition;  // condition "*": every condition of the phase
  std::map<std::string, SuccessCell> cells;  // kTaskKeys
  std::array<std::vector<double>, 7> likert;  // 1..7 answers per store::kSurveyItems item
  int assignments = 0;
  // Against the baseline: "success", "clarification", and each survey item.
  std::map<std::string, Welch> welch;
};

struct LabelAnswer {
  std::string predicate;
  int oidx = -1;
  bool label = false;
  int majority = 0;  // the other workers' majority: +1 applies, -1 not, 0 tied or none
};

struct WorkerFigures {
  std::string worker;
  std::vector<std::string> phases;
  int dialogs = 0, acted = 0, succeeded = 0, turns = 0;
  std::vector<LabelAnswer> labels;
  int agreeing = 0, decided = 0;  // labels that agree with a (non-tied) majority, of those with one
  bool flagged = false;
  double Agreement() const { return decided ? static_cast<double>(agreeing) / decided : 1.0; }
};

struct FigureOptions {
  // Baseline for the Welch tests as "PHASE/CONDITION"; "" picks the first
  // condition named "initial" whose dialogs ended with actions (in phase
  // order; an init phase has none), else the first condition that has some.
  std::string baseline;
  double min_agreement = 0.6;  // workers below this share of agreeing labels are flagged
  int min_labels = 5;          // ... when they gave at least this many decided labels
};

struct ReportFigures {
  std::vector<ConditionFigures> conditions;  // per (phase, condition) in phase order, then per phase "*"
  std::string baseline;                      // "PHASE/CONDITION" used
  std::vector<WorkerFigures> workers;        // by worker id
  // {"phases": {NAME: {"walk": {...}, ..., "all": ..., "conditions": {C: {...}}}}}
  nlohmann::json PhasesJson() const;
  const ConditionFigures* Find(const std::string& phase, const std::string& condition) const;
};

// Clarification questions of one dialog: agent outputs after worker inputs that
// ask about the task or a new word (not concept questions, not the final statement).
int ClarificationQuestions(const learning::RecordedDialog& d);

ReportFigures ComputeFigures(const store::ResearchData& data, const std::vector<std::string>& phase_order,
                             const FigureOptions& options);

}  // namespace gda::report

#endif  // GDA_SERVER_REPORT_REPORT_FIGURES_H_
