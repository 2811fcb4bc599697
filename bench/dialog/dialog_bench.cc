// Prints the dialog agent's speed: the time of one turn (parse, ground,
// belief update, next question) at p50/p99, the same for turns that answer a
// concept question (which retrain a concept model and re-ground the command),
// and the wall time of simulating N dialogs with simulated workers.
// usage: gda_bench_dialog [--commands FILE] [--dialogs N] [--seed S]
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "agent/dialog/task_dialog.h"
#include "agent/sim/simulated_worker.h"
#include "agent/sim/simulation.h"

using namespace gda;

namespace {

double Pct(std::vector<double> v, double p) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1, static_cast<size_t>(p * static_cast<double>(v.size())))];
}

}  // namespace

int main(int argc, char** argv) {
  // By default the 60 fixture commands; pass ../shared/data/study/commands-train.jsonl for all 1,493.
  std::string commands_path = std::string(GDA_SOURCE_DIR) + "/tests/fixtures/study/commands-sample.jsonl";
  int n = 300;
  uint64_t seed = 1;
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string a = argv[i];
    if (a == "--commands") commands_path = argv[i + 1];
    else if (a == "--dialogs") n = std::stoi(argv[i + 1]);
    else if (a == "--seed") seed = std::stoull(argv[i + 1]);
  }
  auto world = world::World::Load(world::WorldPaths::Default());
  auto commands = sim::LoadStudyCommands(commands_path);
  if (!world.ok() || !commands.ok()) {
    std::fprintf(stderr, "cannot load: %s %s\n", world.status().message().c_str(), commands.status().message().c_str());
    return 1;
  }
  auto shared = std::make_shared<const world::World>(std::move(*world));
  auto model = dialog::AgentModel::BuildSeed(shared, {});
  if (!model.ok()) return 1;
  std::mt19937_64 rng(seed);
  std::vector<sim::StudyCommand> sample;
  for (int i = 0; i < n; ++i) sample.push_back((*commands)[rng() % commands->size()]);

  // Turn by turn, telling concept answers (a retrain) from the rest.
  std::vector<double> plain, retrain;
  const std::vector<int> nearby = {10, 3, 27, 7, 18, 2, 20, 17};
  for (size_t i = 0; i < sample.size(); ++i) {
    dialog::TaskDialog d(model->get(), {nearby, seed + i, {}, {}});
    sim::SimulatedWorker worker(shared.get(), sample[i]);
    dialog::DialogOutput out = d.Open();
    while (auto input = worker.Reply(out)) {
      const bool concept = out.question.kind == "concept_show" || out.question.kind == "concept_yes_no";
      auto start = std::chrono::steady_clock::now();
      auto next = d.Respond(*input);
      double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
      (concept ? retrain : plain).push_back(ms);
      if (!next.ok()) break;
      out = *next;
    }
  }
  std::printf("turn (parse, ground, belief, question): %zu turns  p50=%.2fms p99=%.2fms max=%.2fms\n", plain.size(),
              Pct(plain, 0.5), Pct(plain, 0.99), Pct(plain, 1.0));
  std::printf("turn with an active-learning retrain:   %zu turns  p50=%.2fms p99=%.2fms max=%.2fms\n", retrain.size(),
              Pct(retrain, 0.5), Pct(retrain, 0.99), Pct(retrain, 1.0));

  auto start = std::chrono::steady_clock::now();
  sim::SimulationReport report = sim::Simulate(**model, sample, {nearby, seed});
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("simulate %zu dialogs: %.2f s (one thread)\n", report.dialogs.size(), seconds);
  return 0;
}
