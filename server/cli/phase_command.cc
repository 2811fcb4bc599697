// `gda phase create|open|close|list`: the researchers' phases. A phase binds
// the agent snapshot(s) it serves (one per condition; a worker is assigned one
// at random), the task split, the nearby objects and the HIT shape.
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "agent/dialog/agent_model.h"
#include "agent/util/strings.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"
#include "server/cli/store_flags.h"
#include "server/cli/world_flags.h"
#include "server/store/phase_tables.h"

namespace gda::cli {

class PhaseCommand : public Command {
 public:
  std::string Name() const override { return "phase"; }
  std::string Synopsis() const override {
    return "gda phase create|open|close|list [NAME] [--shape paper|random|init] [--split S] [--snapshot ID | "
           "--condition NAME=SNAPSHOT ...] [--nearby 10,3,...]";
  }
  std::string Summary() const override { return "create, open, close and list the study's phases"; }
  void DefineFlags(FlagSet& flags) override {
    flags.AddPositional("action", &action_, "create, open, close or list");
    flags.AddPositional("name", &name_, "the phase (not for list)", /*required=*/false);
    flags.Add("shape", &phase_.shape, "paper: walk, deliver, relocate in order; random: one task; init: command + rephrasing, no dialog");
    flags.Add("split", &phase_.split, "task split drawn from: init, train or test");
    flags.Add("snapshot", &snapshot_, "the agent snapshot of a one-condition phase");
    flags.Add("condition", &conditions_, "NAME=SNAPSHOT, repeatable: agent conditions a worker is drawn into (test phases)");
    flags.Add("nearby", &nearby_, "comma-separated objects shown for concept questions (fold0 by default)");
    flags.Add("max-turns", &phase_.max_turns, "worker turns before 'end task' is offered");
    flags.Add("allow-repeat-workers", &allow_repeat_, "do not turn away workers of earlier assignments");
    flags.Add("json", &json_, "list: print JSON");
    flags.Add("force", &force_, "serve a snapshot that its retraining marked not promotable (worse than its parent)");
    store_.Define(flags);
    world_.Define(flags);  // a snapshot folder is loaded against this world before it is admitted
  }

  int Run() override {
    auto db = store_.Open();
    if (!db.ok()) return Fail(db.status());
    store::Database& d = **db;
    if (action_ == "list") return List(d);
    if (name_.empty()) return Fail(Status::InvalidArgument("phase " + action_ + " needs a NAME"));
    if (action_ == "open" || action_ == "close") {
      Status s = store::SetPhaseStatus(d, name_, action_ == "open" ? "open" : "closed");
      if (!s.ok()) return Fail(s);
      std::cout << "phase " << name_ << ": " << (action_ == "open" ? "open" : "closed") << "\n";
      return 0;
    }
    if (action_ != "create") return Fail(Status::InvalidArgument("unknown action '" + action_ + "'; see --help"));
    phase_.name = name_;
    phase_.turn_away_repeat = !allow_repeat_;
    for (const std::string& n : Split(nearby_, ',')) {
      if (n.empty()) continue;
      try {
        phase_.nearby.push_back(std::stoi(n));
      } catch (const std::exception&) {
        return Fail(Status::InvalidArgument("--nearby: '" + n + "' is not an object index"));
      }
    }
    for (const std::string& c : conditions_) {
      size_t eq = c.find('=');
      if (eq == std::string::npos) return Fail(Status::InvalidArgument("--condition wants NAME=SNAPSHOT, not '" + c + "'"));
      phase_.conditions.push_back({c.substr(0, eq), c.substr(eq + 1)});
    }
    if (phase_.conditions.empty()) phase_.conditions.push_back({"default", snapshot_});
    for (auto& condition : phase_.conditions) {
      auto id = AdmitSnapshot(condition.snapshot);
      if (!id.ok()) return Fail(id.status());
      condition.snapshot = *id;
    }
    Status s = store::InsertPhase(d, phase_);
    if (!s.ok()) return Fail(s);
    std::cout << "phase " << name_ << ": created (" << phase_.shape << ", split " << phase_.split << ", "
              << phase_.conditions.size() << " condition(s)); open it with `gda phase open " << name_ << "`\n";
    return 0;
  }

