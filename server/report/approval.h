// Deciding whom to pay: each row of an MTurk batch results file is matched to
// the stored assignment by assignment id and completion code and gets Approve
// or Reject, each with its reason (missing or wrong code, an assignment this
// service never served, no finished dialog, a failed attention rule). Workers
// the report flags (concept answers that disagree with the other workers) go
// to the block list, and only they; approved workers whose every task was done
// right go to the bonus list. Pure (values in, values out).
#ifndef GDA_SERVER_REPORT_APPROVAL_H_
#define GDA_SERVER_REPORT_APPROVAL_H_

#include <map>
#include <string>
#include <vector>

#include "server/report/report_figures.h"
#include "server/store/research_tables.h"

namespace gda::report {

// One row of Batch_results.csv: the fields named by its header.
using BatchRow = std::map<std::string, std::string>;

struct ApprovalOptions {
  std::string code_column = "Answer.completionCode";  // the HIT form's field (web/index.html)
  // Attention rule: reject workers whose concept answers agree with the other
  // workers' majority less than this (0: no such rule), once they gave
  // `attention_min_labels` answers that have a majority.
  double reject_below_agreement = 0;
  int attention_min_labels = 5;
};

struct Decision {
  std::string assignment_id, worker;
  bool decided = false;  // false: the row was not Submitted (already approved or rejected)
  bool approve = false;
  std::string reason;    // why, for every row
};

struct ListEntry {
  std::string worker, assignment_id, reason;
};

struct Approval {
  std::vector<Decision> decisions;  // one per batch row, in order
  std::vector<ListEntry> bonus, block;
};

Approval Decide(const std::vector<BatchRow>& batch, const store::ResearchData& data, const ReportFigures& figures,
                const ApprovalOptions& options);

}  // namespace gda::report

#endif  // GDA_SERVER_REPORT_APPROVAL_H_
