// Training from vote counts: how votes become targets, and the retrain job's
// ConceptStore::SetVotes.
#include <gtest/gtest.h>

#include <chrono>

#include "agent/perception/concept_store.h"
#include "agent/perception/context_classifier.h"
#include "tests/agent/perception/test_world.h"

namespace gda::perception {
namespace {

using testing::Annotations;
using testing::Cache;

TEST(VoteTargets, MajorityMarginSoftAndRelative) {
  std::map<int, LabelVotes> votes = {{3, {4, 1}}, {4, {1, 1}}, {5, {1, 3}}, {7, {0, 2}}};
  // Majority: the tie (object 4) is left out; every object weight 1.
  TrainingSet maj = ConceptModel::MakeTrainingSet(*Cache(), votes, VoteTarget::kMajority);
  ASSERT_EQ(maj.size(), 3);
  EXPECT_EQ(maj.y, (std::vector<int>{1, -1, -1}));
  EXPECT_EQ(maj.target, (std::vector<double>{1, -1, -1}));
  EXPECT_EQ(maj.weight, (std::vector<double>{1, 1, 1}));
  // Margin: weight |pos - neg| / n.
  TrainingSet margin = ConceptModel::MakeTrainingSet(*Cache(), votes, VoteTarget::kMargin);
  EXPECT_EQ(margin.y, maj.y);
  EXPECT_DOUBLE_EQ(margin.weight[0], 3.0 / 5.0);
  EXPECT_DOUBLE_EQ(margin.weight[1], 2.0 / 4.0);
  EXPECT_DOUBLE_EQ(margin.weight[2], 1.0);
  // Soft: target (pos - neg) / n.
  TrainingSet soft = ConceptModel::MakeTrainingSet(*Cache(), votes, VoteTarget::kSoft);
  EXPECT_DOUBLE_EQ(soft.target[0], 0.6);
  EXPECT_DOUBLE_EQ(soft.target[1], -0.5);
  EXPECT_DOUBLE_EQ(soft.target[2], -1.0);
  EXPECT_EQ(soft.weight, maj.weight);
  // With a pseudocount k, weight n / (n + k): one answer counts less than twenty.
  TrainingSet weighed = ConceptModel::MakeTrainingSet(*Cache(), votes, VoteTarget::kSoft, 2.0);
  EXPECT_EQ(weighed.target, soft.target);
  EXPECT_DOUBLE_EQ(weighed.weight[0], 5.0 / 7.0);
  EXPECT_DOUBLE_EQ(weighed.weight[1], 4.0 / 6.0);
  EXPECT_DOUBLE_EQ(weighed.weight[2], 2.0 / 4.0);
}

// The gold annotations hold one vote per object: the pseudocount weighs every
// object alike and the models are the same as without it.
TEST(VoteTargets, OneVoteEachIsUnweighed) {
  ConceptModelOptions with, without;
  without.vote_pseudocount = 0;
  ConceptModel a, b;
  for (const auto& [oidx, v] : Annotations().votes.at("yellow")) a.SetVotes(oidx, v), b.SetVotes(oidx, v);
  a.Train(*Cache(), with);
  b.Train(*Cache(), without);
  ASSERT_TRUE(a.trained());
  for (int oidx = 0; oidx < 32; ++oidx) EXPECT_NEAR(a.ClassifierConfidence(oidx), b.ClassifierConfidence(oidx), 1e-12);
}

// Workers answer "which of these are yellow?" with one object or "none", so a
// yellow object collects more no's than yes's: the majority has no positive to
// learn from, the rate relative to the predicate's base rate has.
TEST(VoteTargets, RelativeRateLearnsWhereTheMajorityCannot) {
  ConceptModel m;
  for (const auto& [oidx, v] : Annotations().votes.at("yellow"))
    m.SetVotes(oidx, v.positive > 0 ? LabelVotes{3, 5} : LabelVotes{1, 9});
  ConceptModelOptions options;
  options.vote_target = VoteTarget::kMajority;
  m.Train(*Cache(), options);
  EXPECT_FALSE(m.trained());
  options.vote_target = VoteTarget::kRelative;
  m.Train(*Cache(), options);
  ASSERT_TRUE(m.trained());
  TrainingSet set = ConceptModel::MakeTrainingSet(*Cache(), m.labels(), VoteTarget::kRelative);
  EXPECT_EQ(set.positives(), Annotations().CountClass("yellow", 1));
  // One vote per object (gold labels): relative is the majority.
  TrainingSet gold_rel = ConceptModel::MakeTrainingSet(*Cache(), Annotations().votes.at("yellow"), VoteTarget::kRelative);
  TrainingSet gold_maj = ConceptModel::MakeTrainingSet(*Cache(), Annotations().votes.at("yellow"), VoteTarget::kMajority);
  EXPECT_EQ(gold_rel.y, gold_maj.y);
}

// With one vote per object every target gives the same model.
TEST(VoteTargets, SingleVotesTrainTheSameModelUnderEveryTarget) {
  ConceptModel m;
  for (const auto& [oidx, v] : Annotations().votes.at("heavy")) m.SetVotes(oidx, v);
  ConceptModelOptions options;
  m.Train(*Cache(), options);
  std::map<int, double> base = m.classifier_confidence();
  for (VoteTarget t : {VoteTarget::kMajority, VoteTarget::kMargin, VoteTarget::kSoft, VoteTarget::kRelative}) {
    options.vote_target = t;
    m.Train(*Cache(), options);
    for (const auto& [oidx, c] : base) EXPECT_NEAR(m.ClassifierConfidence(oidx), c, 1e-9) << ToString(t) << " " << oidx;
  }
}

// Conversation-like votes for every annotated predicate: several per
// (predicate, object), the gold label winning most of them.
LabelSet NoisyVotes() {
  LabelSet votes;
  int k = 0;
  for (const auto& [p, objects] : Annotations().votes)
    for (const auto& [oidx, v] : objects) {
      int agree = 2 + (k % 3), disagree = k % 2;
      ++k;
      bool yes = v.Majority() > 0;
      votes.Set(p, oidx, yes ? agree : disagree, yes ? disagree : agree);
    }
  return votes;
}

TEST(ConceptStoreVotes, SetVotesReplacesTheVotesOfNamedPredicatesAndRetrains) {
  ConceptStore store(Cache());
  ASSERT_TRUE(store.AddLabels(Annotations()).ok());
  ASSERT_TRUE(store.AddSynonym("cola", "can").ok());
  const double heavy_before = store.Confidence("heavy", 6);
  LabelSet votes;
  votes.Set("yellow", 4, 3, 1);
  votes.Set("yellow", 0, 0, 5);
  votes.Set("yellow", 5, 2, 0);
  votes.Set("cola", 2, 4, 0);  // a synonym: counts for can
  votes.Set("can", 2, 1, 1);
  votes.Set("can", 3, 0, 2);
  votes.Set("squeaky", 1, 2, 0);  // new
  votes.Set("squeaky", 9, 0, 3);
  ASSERT_TRUE(store.SetVotes(votes).ok());
  const ConceptModel* yellow = store.Find("yellow");
  ASSERT_EQ(yellow->labels().size(), 3u);  // every other object lost its yellow label
  EXPECT_EQ(yellow->labels().at(4).positive, 3);
  EXPECT_EQ(yellow->labels().at(4).negative, 1);
  EXPECT_TRUE(yellow->trained());
  EXPECT_DOUBLE_EQ(store.Confidence("yellow", 4), 4.0 / 6.0);
  const ConceptModel* can = store.Find("can");
  ASSERT_EQ(can->labels().size(), 2u);
  EXPECT_EQ(can->labels().at(2).positive, 5);
  EXPECT_EQ(can->labels().at(2).negative, 1);
  EXPECT_FALSE(store.Predicates().empty());
  EXPECT_TRUE(store.Has("squeaky"));
  EXPECT_TRUE(store.Find("squeaky")->trained());
  EXPECT_EQ(store.Confidence("heavy", 6), heavy_before);  // not named: untouched
}

TEST(ConceptStoreVotes, SetVotesIsAllOrNothing) {
  ConceptStore store(Cache());
  ASSERT_TRUE(store.AddLabels(Annotations()).ok());
  const size_t yellow_labels = store.Find("yellow")->labels().size();
  LabelSet votes;
  votes.Set("yellow", 4, 3, 1);
  votes.Set("yellow", 999, 1, 0);
  EXPECT_EQ(store.SetVotes(votes).code(), StatusCode::kInvalidArgument);
  EXPECT_EQ(store.Find("yellow")->labels().size(), yellow_labels);
  LabelSet bad;
  bad.Set("Not A Word", 4, 1, 0);
  EXPECT_EQ(store.SetVotes(bad).code(), StatusCode::kInvalidArgument);
  EXPECT_FALSE(store.Has("Not A Word"));
}

TEST(ConceptStoreVotes, RetrainingEveryPredicateFromVotesIsFastAndThreadIndependent) {
  const LabelSet votes = NoisyVotes();
  ConceptStore one(Cache()), many(Cache());
  ASSERT_TRUE(one.SetVotes(votes, 1).ok());
  auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(many.SetVotes(votes, 0).ok());
  double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(s, 10.0);  // the retrain job's budget; ~0.2 s in a release build on 2 cores
  EXPECT_EQ(many.Predicates().size(), Annotations().votes.size());
  for (const std::string& p : one.Predicates())
    for (int oidx : Cache()->oidx()) ASSERT_EQ(one.Confidence(p, oidx), many.Confidence(p, oidx)) << p << " " << oidx;
  // The votes' majorities are the gold labels: the models learnt them.
  EXPECT_GT(many.Find("yellow")->ClassifierConfidence(5), many.Find("yellow")->ClassifierConfidence(0));
}

}  // namespace
}  // namespace gda::perception
