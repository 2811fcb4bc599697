// `gda report --data-dir D --out DIR [--phase P...] [--simulation FILE...]
// [--snapshots DIR...] [--json]`: the study's tables and pictures as a folder
// that opens from disk (index.html, a CSV per table, the object photos): per
// phase and condition success with 95 % intervals and clarification questions
// (Table II), survey means (Table III), Welch's t-tests against a baseline,
// the learning curve over a snapshot chain, learned concepts as ranked photos
// (Figure 4), and per worker their concept answers, agreement and success.
#include <spdlog/spdlog.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

#include "agent/dialog/agent_model.h"
#include "agent/util/strings.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"
#include "server/cli/store_flags.h"
#include "server/cli/world_flags.h"
#include "server/report/report_figures.h"
#include "server/report/report_html.h"
#include "server/store/research_tables.h"

namespace gda::cli {
namespace {

std::vector<std::string> SplitAll(const std::vector<std::string>& values) {
  std::vector<std::string> out;
  for (const std::string& v : values)
    for (const std::string& part : Split(v, ','))
      if (!Trim(part).empty()) out.emplace_back(Trim(part));
  return out;
}

// The validation a snapshot's manifest records, or its child's parent_validation.
Result<report::CurvePoint> ReadCurvePoint(const std::string& dir, nlohmann::json* manifest) {
  std::ifstream in(dir + "/manifest.json");
  if (!in) return Status::NotFound("no manifest.json in " + dir);
  *manifest = nlohmann::json::parse(in, nullptr, false);
  if (manifest->is_discarded() || !manifest->is_object()) return Status::Corruption(dir + "/manifest.json: not JSON");
  report::CurvePoint p;
  p.label = std::filesystem::path(dir).lexically_normal().filename().string();
  if (p.label.empty()) p.label = std::filesystem::path(dir).lexically_normal().parent_path().filename().string();
  p.id = manifest->value("id", "");
  return p;
}

void SetValidation(const nlohmann::json& v, report::CurvePoint* p) {
  if (!v.is_object()) return;
  p->has_validation = true;
  p->commands = v.value("commands", 0);
  p->full_task = v.value("full_task", 0.0);
  p->action = v.value("action", 0.0);
  p->parsed = v.value("parsed", 0.0);
  p->concept_auc = v.value("concept_auc", 0.0);
}

}  // namespace

class ReportCommand : public Command {
 public:
  std::string Name() const override { return "report"; }
  std::string Synopsis() const override {
    return "gda report --data-dir D --out DIR [--phase P...] [--simulation FILE...] [--snapshots DIR...] "
           "[--concepts SNAPSHOT] [--baseline PHASE/CONDITION] [--json]";
  }
  std::string Summary() const override { return "the paper's tables and pictures for phases, as HTML + CSV"; }
  void DefineFlags(FlagSet& flags) override {
    store_.Define(flags);
    flags.Add("out", &out_, "folder for index.html, the CSVs and img/ (created)");
    flags.Add("phase", &phases_, "phases to report (repeatable or comma-separated; default: every phase)");
    flags.Add("simulation", &simulations_, "gda simulate output whose last JSON line is shown (repeatable)");
    flags.Add("snapshots", &snapshots_, "snapshot folders of the chain in order, for the learning curve (repeatable)");
    flags.Add("concepts", &concepts_, "snapshot whose concept confidences rank the objects (default: the last --snapshots)");
    flags.Add("baseline", &baseline_,
              "PHASE/CONDITION the Welch tests compare against (default: the first 'initial' condition, in phase "
              "order, whose dialogs ended with actions)");
    flags.Add("min-agreement", &min_agreement_, "flag workers whose concept answers agree less with the majority");
    flags.Add("min-labels", &min_labels_, "... once they gave this many answers that have a majority");
    flags.Add("include-pilot", &include_pilot_, "count pilot-mode assignments too");
    flags.Add("json", &json_, "end with the per-phase figures as one JSON line");
    world_.Define(flags);
  }
  int Run() override {
    if (out_.empty()) return Fail(Status::InvalidArgument("give --out DIR"));
    auto start = std::chrono::steady_clock::now();
    auto db = store_.Open();
    if (!db.ok()) return Fail(db.status());
    std::vector<std::string> phases = SplitAll(phases_);
    auto all = store::PhaseNames(**db);
    if (!all.ok()) return Fail(all.status());
    if (phases.empty()) phases = *all;
    auto data = store::LoadResearchData(**db, {phases, include_pilot_});
    if (!data.ok()) return Fail(data.status());
    report::FigureOptions options{baseline_, min_agreement_, min_labels_};
    report::ReportFigures figures = report::ComputeFigures(*data, phases, options);
    if (!baseline_.empty() && figures.baseline.empty())
      return Fail(Status::NotFound("no baseline " + baseline_ + " among the phases reported"));

    report::ReportInputs in;
    in.figures = &figures;
    in.phases = phases;
    auto world = world_.Load();
    if (!world.ok()) return 1;
    for (const world::Object& o : world->objects().objects()) {
      in.object_names[o.oidx] = o.name;
      const std::string photo = world->objects().dir() + "/" + o.image;
      if (std::filesystem::exists(photo)) in.object_photos[o.oidx] = photo;
    }
    std::vector<std::string> snapshots = SplitAll(snapshots_);
    std::vector<nlohmann::json> manifests(snapshots.size());
    for (size_t i = 0; i < snapshots.size(); ++i) {
      auto p = ReadCurvePoint(snapshots[i], &manifests[i]);
      if (!p.ok()) return Fail(p.status());
      if (manifests[i].contains("retrain")) SetValidation(manifests[i]["retrain"].value("validation", nlohmann::json()), &*p);
      in.curve.push_back(*p);
    }
    for (size_t i = 0; i + 1 < snapshots.size(); ++i) {  // the seed snapshot has no validation of its own
      const nlohmann::json& child = manifests[i + 1];
      if (!in.curve[i].has_validation && child.contains("retrain") && child.value("parent", "") == in.curve[i].id)
        SetValidation(child["retrain"].value("parent_validation", nlohmann::json()), &in.curve[i]);
    }
    const std::string concepts = !concepts_.empty() ? concepts_ : snapshots.empty() ? "" : snapshots.back();
    if (!concepts.empty()) {
      auto shared = std::make_shared<const world::World>(std::move(*world));
      auto model = dialog::AgentModel::Load(concepts, shared, false);
      if (!model.ok()) return Fail(model.status());
      in.concepts_from = concepts;
      for (const std::string& p : (*model)->concepts().Predicates()) {
        report::ConceptRanking r{p, {}};
        for (const world::Object& o : shared->objects().objects())
          r.objects.push_back({o.oidx, (*model)->concepts().Confidence(p, o.oidx)});
        std::stable_sort(r.objects.begin(), r.objects.end(),
                         [](const auto& a, const auto& b) { return a.second > b.second; });
        in.concepts.push_back(std::move(r));
      }
    }
    for (const std::string& path : SplitAll(simulations_)) {
      std::ifstream f(path);
      if (!f) return Fail(Status::NotFound("cannot read --simulation " + path));
      nlohmann::json last;
      for (std::string line; std::getline(f, line);) {
        auto j = nlohmann::json::parse(line, nullptr, false);
        if (!j.is_discarded() && j.is_object()) last = j;
      }
      if (!last.is_object()) return Fail(Status::Corruption(path + ": no gda simulate JSON line"));
      in.simulations.push_back({path, last});
    }
    if (Status s = report::WriteReport(in, out_); !s.ok()) return Fail(s);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    int flagged = 0;
    for (const auto& w : figures.workers) flagged += w.flagged;
    std::cerr << "report: " << data->dialogs.size() << " dialogs, " << data->assignments.size() << " assignments, "
              << figures.workers.size() << " workers (" << flagged << " flagged) in " << seconds << " s -> " << out_
              << "/index.html\n";
    if (!json_) {
      for (const auto& c : figures.conditions) {
        std::cout << c.phase << " / " << c.condition;
        for (const char* k : report::kTaskKeys) {
          auto it = c.cells.find(k);
          if (it == c.cells.end() || !it->second.acted) continue;
          char buf[96];
          std::snprintf(buf, sizeof buf, "  %s %.3f (%d/%d)", k, it->second.Success(), it->second.succeeded,
                        it->second.acted);
          std::cout << buf;
        }
        std::cout << "\n";
      }
    } else {
      std::cout << figures.PhasesJson().dump() << "\n";
    }
    return 0;
  }

 private:
  static int Fail(const Status& s) {
    std::cerr << "gda report: " << s.message() << "\n";
    return 1;
  }
  StoreFlags store_;
  WorldFlags world_;
  std::string out_, concepts_, baseline_;
  std::vector<std::string> phases_, simulations_, snapshots_;
  double min_agreement_ = 0.6;
  int min_labels_ = 5;
  bool include_pilot_ = false, json_ = false;
};

GDA_DEFINE_COMMAND_FACTORY(ReportCommand)

}  // namespace gda::cli
