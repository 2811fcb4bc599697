#include "agent/perception/evaluation.h"

#include <gtest/gtest.h>

#include <regex>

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

TEST(Evaluation, UnknownContextIsAnError) {
  ContextCacheOptions options;
  options.contexts = {"look-fc7", "sniff-smell"};
  auto cache = ContextCache::Build(Objects(), options);
  ASSERT_FALSE(cache.ok());
  EXPECT_NE(cache.status().message().find("sniff-smell"), std::string::npos);
}

}  // namespace
}  // namespace gda::perception
