// AgentFlags are the flags of every command that runs the agent: --model DIR
// (an agent snapshot; without it the Initial agent is built from data/ in
// about a second) and the world flags. Load() does the loading for them.
#ifndef GDA_SERVER_CLI_AGENT_FLAGS_H_
#define GDA_SERVER_CLI_AGENT_FLAGS_H_

#include <memory>
#include <string>

#include "agent/dialog/agent_model.h"
#include "server/cli/world_flags.h"

namespace gda::cli {

struct AgentFlags {
  WorldFlags world;
  std::string model_dir;
  bool word_vectors = true;

  void Define(FlagSet& flags) {
    world.Define(flags);
    flags.Add("model", &model_dir, "agent snapshot folder (gda snapshot seed --out DIR); default: the Initial agent");
    flags.Add("word-vectors", &word_vectors, "let unknown words borrow the entries of similar words (--no-word-vectors)");
  }
  // Prints why on failure (to the log) and returns the error.
  Result<std::unique_ptr<dialog::AgentModel>> Load() const;
};

}  // namespace gda::cli

#endif  // GDA_SERVER_CLI_AGENT_FLAGS_H_
