// `gda import-study DIR... --phase NAME [--condition NAME] [--json]`: reads the
// original studies' condition folders (logs/, user_data/) into the store as a
// phase's conversations, one transaction per worker; importing a folder again
// adds nothing. A progress bar on a terminal's stderr; a JSON line of counts
// on stdout; each skipped file as "path:line: what" on stderr.
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <iostream>

#include "server/cli/command.h"
#include "server/cli/commands.h"
#include "server/cli/progress_bar.h"
#include "server/cli/store_flags.h"
#include "server/store/study_import.h"

namespace gda::cli {
namespace {

constexpr int kMaxFolders = 8;  // FlagSet positionals are declared one by one

}  // namespace

class ImportStudyCommand : public Command {
 public:
  std::string Name() const override { return "import-study"; }
  std::string Synopsis() const override {
    return "gda import-study DIR... --phase NAME [--condition NAME] [--shape paper|random|init] [--json]";
  }
  std::string Summary() const override {
    return "import the original studies' conversations (logs/, user_data/ of condition folders) as a phase";
  }
  void DefineFlags(FlagSet& flags) override {
    folders_.resize(kMaxFolders);
    flags.AddPositional("DIR", &folders_[0], "a condition folder with logs/ and user_data/, e.g. study/icra2019/fold0/train");
    for (int i = 1; i < kMaxFolders; ++i)
      flags.AddPositional("DIR", &folders_[i], "more condition folders, up to " + std::to_string(kMaxFolders) + " in all",
                          /*required=*/false);
    flags.Add("phase", &options_.phase, "the phase the conversations join; created if missing");
    flags.Add("condition", &options_.condition, "the agent condition the workers are recorded under");
    flags.Add("snapshot", &options_.snapshot, "the snapshot id a new phase names for that condition");
    flags.Add("shape", &shape_, "paper, random or init (default: from each folder's path: v2 random, init init)");
    flags.Add("json", &json_, "put the skipped files' errors in the JSON line instead of on stderr");
    store_.Define(flags);
  }

  int Run() override {
    if (options_.phase.empty()) return Fail(Status::InvalidArgument("--phase NAME is required"));
    if (!shape_.empty()) {
      options_.shape = learning::StudyShapeFromName(shape_);
      if (!options_.shape) return Fail(Status::InvalidArgument("--shape must be paper, random or init"));
    }
    std::vector<std::string> folders;
    for (const std::string& f : folders_)
      if (!f.empty()) folders.push_back(f);
    auto db = store_.Open();
    if (!db.ok()) return Fail(db.status());
    const auto start = std::chrono::steady_clock::now();
    ProgressBar bar("import-study");
    auto counts = store::ImportStudyFolders(**db, folders, options_,
                                            [&bar](size_t done, size_t total) { bar.Draw(done, total); });
    bar.Finish();
    if (!counts.ok()) return Fail(counts.status());
    if (!json_)
      for (const std::string& e : counts->errors) std::cerr << "gda import-study: skipped " << e << "\n";
    nlohmann::json out = counts->ToJson();
    out["phase"] = options_.phase;
    if (json_) out["errors"] = counts->errors;
    out["seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    std::cout << out.dump() << "\n";
    return 0;
  }

 private:
  static int Fail(const Status& s) {
    std::cerr << "gda import-study: " << s.message() << "\n";
    return 1;
  }

  std::vector<std::string> folders_;
  std::string shape_;
  bool json_ = false;
  store::StudyImportOptions options_;
  StoreFlags store_;
};

GDA_DEFINE_COMMAND_FACTORY(ImportStudyCommand)

}  // namespace gda::cli
