#include "agent/learning/descriptions.h"

#include <gtest/gtest.h>

#include <fstream>

#include "learning_fixtures.h"

namespace gda::learning {
namespace {

Descriptions Collect(const std::vector<GroundedPair>& pairs, DescriptionStats* stats) {
  const dialog::AgentModel& agent = InitialAgent();
  std::lock_guard<std::mutex> lock(agent.parse_mutex());
  return CollectDescriptions(agent.lexicon(), agent.weights(), agent.similarity(), agent.world().office(),
                             agent.config().items, agent.concepts(), pairs, stats);
}

TEST(Descriptions, TheWordsOfADoneDeliveryDescribeItsObjectOncePerWorker) {
  // Real commands of the 2017-18 workers whose deliveries were then done.
  std::vector<GroundedPair> pairs = {
      {"Take the blue Pringles can to David Daniel", "M", dialog::Role::kAction, "bring(oidx_13, d)", "w1", ""},
      {"bring the blue pringles to sybil", "M", dialog::Role::kAction, "bring(oidx_13, s)", "w1", ""},
      {"deliver the blue pringles to mal", "M", dialog::Role::kAction, "bring(oidx_13, m)", "w2", ""},
      {"the yellow can", "NP", dialog::Role::kPatient, "oidx_25", "w3", ""},
      {"go to the lab", "M", dialog::Role::kAction, "walk(3414a)", "w4", ""},  // no object: nothing
  };
  DescriptionStats stats;
  Descriptions all = Collect(pairs, &stats);
  auto& d = all.words;
  EXPECT_EQ(stats.utterances, 4);
  EXPECT_EQ(all.describers, (std::map<int, int>{{13, 2}, {25, 1}}));  // workers, not utterances
  EXPECT_EQ(d["blue"][13], 2);      // w1 twice counts once
  EXPECT_EQ(d["pringles"][13], 2);
  EXPECT_EQ(d["yellow"][25], 1);    // a patient answer describes too
  EXPECT_EQ(d["can"][25], 1);
  EXPECT_FALSE(d.count("lab"));     // rooms are not perceptual
  EXPECT_FALSE(d["blue"].count(25));
}

TEST(Descriptions, RaiseTheDescribedObjectAboveTheOthersWithoutTrainingTheClassifier) {
  perception::ConceptStore concepts = InitialAgent().concepts();
  const double before13 = concepts.Confidence("pringles", 13), before6 = concepts.Confidence("pringles", 6);
  ASSERT_TRUE(AddDescriptions({{{"pringles", {{13, 2}}}}, {{13, 2}}}, &concepts).ok());
  EXPECT_GT(concepts.Confidence("pringles", 13), before13 + 0.1);
  EXPECT_DOUBLE_EQ(concepts.Confidence("pringles", 6), before6);  // nobody described 6
  // What evaluation on unseen objects scores is untouched.
  EXPECT_DOUBLE_EQ(concepts.Find("pringles")->ClassifierConfidence(13),
                   InitialAgent().concepts().Find("pringles")->ClassifierConfidence(13));
  // Added, not replaced; a word the store lacks changes nothing.
  ASSERT_TRUE(AddDescriptions({{{"pringles", {{13, 1}}}}, {{13, 1}}}, &concepts).ok());
  EXPECT_EQ(concepts.Find("pringles")->descriptions().at(13), 3);
  EXPECT_EQ(concepts.describers().at(13), 3);
  EXPECT_FALSE(AddDescriptions({{{"zzzword", {{13, 1}}}}, {{13, 1}}}, &concepts).ok());
  EXPECT_EQ(concepts.Find("pringles")->descriptions().at(13), 3);
  EXPECT_EQ(concepts.describers().at(13), 3);
}

// The ICRA training folds' counts (replay-study's trained-perception): of the
// workers who described each object, how many said "bottle".
TEST(Descriptions, RankObjectsByHowManyOfTheirDescribersUsedTheWord) {
  perception::ConceptStore concepts = InitialAgent().concepts();
  ASSERT_TRUE(AddDescriptions({{{"bottle", {{6, 11}, {22, 2}, {25, 1}}}}, {{6, 16}, {22, 12}, {25, 6}, {26, 17}}},
                              &concepts)
                  .ok());
  auto c = [&](int oidx) { return concepts.Confidence("bottle", oidx); };
  EXPECT_GT(c(6), 0.8);
  EXPECT_GT(c(6), 2 * c(22));
  EXPECT_GT(c(25), c(22));  // 1 of 6 describers against 2 of 12 with more saying something else
  EXPECT_LT(c(26), 0.1);    // 17 described the coke can and none said bottle
  EXPECT_DOUBLE_EQ(c(13), 0.5);  // never described: the untrained model's 0.5
  // Without a count of describers (a version-4 file) each description halves the doubt.
  perception::ConceptStore old = InitialAgent().concepts();
  ASSERT_TRUE(old.SetDescriptions({{"bottle", {{6, 11}, {22, 2}}}}).ok());
  EXPECT_NEAR(old.Confidence("bottle", 22), 1 - 0.5 / 4, 1e-12);
}

TEST(Descriptions, SurviveSaveAndLoad) {
  perception::ConceptStore concepts = InitialAgent().concepts();
  ASSERT_TRUE(AddDescriptions({{{"blue", {{13, 2}, {6, 1}}}}, {{6, 2}, {13, 3}}}, &concepts).ok());
  const std::string path = ::testing::TempDir() + "/descriptions_concepts.json";
  ASSERT_TRUE(concepts.Save(path).ok());
  auto loaded = perception::ConceptStore::Load(path, concepts.shared_cache());
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  EXPECT_EQ(loaded->Find("blue")->descriptions(), (std::map<int, int>{{6, 1}, {13, 2}}));
  EXPECT_EQ(loaded->describers(), (std::map<int, int>{{6, 2}, {13, 3}}));
  EXPECT_DOUBLE_EQ(loaded->Confidence("blue", 13), concepts.Confidence("blue", 13));
  EXPECT_DOUBLE_EQ(loaded->Confidence("blue", 6), concepts.Confidence("blue", 6));
  // A hand-edited file with a count below one is refused by name, not read as a confidence above 1.
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string good = "\"described\":[[6,1],[13,2]]";
  ASSERT_NE(text.find(good), std::string::npos);
  text.replace(text.find(good), good.size(), "\"described\":[[6,-3],[13,2]]");
  std::ofstream(path) << text;
  auto broken = perception::ConceptStore::Load(path, concepts.shared_cache());
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.status().message().find("predicate 'blue' describes object 6 by -3 workers"), std::string::npos)
      << broken.status().message();
  text.replace(text.find("\"described\":[[6,-3],[13,2]]"), 27, good);
  const std::string describers = "\"describers\":[[6,2],[13,3]]";
  ASSERT_NE(text.find(describers), std::string::npos);
  text.replace(text.find(describers), describers.size(), "\"describers\":[[6,2],[99,3]]");
  std::ofstream(path) << text;
  broken = perception::ConceptStore::Load(path, concepts.shared_cache());
  ASSERT_FALSE(broken.ok());
  EXPECT_NE(broken.status().message().find("describers [99, 3]: an unknown object"), std::string::npos)
      << broken.status().message();
}

}  // namespace
}  // namespace gda::learning
