#include "server/cli/world_flags.h"

#include <spdlog/spdlog.h>

namespace gda::cli {

Result<gda::world::World> WorldFlags::Load() const {
  auto world = gda::world::World::Load(paths);
  if (!world.ok()) {
    spdlog::error("cannot load the world: {}", world.status().message());
    return world.status();
  }
  spdlog::debug("world loaded from {} and {}", paths.data_dir, paths.hits_dir);
  return world;
}

}  // namespace gda::cli
