// `gda calibrate-workers --data-dir D --from PHASE[,...] --out FILE.json`:
// estimates from stored conversations (the drawn task as the truth) how real
// workers answered each kind of question and when they quit, writes the
// WorkerModel that `gda simulate --worker-model` samples from, prints its table.
#include <iostream>
#include <sstream>

#include "agent/sim/worker_model.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"
#include "server/cli/store_flags.h"
#include "server/store/research_tables.h"

namespace gda::cli {

class CalibrateWorkersCommand : public Command {
 public:
  std::string Name() const override { return "calibrate-workers"; }
  std::string Synopsis() const override {
    return "gda calibrate-workers --data-dir D --from PHASE[,PHASE...] --out FILE.json [--json]";
  }
  std::string Summary() const override { return "estimate how real workers answered, for simulated workers"; }
  void DefineFlags(FlagSet& flags) override {
    store_.Define(flags);
    flags.Add("from", &from_, "phases whose dialogs (done or exited) are the evidence, comma-separated");
    flags.Add("out", &out_, "the worker model file to write (JSON)");
    flags.Add("rebuilt-by", &rebuilt_by_, "what to record as the command that rebuilt the file (default: this one)");
    flags.Add("json", &json_, "print the model as JSON instead of the table");
  }
  int Run() override {
    std::vector<std::string> phases;
    std::stringstream in(from_);
    for (std::string p; std::getline(in, p, ',');)
      if (!p.empty()) phases.push_back(p);
    if (phases.empty() || out_.empty()) return Fail(Status::InvalidArgument("give --from PHASES and --out FILE.json"));
    auto db = store_.Open();
    if (!db.ok()) return Fail(db.status());
    auto data = store::LoadResearchData(**db, {phases, false});
    if (!data.ok()) return Fail(data.status());
    sim::WorkerModel model = sim::CalibrateWorkers(data->dialogs);
    if (model.dialogs == 0) return Fail(Status::NotFound("no finished dialogs in " + from_));
    model.phases = phases;
    model.rebuilt_by = !rebuilt_by_.empty() ? rebuilt_by_
                                            : "gda calibrate-workers --data-dir " + store_.data_dir + " --from " + from_ +
                                                  " --out " + out_;
    if (Status s = model.Save(out_); !s.ok()) return Fail(s);
    if (json_) std::cout << model.ToJson().dump() << "\n";
    else std::cout << model.Table() << "written to " << out_ << "\n";
    return 0;
  }

 private:
  static int Fail(const Status& s) {
    std::cerr << "calibrate-workers: " << s.message() << "\n";
    return 1;
  }
  StoreFlags store_;
  std::string from_, out_, rebuilt_by_;
  bool json_ = false;
};

GDA_DEFINE_COMMAND_FACTORY(CalibrateWorkersCommand)

}  // namespace gda::cli
