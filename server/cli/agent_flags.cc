#include "server/cli/agent_flags.h"

#include <spdlog/spdlog.h>

namespace gda::cli {

Result<std::unique_ptr<dialog::AgentModel>> AgentFlags::Load() const {
  auto w = world.Load();
  if (!w.ok()) return w.status();
  auto shared = std::make_shared<const gda::world::World>(std::move(*w));
  Result<std::unique_ptr<dialog::AgentModel>> model =
      model_dir.empty() ? dialog::AgentModel::BuildSeed(shared, dialog::SeedOptions::WithVectors(word_vectors))
                        : dialog::AgentModel::Load(model_dir, shared, word_vectors);
  if (!model.ok()) spdlog::error("cannot load the agent: {}", model.status().message());
  return model;
}

}  // namespace gda::cli
