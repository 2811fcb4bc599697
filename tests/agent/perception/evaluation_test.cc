#include "agent/perception/evaluation.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <regex>

#include "agent/perception/concept_store.h"

#include "tests/agent/perception/test_world.h"

namespace gda::perception {
namespace {

using testing::Cache;
using testing::kFixtures;
using testing::Objects;

// What `gda eval-perception --train-labels train_labels.csv --test-labels test_labels.csv` prints.
TEST(Evaluation, SplitOnFixtureScoresCountedPredicates) {
  auto train = LoadLabelFile(kFixtures + "/train_labels.csv", Objects());
  auto test = LoadLabelFile(kFixtures + "/test_labels.csv", Objects());
  ASSERT_TRUE(train.ok() && test.ok());
  EXPECT_EQ(train->Objects().size(), 16u);
  EXPECT_EQ(test->Objects().size(), 8u);
  EvaluationReport report = EvaluateSplit(*Cache(), *train, *test, ConceptModelOptions());
  int expected = 0;
  for (const PredicateScore& s : report.predicates) {
    bool rule = s.train_pos >= 3 && s.train_neg >= 3 && s.test_pos > 0 && s.test_neg > 0;
    EXPECT_EQ(s.counted, rule) << s.predicate;
    expected += rule;
  }
  EXPECT_EQ(report.counted, expected);
  EXPECT_GT(report.counted, 20);
  // One split of 8 objects is noisy (ours: 0.604, the paper's method: see the report); guard chance.
  EXPECT_GT(report.mean_auc, 0.55);
  std::string line = report.SummaryLine();
  EXPECT_TRUE(std::regex_match(line, std::regex(R"(mean_auc=0\.\d{4} mean_f1=0\.\d{4} mean_kappa=-?0\.\d{4} predicates=\d+)")))
      << line;
  EXPECT_NE(line.find("predicates=" + std::to_string(expected)), std::string::npos);
  std::string table = report.Table();
  EXPECT_NE(table.find("full "), std::string::npos);
  EXPECT_NE(table.find("f1  kappa    auc"), std::string::npos);
}

TEST(Evaluation, CrossValidationIsDeterministicGivenSeed) {
  const LabelSet& labels = testing::Annotations();
  CrossValidationOptions cv;
  cv.folds = 3;
  cv.repeats = 2;
  EvaluationReport a = CrossValidate(*Cache(), labels, ConceptModelOptions(), cv);
  EvaluationReport b = CrossValidate(*Cache(), labels, ConceptModelOptions(), cv);
  EXPECT_EQ(a.SummaryLine(), b.SummaryLine());
  cv.seed += 1;
  EvaluationReport c = CrossValidate(*Cache(), labels, ConceptModelOptions(), cv);
  EXPECT_NE(a.SummaryLine(), c.SummaryLine());
}

TEST(Evaluation, LeaveOneObjectOutPoolsHeldOutConfidences) {
  LabelSet some;
  for (const char* p : {"full", "heavy", "tiny"}) some.votes[p] = testing::Annotations().votes.at(p);
  CrossValidationOptions cv;
  cv.folds = 0;
  EvaluationReport report = CrossValidate(*Cache(), some, ConceptModelOptions(), cv);
  EXPECT_EQ(report.counted, 2);  // tiny has a single positive
  EXPECT_GT(report.mean_auc, 0.8);
}

// Each repeat of the random-split protocol holds out exactly N objects; the
// per-repeat AUCs and their spread are reported.
TEST(Evaluation, RandomSplitsHoldOutAFixedNumberOfObjects) {
  LabelSet some;
  for (const char* p : {"yellow", "can", "full", "heavy", "water", "blue"}) some.votes[p] = testing::Annotations().votes.at(p);
  CrossValidationOptions cv;
  cv.test_objects = 8;
  cv.repeats = 6;
  cv.threads = 2;
  EvaluationReport r = CrossValidate(*Cache(), some, ConceptModelOptions(), cv);
  EXPECT_EQ(r.repeat_auc.size(), 6u);
  EXPECT_GT(r.repeat_auc_sd, 0.0);
  for (const PredicateScore& s : r.predicates) EXPECT_LE(s.folds, 6) << s.predicate;  // one fold per repeat
  EXPECT_GT(r.mean_auc, 0.7);
  cv.threads = 1;  // threads do not change the result
  EXPECT_EQ(CrossValidate(*Cache(), some, ConceptModelOptions(), cv).SummaryLine(), r.SummaryLine());
}

// Nested selection with a single candidate is plain cross-validation with that
// candidate on the same partitions; its inner score is the mean over outer
// folds of the candidate's CV on each fold's training objects.
TEST(Evaluation, NestedWithOneCandidateIsPlainCrossValidation) {
  LabelSet some;
  for (const char* p : {"yellow", "can", "full", "heavy", "metal"}) some.votes[p] = testing::Annotations().votes.at(p);
  ConceptModelOptions candidate;
  candidate.ridge = 3.0;
  candidate.boost_gain = 0;
  CrossValidationOptions cv;
  cv.folds = 3;
  cv.repeats = 2;
  EvaluationReport plain = CrossValidate(*Cache(), some, candidate, cv);
  cv.candidates = {candidate};
  EvaluationReport nested = CrossValidate(*Cache(), some, ConceptModelOptions(), cv);
  EXPECT_EQ(nested.SummaryLine(), plain.SummaryLine());
  ASSERT_EQ(nested.chosen.size(), 1u);
  EXPECT_EQ(nested.chosen[0], 6);
  EXPECT_GT(nested.inner_auc, 0.5);
  EXPECT_DOUBLE_EQ(nested.optimism(), nested.inner_auc - nested.mean_auc);
}

// Nested selection among a useless candidate (an RBF kernel so narrow that it
// is the identity: every unseen object gets the same score) and a good one
// picks the good one in every outer fold.
TEST(Evaluation, NestedSelectionPicksTheCandidateThatRanksHeldOutObjects) {
  ContextCacheOptions narrow;
  narrow.rbf_scale = 1e-9;
  auto cache = ContextCache::Build(Objects(), narrow);
  ASSERT_TRUE(cache.ok());
  LabelSet some;
  for (const char* p : {"yellow", "can", "full", "heavy", "water"}) some.votes[p] = testing::Annotations().votes.at(p);
  ConceptModelOptions good, useless;
  good.boost_gain = useless.boost_gain = 0;
  useless.kernel = Kernel::kRbf;
  CrossValidationOptions cv;
  cv.folds = 3;
  cv.repeats = 2;
  EXPECT_NEAR(CrossValidate(*cache, some, useless, cv).mean_auc, 0.5, 1e-9);
  cv.candidates = {useless, good};
  EvaluationReport nested = CrossValidate(*cache, some, ConceptModelOptions(), cv);
  ASSERT_EQ(nested.chosen.size(), 2u);
  EXPECT_EQ(nested.chosen[1], 6);
  EXPECT_GT(nested.mean_auc, 0.8);
}

// Training on noisy votes and scoring against the gold labels: the folds are
// over the gold labels' objects, the training labels are the votes.
TEST(Evaluation, TrainOnVotesScoreOnGold) {
  LabelSet gold, flipped;
  for (const char* p : {"yellow", "can", "full"}) gold.votes[p] = testing::Annotations().votes.at(p);
  for (const auto& [p, objects] : gold.votes)
    for (const auto& [oidx, v] : objects) flipped.Set(p, oidx, v.negative, v.positive);  // every vote wrong
  CrossValidationOptions cv;
  cv.folds = 3;
  cv.repeats = 2;
  EvaluationReport right = CrossValidate(*Cache(), gold, gold, ConceptModelOptions(), cv);
  EvaluationReport wrong = CrossValidate(*Cache(), flipped, gold, ConceptModelOptions(), cv);
  EXPECT_GT(right.mean_auc, 0.8);
  EXPECT_LT(wrong.mean_auc, 0.2);
  EXPECT_NEAR(wrong.mean_auc, 1.0 - right.mean_auc, 0.05);
}

// A snapshot's own models scored as they are: the same figures as training on
// the same labels and scoring the split (every predicate with a trained model).
TEST(Evaluation, StoreFromASnapshotScoresLikeTheSplit) {
  auto train = LoadLabelFile(kFixtures + "/train_labels.csv", Objects());
  auto test = LoadLabelFile(kFixtures + "/test_labels.csv", Objects());
  ASSERT_TRUE(train.ok() && test.ok());
  ConceptStore store(Cache());
  ASSERT_TRUE(store.AddLabels(*train).ok());
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "gda_perception_snapshot";
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(store.Save((dir / "concepts.json").string()).ok());
  auto loaded = ConceptStore::Load((dir / "concepts.json").string(), Cache());
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  EvaluationReport from_store = EvaluateStore(*loaded, *test);
  EvaluationReport split = EvaluateSplit(*Cache(), *train, *test, ConceptModelOptions(), /*min_train_per_class=*/1);
  EXPECT_EQ(from_store.SummaryLine(), split.SummaryLine());
  EXPECT_GT(from_store.counted, 30);
  // A predicate the store never heard of does not count.
  LabelSet extra = *test;
  extra.Set("zzz", 1, 1, 0);
  extra.Set("zzz", 2, 0, 1);
  EXPECT_EQ(EvaluateStore(*loaded, extra).counted, from_store.counted);
  std::filesystem::remove_all(dir);
}

// With descriptions, what the agent grounds with is scored on the objects the
// model holds no votes for, and a word only described (never asked about)
// counts; without, only trained classifiers do.
TEST(Evaluation, StoreWithDescriptionsScoresWhatTheAgentGroundsWith) {
  ConceptStore store(Cache());
  ASSERT_TRUE(store.AddPredicate("pringles").ok());
  // 13 described by 9 of its 10 describers, 26 by none of its 12.
  ASSERT_TRUE(store.SetDescriptions({{"pringles", {{13, 9}}}}, std::map<int, int>{{13, 10}, {26, 12}}).ok());
  LabelSet test;
  test.Set("pringles", 13, 1, 0);
  test.Set("pringles", 26, 0, 1);
  EXPECT_EQ(EvaluateStore(store, test).counted, 0);  // untrained: the classifier says 0.5 everywhere
  EvaluationReport described = EvaluateStore(store, test, /*with_descriptions=*/true);
  EXPECT_EQ(described.counted, 1);
  EXPECT_DOUBLE_EQ(described.mean_auc, 1.0);
}

TEST(Evaluation, UnknownContextIsAnError) {
  ContextCacheOptions options;
  options.contexts = {"look-fc7", "sniff-smell"};
  auto cache = ContextCache::Build(Objects(), options);
  ASSERT_FALSE(cache.ok());
  EXPECT_NE(cache.status().message().find("sniff-smell"), std::string::npos);
}

}  // namespace
}  // namespace gda::perception
