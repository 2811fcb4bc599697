// Test helpers: the Initial agent built once per binary, and real study
// conversations (tests/fixtures/study/commands-sample.jsonl, 60 finished
// dialogs of the 2017-18 workers) as the retraining job reads them.
#ifndef GDA_TESTS_AGENT_LEARNING_LEARNING_FIXTURES_H_
#define GDA_TESTS_AGENT_LEARNING_LEARNING_FIXTURES_H_

#include <gtest/gtest.h>

#include <fstream>
#include <memory>

#include "agent/dialog/agent_model.h"
#include "agent/learning/conversation.h"

namespace gda::learning {

inline std::shared_ptr<const world::World> TestWorld() {
  static std::shared_ptr<const world::World> w = [] {
    auto world = world::World::Load({GDA_TEST_DATA_DIR, GDA_TEST_HITS_DIR});
    if (!world.ok()) {
      ADD_FAILURE() << world.status().message();
      std::abort();
    }
    return std::make_shared<const world::World>(std::move(*world));
  }();
  return w;
}

inline dialog::AgentModel& InitialAgent() {
  static dialog::AgentModel* model = [] {
    auto m = dialog::AgentModel::BuildSeed(TestWorld(), dialog::SeedOptions{});
    if (!m.ok()) {
      ADD_FAILURE() << m.status().message();
      std::abort();
    }
    return m->release();
  }();
  return *model;
}

// Each line of the sample as a finished dialog of worker `uid`, performed as
// drawn when the original agent got it right (else a walk nowhere).
inline Conversations SampleConversations() {
  Conversations c;
  auto pairs = dialog::LoadCommandPairs(std::string(GDA_TEST_FIXTURES_DIR) + "/study/commands-sample.jsonl");
  EXPECT_TRUE(pairs.ok()) << pairs.status().message();
  std::ifstream in(std::string(GDA_TEST_FIXTURES_DIR) + "/study/commands-sample.jsonl");
  std::string line;
  for (size_t i = 0; pairs.ok() && i < pairs->size() && std::getline(in, line); ++i) {
    const nlohmann::json j = nlohmann::json::parse(line);
    FinishedDialog d;
    d.id = static_cast<int64_t>(i + 1);
    d.worker = j.at("uid").get<std::string>();
    d.drawn = (*pairs)[i].task;
    d.performed = j.value("agent_outcome_correct", false)
                      ? d.drawn
                      : dialog::TaskValues{{dialog::Role::kAction, "walk"}, {dialog::Role::kGoal, "3402"}};
    d.commands.push_back((*pairs)[i].command);
    for (const std::string& r : (*pairs)[i].rephrasings) d.commands.push_back(r);
    d.role_answers = (*pairs)[i].role_answers;
    c.dialogs.push_back(std::move(d));
  }
  return c;
}

}  // namespace gda::learning

#endif  // GDA_TESTS_AGENT_LEARNING_LEARNING_FIXTURES_H_
