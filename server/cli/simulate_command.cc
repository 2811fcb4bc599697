// `gda simulate`: whole dialogs between the agent and simulated workers, one
// per line of a commands file; prints the paper's Table II figures with 95 %
// intervals on success. The workers err and quit as the calibrated model under
// data/workers/ says real ones did, or never (`--worker-model oracle`).
#include <spdlog/spdlog.h>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iostream>
#include <random>

#include "agent/sim/simulation.h"
#include "agent/util/strings.h"
#include "server/cli/agent_flags.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"

namespace gda::cli {

// "10,3,27" -> {10, 3, 27}; nullopt on anything else.
std::optional<std::vector<int>> ParseObjectList(const std::string& s) {
  std::vector<int> out;
  if (s.empty()) return out;
  for (const std::string& part : Split(s, ',')) {
    auto v = ParseInt(std::string(Trim(part)));
    if (!v) return std::nullopt;
    out.push_back(*v);
  }
  return out;
}

class SimulateCommand : public Command {
 public:
  std::string Name() const override { return "simulate"; }
  std::string Synopsis() const override {
    return "gda simulate --commands FILE [--worker-model FILE|oracle] [--workers N] [--repeats R] [--seed S] "
           "[--model DIR] [--nearby LIST] [--transcripts FILE] [--json]";
  }
  std::string Summary() const override { return "run dialogs with simulated workers, print success and question counts"; }
  void DefineFlags(FlagSet& flags) override {
    flags.Add("commands", &commands_, "study commands (.jsonl, the format of commands-train.jsonl)");
    flags.Add("workers", &workers_, "sample this many lines with the seed (0: every line, in order)");
    flags.Add("repeats", &repeats_,
              "run the (sampled) commands this many times, each dialog with its own seed: calibrated workers "
              "err at random, so one pass is a noisy figure");
    flags.Add("seed", &seed_, "seeds the sample and every dialog");
    flags.Add("nearby", &nearby_, "objects near the worker, asked about in concept questions (comma-separated)");
    flags.Add("json", &json_, "print only the final JSON line");
    flags.Add("transcripts", &transcripts_, "write every dialog's transcript to this file");
    flags.Add("worker-model", &worker_model_,
              "how the simulated workers answer: a gda calibrate-workers file, or oracle (truthful, never quits); "
              "default WORLD_DIR/workers/calibrated.json");
    flags.Add("wrong-noes", &wrong_noes_,
              "the first N confirmations of a right value in each dialog are answered no, then truthfully: "
              "no slip may leave a dialog without a way to the task");
    agent_.Define(flags);
  }
  int Run() override {
    auto nearby = ParseObjectList(nearby_);
    if (!nearby) {
      std::cerr << "gda simulate: --nearby must be comma-separated object numbers, not '" << nearby_ << "'\n";
      return 2;
    }
    auto commands = sim::LoadStudyCommands(commands_);
    if (!commands.ok()) {
      std::cerr << "gda simulate: " << commands.status().message() << "\n";
      return 1;
    }
    if (workers_ > 0) {
      std::mt19937_64 rng(static_cast<uint64_t>(seed_));
      std::vector<sim::StudyCommand> sample;
      for (int i = 0; i < workers_; ++i)
        sample.push_back((*commands)[std::uniform_int_distribution<size_t>(0, commands->size() - 1)(rng)]);
      *commands = std::move(sample);
    }
    if (wrong_noes_ < 0) {
      std::cerr << "gda simulate: --wrong-noes must be 0 or more\n";
      return 2;
    }
    if (repeats_ < 1) {
      std::cerr << "gda simulate: --repeats must be at least 1\n";
      return 2;
    }
    if (repeats_ > 1) {
      std::vector<sim::StudyCommand> repeated;
      for (int r = 0; r < repeats_; ++r) repeated.insert(repeated.end(), commands->begin(), commands->end());
      *commands = std::move(repeated);
    }
    std::optional<sim::WorkerModel> workers;
    if (worker_model_ != "oracle") {
      const std::string path =
          worker_model_.empty() ? agent_.world.paths.data_dir + "/workers/calibrated.json" : worker_model_;
      auto loaded = sim::WorkerModel::Load(path);
      if (!loaded.ok()) {
        std::cerr << "gda simulate: " << loaded.status().message() << "\n";
        return 1;
      }
      workers = std::move(*loaded);
      spdlog::info("simulated workers from {} ({} dialogs of {})", path, workers->dialogs, Join(workers->phases, ","));
    }
    auto model = agent_.Load();
    if (!model.ok()) return 1;
    auto start = std::chrono::steady_clock::now();
    sim::SimulationOptions options{*nearby, static_cast<uint64_t>(seed_), workers ? &*workers : nullptr};
    options.wrong_noes = wrong_noes_;
    sim::SimulationReport report = sim::Simulate(**model, *commands, options);
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    spdlog::info("{} dialogs in {:.2f} s", report.dialogs.size(), seconds);
    if (!transcripts_.empty()) {
      std::ofstream out(transcripts_);
      for (const sim::DialogOutcome& d : report.dialogs)
        out << d.transcript << "outcome: " << (d.success ? "success" : d.gave_up ? "abandoned" : "failure") << " ("
            << d.performed << ")\n\n";
    }
    if (!json_) std::cout << report.Table();
    std::cout << report.Summary().dump() << "\n";
    return 0;
  }

 private:
  std::string commands_;
  int workers_ = 0;
  int repeats_ = 1;
  int seed_ = 1;
  int wrong_noes_ = 0;
  std::string nearby_ = "10,3,27,7,18,2,20,17";
  bool json_ = false;
  std::string transcripts_;
  std::string worker_model_;
  AgentFlags agent_;
};

GDA_DEFINE_COMMAND_FACTORY(SimulateCommand)

}  // namespace gda::cli
