#include "server/report/approval.h"

#include <cstdio>
#include <set>
#include <unordered_map>

#include "agent/util/strings.h"

namespace gda::report {
namespace {

std::string Field(const BatchRow& row, const std::string& name) {
  auto it = row.find(name);
  return it == row.end() ? "" : std::string(Trim(it->second));
}

std::string Percent(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f%%", 100 * x);
  return buf;
}

}  // namespace

Approval Decide(const std::vector<BatchRow>& batch, const store::ResearchData& data, const ReportFigures& figures,
                const ApprovalOptions& options) {
  std::unordered_map<std::string, const store::StoredAssignment*> by_id;
  for (const store::StoredAssignment& a : data.assignments) by_id[a.assignment_id] = &a;
  struct Work {
    int dialogs = 0, finished = 0, right = 0;
  };
  std::unordered_map<int64_t, Work> work;  // assignments.id -> its dialogs
  for (const learning::RecordedDialog& d : data.dialogs) {
    Work& w = work[d.assignment];
    ++w.dialogs;
    // Finished: the agent acted, or the worker worked on it before leaving.
    if (d.Acted() || ((d.status == "exited" || d.status == "answered") && d.WorkerTurns() > 0)) ++w.finished;
    w.right += d.Succeeded();
  }
  std::unordered_map<std::string, const WorkerFigures*> workers;
  for (const WorkerFigures& w : figures.workers) workers[w.worker] = &w;

  Approval out;
  std::set<std::string> blocked, bonused;
  for (const BatchRow& row : batch) {
    Decision d{Field(row, "AssignmentId"), Field(row, "WorkerId"), true, false, ""};
    const std::string status = Field(row, "AssignmentStatus");
    const std::string code = Field(row, options.code_column);
    auto it = by_id.find(d.assignment_id);
    const WorkerFigures* wf = workers.count(d.worker) ? workers[d.worker] : nullptr;
    if (!status.empty() && status != "Submitted") {
      d.decided = false;
      d.reason = "already " + status + ": no decision";
    } else if (d.assignment_id.empty()) {
      d.reason = "no AssignmentId in the row";
    } else if (it == by_id.end()) {
      d.reason = "wrong completion code: assignment " + d.assignment_id + " was never served by this service";
    } else if (code.empty()) {
      d.reason = "missing completion code";
    } else if (it->second->completion_code.empty()) {
      d.reason = "wrong completion code: none was issued for this assignment (its work was not done)";
    } else if (code != it->second->completion_code) {
      d.reason = "wrong completion code: '" + code + "' is not the code issued for this assignment";
    } else if (!d.worker.empty() && d.worker != it->second->worker) {
      d.reason = "wrong completion code: issued to worker " + it->second->worker + ", submitted by " + d.worker;
    } else if (work[it->second->id].finished == 0) {
      d.reason = "no finished dialog: no task reached an action or was worked on";
    } else if (options.reject_below_agreement > 0 && wf && wf->decided >= options.attention_min_labels &&
               wf->Agreement() < options.reject_below_agreement) {
      d.reason = "failed attention rule: " + Percent(wf->Agreement()) + " of " + std::to_string(wf->decided) +
                 " object answers agree with the other workers (needs " + Percent(options.reject_below_agreement) + ")";
    } else {
      const Work& w = work[it->second->id];
      d.approve = true;
      d.reason = "code matches; " + std::to_string(w.finished) + " of " + std::to_string(w.dialogs) +
                 " tasks finished, " + std::to_string(w.right) + " done right";
      if (w.right == w.dialogs && w.dialogs > 0 && bonused.insert(d.worker).second)
        out.bonus.push_back({d.worker, d.assignment_id, "every task done right (" + std::to_string(w.right) + ")"});
    }
    if (wf && wf->flagged && blocked.insert(d.worker).second)
      out.block.push_back({d.worker, d.assignment_id,
                           "flagged by the report: " + Percent(wf->Agreement()) + " of " + std::to_string(wf->decided) +
                               " object answers agree with the other workers"});
    out.decisions.push_back(std::move(d));
  }
  return out;
}

}  // namespace gda::report
