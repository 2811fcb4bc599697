#include "agent/dialog/agent_model.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "agent/parser/training_pairs.h"
#include "agent/semantics/term_reader.h"
#include "tests/agent/dialog/seed_agent.h"

namespace gda::dialog {
namespace {

// The Initial agent is trained on the 44 seed pairs: each one's top parse,
// with unknown-word borrowing on as in dialogs, is its gold form.
TEST(AgentModel, SeedAgentParsesEverySeedPairToItsGoldForm) {
  AgentModel& m = SeedAgent();
  auto pairs = parser::LoadTrainingPairs(std::string(GDA_TEST_DATA_DIR) + "/parsing/parser_init_commands.txt");
  ASSERT_TRUE(pairs.ok());
  ASSERT_EQ(pairs->size(), 44u);
  std::lock_guard<std::mutex> lock(m.parse_mutex());
  for (const parser::TrainingPair& p : *pairs) {
    auto r = m.parser().Parse(p.utterance);
    ASSERT_TRUE(r.ok()) << p.utterance;
    ASSERT_FALSE((*r)->empty()) << p.utterance;
    parser::ParseResult& pr = **r;
    auto gold = semantics::ReadTerm(&pr.pool(), p.form);
    ASSERT_TRUE(gold.ok()) << p.form;
    EXPECT_EQ(pr.pool().Canonical(*gold), pr.parses()[0].canonical)
        << p.utterance << "\n  top: " << pr.FormString(pr.parses()[0]);
  }
}

TEST(AgentModel, SnapshotRoundTripKeepsIdAndBehaviour) {
  AgentModel& m = SeedAgent();
  const std::string dir = (std::filesystem::temp_directory_path() / "gda_snapshot_test").string();
  std::filesystem::remove_all(dir);
  auto id = m.Save(dir, "test");
  ASSERT_TRUE(id.ok()) << id.status().message();
  auto loaded = AgentModel::Load(dir, std::make_shared<const world::World>(m.world()), /*word_vectors=*/true);
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  EXPECT_EQ((*loaded)->id(), *id);
  EXPECT_EQ((*loaded)->lexicon().entries().size(), m.lexicon().entries().size());
  auto a = m.parser().Parse("go to walter 's office");
  auto b = (*loaded)->parser().Parse("go to walter 's office");
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_DOUBLE_EQ((*a)->parses()[0].score, (*b)->parses()[0].score);
  // A tampered file no longer matches the manifest's content id.
  std::ofstream(dir + "/config.json", std::ios::app) << " ";
  auto tampered = AgentModel::Load(dir, std::make_shared<const world::World>(m.world()), false);
  ASSERT_FALSE(tampered.ok());
  EXPECT_NE(tampered.status().message().find("content id"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gda::dialog