 private:
  // A condition's snapshot: "seed", an id under DATA_DIR/snapshots, or a
  // snapshot folder (gda retrain --out), which is refused when its retraining
  // marked it not promotable (unless --force) or when it does not load as
  // `gda serve` will load it, and is copied to DATA_DIR/snapshots/<id>.
  // Returns the id the phase records.
  Result<std::string> AdmitSnapshot(const std::string& value) {
    namespace fs = std::filesystem;
    std::error_code ec;
    if (value == "seed") return value;
    if (!fs::is_directory(value, ec)) {
      // An id already installed; anything else is a typo, not a phase that fails its first worker.
      if (fs::exists(fs::path(store_.data_dir) / "snapshots" / value / "manifest.json", ec)) return value;
      return Status::InvalidArgument("'" + value + "' is not a snapshot folder, nor a snapshot id installed under " +
                                     store_.data_dir + "/snapshots (use seed, a folder from gda retrain --out, or " +
                                     "gda snapshot seed --out DIR)");
    }
    std::ifstream in(value + "/manifest.json");
    nlohmann::json manifest = nlohmann::json::parse(in, nullptr, false);
    if (manifest.is_discarded() || !manifest.is_object() || !manifest.contains("id") || !manifest["id"].is_string())
      return Status::InvalidArgument(value + ": not an agent snapshot (no readable manifest.json with an id)");
    const std::string id = manifest["id"].get<std::string>();
    if (manifest.value("promotable", true) == false && !force_)
      return Status::InvalidArgument(value + " (" + id +
                                        ") is marked not promotable: its validation figures are worse than its "
                                        "parent's (see manifest.json retrain.validation); pass --force to serve it");
    const fs::path dest = fs::path(store_.data_dir) / "snapshots" / id;
    if (fs::exists(dest / "manifest.json", ec)) return id;  // content-addressed: already there
    if (!world_loaded_) {
      auto w = world_.Load();
      if (!w.ok()) return w.status();
      world_loaded_ = std::make_shared<const gda::world::World>(std::move(*w));
    }
    auto agent = dialog::AgentModel::Load(value, world_loaded_, /*word_vectors=*/false);
    if (!agent.ok()) return Status::InvalidArgument(value + ": cannot be served: " + agent.status().message());
    fs::create_directories(dest.parent_path(), ec);
    const fs::path tmp = dest.string() + ".tmp";
    fs::remove_all(tmp, ec);
    fs::copy(value, tmp, fs::copy_options::recursive, ec);
    if (ec) return Status::IoError("copying " + value + " to " + tmp.string() + ": " + ec.message());
    fs::rename(tmp, dest, ec);
    if (ec) return Status::IoError("installing " + dest.string() + ": " + ec.message());
    return id;
  }

  int List(store::Database& d) {
    auto phases = store::ListPhases(d);
    if (!phases.ok()) return Fail(phases.status());
    nlohmann::json all = nlohmann::json::array();
    for (const store::PhaseRow& p : *phases) {
      auto progress = store::PhaseProgress(d, p.name);
      if (!progress.ok()) return Fail(progress.status());
      nlohmann::json j = p.ToJson();
      j["progress"] = *progress;
      all.push_back(j);
      if (!json_)
        std::cout << p.name << "\t" << p.status << "\t" << p.shape << "\t" << p.split << "\t"
                  << (*progress)["assignments"] << " started, " << (*progress)["submitted"] << " submitted\n";
    }
    if (json_) std::cout << all.dump(2) << "\n";
    return 0;
  }
  static int Fail(const Status& s) {
    std::cerr << "gda phase: " << s.message() << "\n";
    return 1;
  }

  std::string action_, name_, snapshot_ = "seed", nearby_ = "10,3,27,7,18,2,20,17";
  WorldFlags world_;
  std::shared_ptr<const gda::world::World> world_loaded_;
  std::vector<std::string> conditions_;
  bool force_ = false;
  bool allow_repeat_ = false, json_ = false;
  store::PhaseRow phase_;
  StoreFlags store_;
};

GDA_DEFINE_COMMAND_FACTORY(PhaseCommand)

}  // namespace gda::cli
