// `gda approve --data-dir D --batch Batch_results.csv --out decisions.csv`:
// matches an MTurk batch results file to the stored assignments by assignment
// id and completion code and writes it back with the Approve / Reject columns
// the requester site takes (every row with its reason in gda.Reason), plus
// bonus and block lists as CSV for the workers the report flags.
#include <filesystem>
#include <iostream>

#include "agent/world/csv_reader.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"
#include "server/cli/store_flags.h"
#include "server/report/approval.h"
#include "server/report/csv_file.h"
#include "server/store/research_tables.h"

namespace gda::cli {

class ApproveCommand : public Command {
 public:
  std::string Name() const override { return "approve"; }
  std::string Synopsis() const override {
    return "gda approve --data-dir D --batch Batch_results.csv --out decisions.csv [--bonus FILE] [--block FILE] "
           "[--reject-below-agreement X]";
  }
  std::string Summary() const override { return "Approve/Reject (with reasons) for an MTurk batch results file"; }
  void DefineFlags(FlagSet& flags) override {
    store_.Define(flags);
    flags.Add("batch", &batch_, "the batch results CSV downloaded from MTurk's requester site");
    flags.Add("out", &out_, "the same rows with Approve, Reject and gda.Reason columns, for upload");
    flags.Add("bonus", &bonus_, "bonus list CSV (default: beside --out, bonus.csv)");
    flags.Add("block", &block_, "block list CSV of the workers the report flags (default: beside --out, block.csv)");
    flags.Add("code-column", &options_.code_column, "the batch column holding the submitted completion code");
    flags.Add("reject-below-agreement", &options_.reject_below_agreement,
              "attention rule: reject workers whose object answers agree with the others less (0: no rule)");
    flags.Add("min-agreement", &figure_options_.min_agreement, "the report's flag for the block list");
    flags.Add("min-labels", &figure_options_.min_labels, "answers with a majority a worker needs before either rule applies");
    flags.Add("include-pilot", &include_pilot_, "consider pilot-mode assignments too");
  }
  int Run() override {
    if (batch_.empty() || out_.empty()) return Fail(Status::InvalidArgument("give --batch FILE and --out FILE"));
    auto batch = world::ReadCsv(batch_);
    if (!batch.ok()) return Fail(batch.status());
    for (const char* need : {"AssignmentId", "WorkerId"})
      if (std::find(batch->header.begin(), batch->header.end(), need) == batch->header.end())
        return Fail(Status::InvalidArgument(batch_ + ": no " + need + " column (is it an MTurk batch results file?)"));
    std::vector<report::BatchRow> rows;
    for (const world::CsvRow& r : batch->rows) {
      report::BatchRow row;
      for (size_t i = 0; i < batch->header.size(); ++i) row[batch->header[i]] = r.fields[i];
      rows.push_back(std::move(row));
    }
    auto db = store_.Open();
    if (!db.ok()) return Fail(db.status());
    auto data = store::LoadResearchData(**db, {{}, include_pilot_});
    if (!data.ok()) return Fail(data.status());
    auto phases = store::PhaseNames(**db);
    if (!phases.ok()) return Fail(phases.status());
    options_.attention_min_labels = figure_options_.min_labels;
    report::ReportFigures figures = report::ComputeFigures(*data, *phases, figure_options_);
    report::Approval approval = report::Decide(rows, *data, figures, options_);

    std::vector<std::string> header;
    for (const std::string& h : batch->header)
      if (h != "Approve" && h != "Reject" && h != "gda.Reason") header.push_back(h);
    std::vector<std::string> out_header = header;
    out_header.insert(out_header.end(), {"Approve", "Reject", "gda.Reason"});
    report::CsvFile out(out_, out_header);
    int approved = 0, rejected = 0, undecided = 0;
    for (size_t i = 0; i < rows.size(); ++i) {
      std::vector<std::string> cells;
      for (const std::string& h : header) cells.push_back(rows[i][h]);
      const report::Decision& d = approval.decisions[i];
      cells.push_back(d.decided && d.approve ? "x" : "");
      cells.push_back(d.decided && !d.approve ? d.reason : "");
      cells.push_back(d.reason);
      out.Row(cells);
      (d.decided ? (d.approve ? approved : rejected) : undecided)++;
    }
    if (Status s = out.Close(); !s.ok()) return Fail(s);
    const std::string dir = std::filesystem::path(out_).parent_path().string();
    auto beside = [&](const std::string& name) { return dir.empty() ? name : dir + "/" + name; };
    for (auto [path, list] : {std::pair{bonus_.empty() ? beside("bonus.csv") : bonus_, &approval.bonus},
                              std::pair{block_.empty() ? beside("block.csv") : block_, &approval.block}}) {
      report::CsvFile f(path, {"WorkerId", "AssignmentId", "Reason"});
      for (const report::ListEntry& e : *list) f.Row({e.worker, e.assignment_id, e.reason});
      if (Status s = f.Close(); !s.ok()) return Fail(s);
    }
    std::cout << rows.size() << " rows: " << approved << " approved, " << rejected << " rejected, " << undecided
              << " not submitted; " << approval.bonus.size() << " on the bonus list, " << approval.block.size()
              << " on the block list -> " << out_ << "\n";
    return 0;
  }

 private:
  static int Fail(const Status& s) {
    std::cerr << "gda approve: " << s.message() << "\n";
    return 1;
  }
  StoreFlags store_;
  std::string batch_, out_, bonus_, block_;
  report::ApprovalOptions options_;
  report::FigureOptions figure_options_;
  bool include_pilot_ = false;
};

GDA_DEFINE_COMMAND_FACTORY(ApproveCommand)

}  // namespace gda::cli
