// `gda snapshot seed --out DIR`: builds the Initial agent (seed lexicon, parser
// trained on the 44 seed pairs, no concept labels) and writes it as a snapshot.
// `gda snapshot show DIR` prints a snapshot's manifest.
#include <fstream>
#include <iostream>

#include "server/cli/agent_flags.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"

namespace gda::cli {

class SnapshotCommand : public Command {
 public:
  std::string Name() const override { return "snapshot"; }
  std::string Synopsis() const override { return "gda snapshot seed --out DIR | gda snapshot show DIR"; }
  std::string Summary() const override { return "build the Initial agent snapshot, or show a snapshot"; }
  void DefineFlags(FlagSet& flags) override {
    flags.AddPositional("ACTION", &action_, "seed (build the Initial agent) or show");
    flags.AddPositional("DIR", &dir_, "for show: the snapshot folder", /*required=*/false);
    flags.Add("out", &out_, "for seed: where to write the snapshot");
    flags.Add("epochs", &epochs_, "for seed: perceptron epochs over the seed pairs");
    flags.Add("paper", &paper_, "for seed: the paper's Initial agent exactly (the seed lexicon only, without the "
                                "world's names: people's nicknames, letters and last names, \"daves office\")");
    agent_.Define(flags);
  }
  int Run() override {
    if (action_ == "show") {
      std::ifstream in((dir_.empty() ? agent_.model_dir : dir_) + "/manifest.json");
      if (!in) {
        std::cerr << "gda snapshot: no manifest.json in " << dir_ << "\n";
        return 1;
      }
      std::cout << in.rdbuf();
      return 0;
    }
    if (action_ != "seed") {
      std::cerr << "gda snapshot: unknown action '" << action_ << "' (seed or show)\n";
      return 2;
    }
    if (out_.empty()) {
      std::cerr << "gda snapshot seed: --out DIR is required\n";
      return 2;
    }
    auto world = agent_.world.Load();
    if (!world.ok()) return 1;
    dialog::SeedOptions seed = dialog::SeedOptions::WithVectors(agent_.word_vectors);
    seed.epochs = epochs_;
    seed.world_names = !paper_;
    auto model = dialog::AgentModel::BuildSeed(std::make_shared<const gda::world::World>(std::move(*world)), seed);
    if (!model.ok()) {
      std::cerr << "gda snapshot seed: " << model.status().message() << "\n";
      return 1;
    }
    auto id = (*model)->Save(out_, paper_ ? "Initial agent (paper): seed lexicon, parser trained on the 44 seed pairs, "
                                            "no concept labels"
                                          : "Initial agent: seed lexicon and the world's names, parser trained on "
                                            "the 44 seed pairs, no concept labels");
    if (!id.ok()) {
      std::cerr << "gda snapshot seed: " << id.status().message() << "\n";
      return 1;
    }
    std::cout << "snapshot " << *id << " written to " << out_ << "\n";
    return 0;
  }

 private:
  std::string action_, dir_, out_;
  int epochs_ = 30;
  bool paper_ = false;
  AgentFlags agent_;
};

GDA_DEFINE_COMMAND_FACTORY(SnapshotCommand)

}  // namespace gda::cli
