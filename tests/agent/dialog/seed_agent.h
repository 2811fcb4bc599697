// The Initial agent built once per test binary from the built-in world.
#ifndef GDA_TESTS_AGENT_DIALOG_SEED_AGENT_H_
#define GDA_TESTS_AGENT_DIALOG_SEED_AGENT_H_

#include <gtest/gtest.h>

#include "agent/dialog/agent_model.h"

namespace gda::dialog {

inline AgentModel& SeedAgent() {
  static AgentModel* model = [] {
    auto world = world::World::Load({GDA_TEST_DATA_DIR, GDA_TEST_HITS_DIR});
    if (!world.ok()) {
      ADD_FAILURE() << world.status().message();
      std::abort();
    }
    auto shared = std::make_shared<const world::World>(std::move(*world));
    auto m = AgentModel::BuildSeed(shared, SeedOptions{});
    if (!m.ok()) {
      ADD_FAILURE() << m.status().message();
      std::abort();
    }
    return m->release();
  }();
  return *model;
}

}  // namespace gda::dialog

#endif  // GDA_TESTS_AGENT_DIALOG_SEED_AGENT_H_
