#include "agent/dialog/agent_model.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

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
  EXPECT_EQ(id->size(), 64u);  // SHA-256, hex
  EXPECT_EQ(id->find_first_not_of("0123456789abcdef"), std::string::npos);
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
  // A cut-off config (a full disk, a copy stopped half way) is named as such.
  std::ofstream(dir + "/config.json", std::ios::trunc) << "{\"rho\": 0.";
  auto cut = AgentModel::Load(dir, std::make_shared<const world::World>(m.world()), false);
  ASSERT_FALSE(cut.ok());
  EXPECT_NE(cut.status().message().find("config.json: not valid JSON"), std::string::npos) << cut.status().message();
  std::filesystem::remove_all(dir);
}

// The 16-hex FNV-1a id snapshots had before SHA-256 (the same construction as
// agent_model.cc's legacy check, written out here so that a change there shows).
std::string LegacyFnvId(const std::string& dir) {
  uint64_t h = 1469598103934665603ull;
  auto mix = [&h](const std::string& bytes) {
    for (unsigned char c : bytes) h = (h ^ c) * 1099511628211ull;
  };
  for (const char* f : {"parser/MODEL", "parser/ontology.lex", "parser/lexicon.lex", "parser/weights.bin",
                        "concepts.json", "config.json"}) {
    std::ifstream in(dir + "/" + f, std::ios::binary);
    mix(f);
    mix(std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()));
  }
  char buf[17];
  std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(h));
  return buf;
}

TEST(AgentModel, SnapshotWithAnOldFnvIdStillLoads) {
  AgentModel& m = SeedAgent();
  const std::string dir = (std::filesystem::temp_directory_path() / "gda_snapshot_fnv_test").string();
  std::filesystem::remove_all(dir);
  ASSERT_TRUE(m.Save(dir, "test").ok());
  // Rewrite the manifest as a snapshot from before the SHA-256 ids would have it.
  std::ifstream in(dir + "/manifest.json");
  nlohmann::json manifest = nlohmann::json::parse(in);
  in.close();
  const std::string old_id = LegacyFnvId(dir);
  manifest["id"] = old_id;
  std::ofstream(dir + "/manifest.json") << manifest.dump(2) << "\n";
  auto loaded = AgentModel::Load(dir, std::make_shared<const world::World>(m.world()), false);
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  EXPECT_EQ((*loaded)->id(), old_id);
  // The old id is still checked against the files.
  std::ofstream(dir + "/config.json", std::ios::app) << " ";
  auto tampered = AgentModel::Load(dir, std::make_shared<const world::World>(m.world()), false);
  ASSERT_FALSE(tampered.ok());
  EXPECT_NE(tampered.status().message().find("content id"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gda::dialog

namespace gda::dialog {
namespace {

// `gda snapshot seed --paper`: exactly the paper's seed lexicon; the default
// Initial agent adds the world's names.
TEST(AgentModel, ThePapersInitialAgentHasOnlyTheSeedLexicon) {
  auto world = world::World::Load({GDA_TEST_DATA_DIR, GDA_TEST_HITS_DIR});
  ASSERT_TRUE(world.ok()) << world.status().message();
  SeedOptions paper;
  paper.world_names = false;
  paper.word_vectors = false;
  auto m = AgentModel::BuildSeed(std::make_shared<const world::World>(std::move(*world)), paper);
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_FALSE((*m)->lexicon().HasWord("daves"));
  EXPECT_FALSE((*m)->lexicon().HasWord("rogue"));
  EXPECT_TRUE(SeedAgent().lexicon().HasWord("daves"));
  EXPECT_TRUE(SeedAgent().lexicon().HasWord("rogue"));
  EXPECT_GT(SeedAgent().lexicon().entries().size(), (*m)->lexicon().entries().size());
}

}  // namespace
}  // namespace gda::dialog
