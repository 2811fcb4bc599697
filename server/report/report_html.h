// Writes a `gda report` folder: index.html (self-contained: styles and SVG
// plots inline, object photos copied beside it under img/, no script, no
// network) and one CSV per table. The figures come computed; this only lays
// them out. Overwrites files of the same names in the folder.
#ifndef GDA_SERVER_REPORT_REPORT_HTML_H_
#define GDA_SERVER_REPORT_REPORT_HTML_H_

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agent/util/status.h"
#include "server/report/report_figures.h"

namespace gda::report {

// One snapshot of the chain with the validation figures its manifest records.
struct CurvePoint {
  std::string label;  // folder name
  std::string id;
  bool has_validation = false;
  int commands = 0;
  double full_task = 0, action = 0, parsed = 0, concept_auc = 0;
};

// A predicate's objects ranked by a snapshot's confidence, best first.
struct ConceptRanking {
  std::string predicate;
  std::vector<std::pair<int, double>> objects;  // (oidx, confidence)
};

// A `gda simulate` summary line ({"walking": {...}, ...}) and where it came from.
struct SimulationSummary {
  std::string source;
  nlohmann::json summary;
};

struct ReportInputs {
  const ReportFigures* figures = nullptr;
  std::vector<std::string> phases;
  std::vector<CurvePoint> curve;
  std::string concepts_from;  // the snapshot the rankings come from ("" none)
  std::vector<ConceptRanking> concepts;
  std::vector<SimulationSummary> simulations;
  std::map<int, std::string> object_names;   // oidx -> name
  std::map<int, std::string> object_photos;  // oidx -> photo file to copy
  int concepts_shown = 8;                    // objects per predicate in the page (the CSV has all)
};

Status WriteReport(const ReportInputs& in, const std::string& out_dir);

}  // namespace gda::report

#endif  // GDA_SERVER_REPORT_REPORT_HTML_H_
