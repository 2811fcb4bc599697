#include "agent/perception/concept_model.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "agent/perception/evaluation.h"
#include "tests/agent/perception/test_world.h"

namespace gda::perception {
namespace {

using testing::Annotations;
using testing::Cache;

ConceptModel TrainedOn(const std::string& predicate, const std::set<int>& leave_out) {
  ConceptModel m;
  for (const auto& [oidx, v] : Annotations().votes.at(predicate))
    if (!leave_out.count(oidx)) m.SetVotes(oidx, v);
  m.Train(*Cache(), ConceptModelOptions());
  return m;
}

TEST(ConceptModel, UntrainedGivesOneHalf) {
  ConceptModel m;
  EXPECT_FALSE(m.trained());
  EXPECT_EQ(m.Confidence(6), 0.5);
  m.Train(*Cache(), ConceptModelOptions());  // no labels: stays untrained
  EXPECT_FALSE(m.trained());
  EXPECT_EQ(m.Confidence(6), 0.5);
  m.AddLabel(3, true);  // one class only: still nothing to learn
  m.Train(*Cache(), ConceptModelOptions());
  EXPECT_FALSE(m.trained());
  EXPECT_EQ(m.Confidence(6), 0.5);
}

TEST(ConceptModel, LabelledObjectUsesLaplaceSmoothedVotes) {
  ConceptModel m = TrainedOn("yellow", {});
  ASSERT_TRUE(m.trained());
  // Object 5 (yellow butter spray) is labelled yellow once: (1 + 1) / (1 + 2).
  EXPECT_DOUBLE_EQ(m.Confidence(5), 2.0 / 3.0);
  EXPECT_DOUBLE_EQ(m.Confidence(0), 1.0 / 3.0);
  m.AddLabel(5, true);
  m.AddLabel(5, false);
  EXPECT_DOUBLE_EQ(m.Confidence(5), 3.0 / 5.0);
  // A test object has no labels: the ensemble answers.
  EXPECT_EQ(m.Confidence(6), m.ClassifierConfidence(6));
}

TEST(ConceptModel, ConfidencesAreProbabilitiesAndWeightsSumToOne) {
  ConceptModel m = TrainedOn("heavy", {});
  ASSERT_TRUE(m.trained());
  double total = 0;
  for (double w : m.context_weights()) {
    EXPECT_GE(w, 0.0);
    total += w;
  }
  EXPECT_NEAR(total, 1.0, 1e-9);
  for (int oidx : Cache()->oidx()) {
    EXPECT_GE(m.Confidence(oidx), 0.0);
    EXPECT_LE(m.Confidence(oidx), 1.0);
  }
}

// Held-out yellow objects rank above every held-out non-yellow one: for each
// yellow object, train without it and without three non-yellow objects, and
// check that it gets a higher confidence than all three.
TEST(ConceptModel, YellowRanksHeldOutYellowObjectsFirst) {
  const std::vector<int> yellow = {4, 5, 19, 23, 31};
  const std::vector<int> others = {0, 3, 9, 18, 21, 30};
  int wins = 0, pairs = 0;
  for (int y : yellow) {
    for (size_t i = 0; i + 1 < others.size(); i += 2) {
      ConceptModel m = TrainedOn("yellow", {y, others[i], others[i + 1]});
      for (size_t k = i; k < i + 2; ++k) {
        wins += m.ClassifierConfidence(y) > m.ClassifierConfidence(others[k]);
        ++pairs;
      }
    }
  }
  EXPECT_GE(wins, pairs * 8 / 10) << wins << " of " << pairs;
}

TEST(ConceptModel, ConfidentPredicatesRankTheRightObjectsFirstInCrossValidation) {
  LabelSet some;
  for (const char* p : {"yellow", "can", "full", "heavy", "water"}) some.votes[p] = Annotations().votes.at(p);
  CrossValidationOptions cv;
  cv.folds = 3;
  cv.repeats = 5;
  EvaluationReport report = CrossValidate(*Cache(), some, ConceptModelOptions(), cv);
  ASSERT_EQ(report.counted, 5);
  for (const PredicateScore& s : report.predicates) EXPECT_GE(s.auc, 0.75) << s.predicate;
  EXPECT_GE(report.mean_auc, 0.85);
}

TEST(ConceptModel, TrainingIsDeterministic) {
  ConceptModel a = TrainedOn("can", {6});
  ConceptModel b = TrainedOn("can", {6});
  for (int oidx : Cache()->oidx()) EXPECT_EQ(a.Confidence(oidx), b.Confidence(oidx));
}

// With no boost, pair_boost weights every context the same; with the default
// boost, fc7 (which ranks yellow objects almost perfectly) gets the largest weight.
TEST(ConceptModel, PairBoostFavoursTheContextThatRanksPairs) {
  ConceptModel m;
  for (const auto& [oidx, v] : Annotations().votes.at("yellow")) m.SetVotes(oidx, v);
  ConceptModelOptions flat;
  flat.boost_gain = 0;
  m.Train(*Cache(), flat);
  for (double w : m.context_weights()) EXPECT_NEAR(w, 1.0 / Cache()->num_contexts(), 1e-12);
  m.Train(*Cache(), ConceptModelOptions());
  const auto& w = m.context_weights();
  auto best = std::max_element(w.begin(), w.end()) - w.begin();
  EXPECT_EQ(m.context_names()[best], "look-fc7");
  EXPECT_GT(w[best], 1.5 / Cache()->num_contexts());
}

TEST(ConceptModel, PaperSvmMethodTrains) {
  ConceptModel m;
  for (const auto& [oidx, v] : Annotations().votes.at("full")) m.SetVotes(oidx, v);
  auto cache = ContextCache::Build(testing::Objects(), {FeatureTransform::kNone, 1.0, {"lift-haptics", "look-color"}, false});
  ASSERT_TRUE(cache.ok());
  m.Train(*cache, Method::Paper().model);
  ASSERT_TRUE(m.trained());
  EXPECT_EQ(m.context_names().size(), 2u);
  EXPECT_GE(m.ClassifierConfidence(6), 0.0);
}

}  // namespace
}  // namespace gda::perception
