// gda_retrain_bench: the learning-between-phases figures of issue 10 on the
// real study folders. Imports the given condition folders into a fresh store
// (wall time), reads their conversations back, and retrains the Initial agent
// from them (wall time, threads, rounds), printing one line per stage and a
// JSON line.
//   gda_retrain_bench [--threads N] [--epochs N] [--import-only] STUDY_FOLDER...
//   e.g. gda_retrain_bench ../shared/data/study/icra2019/fold{0,1,2}/train
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "agent/dialog/agent_model.h"
#include "agent/learning/retrainer.h"
#include "server/store/conversation_tables.h"
#include "server/store/migrations.h"
#include "server/store/study_import.h"

namespace {
double Since(std::chrono::steady_clock::time_point t) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t).count();
}
}  // namespace

int main(int argc, char** argv) {
  using namespace gda;
  std::vector<std::string> folders;
  int threads = 2, epochs = 10;
  bool import_only = false;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc) threads = std::atoi(argv[++i]);
    else if (a == "--epochs" && i + 1 < argc) epochs = std::atoi(argv[++i]);
    else if (a == "--import-only") import_only = true;
    else folders.push_back(a);
  }
  if (folders.empty()) {
    std::cerr << "usage: gda_retrain_bench [--threads N] [--epochs N] [--import-only] STUDY_FOLDER...\n";
    return 2;
  }
  const std::string dir = std::filesystem::temp_directory_path() / ("gda_retrain_bench_" + std::to_string(getpid()));
  std::filesystem::create_directories(dir);
  auto db = store::Database::Open(dir + "/gda.sqlite3");
  auto migrations = store::ReadMigrations(std::string(GDA_SOURCE_DIR) + "/migrations");
  if (!db.ok() || !migrations.ok() || !store::ApplyMigrations(**db, *migrations).ok()) {
    std::cerr << "cannot create the store in " << dir << "\n";
    return 1;
  }
  auto t0 = std::chrono::steady_clock::now();
  store::StudyImportOptions io;
  io.phase = "bench";
  auto counts = store::ImportStudyFolders(**db, folders, io);
  if (!counts.ok()) {
    std::cerr << counts.status().message() << "\n";
    return 1;
  }
  const double import_s = Since(t0);
  std::printf("import: %lld sessions, %lld dialogs, %lld turns, %lld labels in %.2f s\n",
              static_cast<long long>(counts->sessions), static_cast<long long>(counts->dialogs),
              static_cast<long long>(counts->turns), static_cast<long long>(counts->labels), import_s);
  nlohmann::json line = {{"import_seconds", import_s}, {"sessions", counts->sessions}};
  if (!import_only) {
    auto world = world::World::Load({std::string(GDA_SOURCE_DIR) + "/data", std::string(GDA_SOURCE_DIR) + "/hits"});
    if (!world.ok()) return 1;
    auto shared = std::make_shared<const world::World>(std::move(*world));
    auto base = dialog::AgentModel::BuildSeed(shared, dialog::SeedOptions{});
    if (!base.ok()) return 1;
    auto t1 = std::chrono::steady_clock::now();
    auto conv = store::LoadConversations(**db, {{"bench"}, false});
    if (!conv.ok()) return 1;
    learning::RetrainOptions o;
    o.epochs = epochs;
    o.search.threads = threads;
    learning::RetrainReport report;
    auto trained = learning::Retrain(**base, shared, *conv, o, &report);
    if (!trained.ok()) {
      std::cerr << trained.status().message() << "\n";
      return 1;
    }
    const double retrain_s = Since(t1);
    std::printf("retrain: %d dialogs, %d pairs, %d found a parse, %d label votes, %d rounds on %d threads in %.2f s\n",
                report.dialogs, report.pairs, report.pairs_found, report.label_votes, epochs, threads, retrain_s);
    auto show = [](const char* name, const learning::ValidationFigures& f) {
      std::printf("  %-7s held-out commands=%d full_task=%.1f%% (walk %.1f%%) action=%.1f%% parsed=%.1f%%\n", name,
                  f.commands, 100 * f.full_task, 100 * f.full_task_by_action.at("walk"), 100 * f.action,
                  100 * f.parsed);
    };
    show("new", report.validation);
    show("parent", report.parent);
    std::printf("  round %d chosen\n", report.chosen_round);
    line["validation"] = report.validation.ToJson();
    line["retrain_seconds"] = retrain_s;
    line["threads"] = threads;
    line["epochs"] = epochs;
  }
  std::filesystem::remove_all(dir);
  std::cout << line.dump() << "\n";
  return 0;
}
