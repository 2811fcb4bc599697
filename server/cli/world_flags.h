// WorldFlags are the flags of every command that needs the built-in world
// (--world-dir, --hits-dir), and the one place that loads it for them.
#ifndef GDA_SERVER_CLI_WORLD_FLAGS_H_
#define GDA_SERVER_CLI_WORLD_FLAGS_H_

#include <string>

#include "agent/world/world.h"
#include "server/cli/flags.h"

namespace gda::cli {

struct WorldFlags {
  gda::world::WorldPaths paths = gda::world::WorldPaths::Default();

  void Define(FlagSet& flags) {
    flags.Add("world-dir", &paths.data_dir, "the world: office/, ispy32/, parsing/ (env GDA_WORLD_DIR)");
    flags.Add("hits-dir", &paths.hits_dir, "phase and HIT definitions with tasks/ (env GDA_HITS_DIR)");
  }
  // Loads the world or prints why it cannot be loaded (to stderr) and returns an error.
  Result<gda::world::World> Load() const;
};

}  // namespace gda::cli

#endif  // GDA_SERVER_CLI_WORLD_FLAGS_H_
