#include "agent/perception/concept_store.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "tests/agent/perception/test_world.h"

namespace gda::perception {
namespace {

using testing::Annotations;
using testing::Cache;

ConceptStore TrainedStore() {
  ConceptStore store(Cache());
  EXPECT_TRUE(store.AddLabels(Annotations()).ok());
  return store;
}

std::string TempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("gda_perception_" + name)).string();
}

TEST(ConceptStore, UnknownWordGivesOneHalf) {
  ConceptStore store(Cache());
  EXPECT_FALSE(store.Has("yellow"));
  EXPECT_EQ(store.Confidence("yellow", 6), 0.5);
  EXPECT_EQ(store.AddLabel("yellow", 6, true).code(), StatusCode::kNotFound);
}

TEST(ConceptStore, NewPredicateLearnsOnline) {
  ConceptStore store(Cache());
  ASSERT_TRUE(store.AddPredicate("yellowish").ok());
  EXPECT_FALSE(store.AddPredicate("yellowish").ok());
  EXPECT_FALSE(store.AddPredicate("Bad Word").ok());
  EXPECT_EQ(store.Confidence("yellowish", 13), 0.5);
  for (const auto& [oidx, v] : Annotations().votes.at("yellow"))
    ASSERT_TRUE(store.AddLabel("yellowish", oidx, v.Majority() > 0).ok());
  EXPECT_TRUE(store.Find("yellowish")->trained());
  EXPECT_DOUBLE_EQ(store.Confidence("yellowish", 5), 2.0 / 3.0);  // labelled: smoothed vote
  EXPECT_NE(store.Confidence("yellowish", 13), 0.5);              // unlabelled: the ensemble
  EXPECT_EQ(store.AddLabel("yellowish", 999, true).code(), StatusCode::kInvalidArgument);
}

TEST(ConceptStore, OnlineRetrainWith24LabelledObjectsIsFast) {
  ConceptStore store = TrainedStore();
  auto start = std::chrono::steady_clock::now();
  ASSERT_TRUE(store.AddLabel("rattles", 6, true).ok());
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  // The budget is 50 ms between two dialog turns; allow slack for sanitizer builds.
  EXPECT_LT(ms, 250.0);
  EXPECT_DOUBLE_EQ(store.Confidence("rattles", 6), 2.0 / 3.0);
}

TEST(ConceptStore, SynonymsShareOneModel) {
  ConceptStore store = TrainedStore();
  ASSERT_TRUE(store.AddSynonym("cola", "can").ok());
  EXPECT_EQ(store.Canonical("cola"), "can");
  EXPECT_EQ(store.Find("cola"), store.Find("can"));
  EXPECT_EQ(store.Confidence("cola", 26), store.Confidence("can", 26));
  ASSERT_TRUE(store.AddLabel("cola", 26, true).ok());  // a label for the synonym teaches the shared model
  EXPECT_DOUBLE_EQ(store.Confidence("can", 26), 2.0 / 3.0);
  EXPECT_FALSE(store.AddSynonym("can", "can").ok());
  EXPECT_EQ(store.AddSynonym("x", "nosuchword").code(), StatusCode::kNotFound);
  // A word with its own model merges its labels into the target's.
  ASSERT_TRUE(store.AddSynonym("metal", "aluminum").ok());
  EXPECT_EQ(store.Find("metal"), store.Find("aluminum"));
  EXPECT_EQ(store.Find("aluminum")->labels().at(8).total(), 2);
  auto preds = store.Predicates();
  EXPECT_EQ(std::count(preds.begin(), preds.end(), "metal"), 0);
}

TEST(ConceptStore, SaveLoadRoundTripGivesIdenticalConfidences) {
  ConceptStore store = TrainedStore();
  ASSERT_TRUE(store.AddPredicate("squeaky").ok());
  ASSERT_TRUE(store.AddSynonym("cola", "can").ok());
  const std::string path = TempPath("roundtrip.json");
  ASSERT_TRUE(store.Save(path).ok());
  auto loaded = ConceptStore::Load(path, Cache());
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  EXPECT_EQ(loaded->Predicates(), store.Predicates());
  EXPECT_EQ(loaded->Canonical("cola"), "can");
  for (const std::string& p : store.Predicates())
    for (int oidx : Cache()->oidx()) ASSERT_EQ(loaded->Confidence(p, oidx), store.Confidence(p, oidx)) << p << " " << oidx;
  // The loaded store keeps learning like the original.
  ASSERT_TRUE(loaded->AddLabel("heavy", 6, false).ok());
  ASSERT_TRUE(store.AddLabel("heavy", 6, false).ok());
  EXPECT_EQ(loaded->Confidence("heavy", 13), store.Confidence("heavy", 13));
  std::remove(path.c_str());
}

TEST(ConceptStore, RejectsNewerVersion) {
  auto loaded = ConceptStore::Load(testing::kFixtures + "/newer_version.json", Cache());
  ASSERT_FALSE(loaded.ok());
  EXPECT_EQ(loaded.status().code(), StatusCode::kUnsupported);
  EXPECT_NE(loaded.status().message().find("version 999 is newer"), std::string::npos) << loaded.status().message();
}

// Version 1 files (no pair_boost options) still load; their models keep the
// weighting they were saved with and relearn nothing.
TEST(ConceptStore, LoadsVersionOneFiles) {
  std::string path = TempPath("v1.json");
  std::ofstream(path) << R"({"magic": "gda-concepts", "version": 1,
    "options": {"classifier": "kernel_ridge", "kernel": "linear", "weighting": "correlation",
                "combination": "average_scores", "weight_power": 1.0, "ridge": 1.0,
                "class_balanced": true, "score_scale": 3.0},
    "contexts": ["nothing-like-ours"], "predicates": {"yellow": {"labels": [[4, 1, 0], [0, 0, 1], [5, 1, 0],
    [3, 0, 1], [19, 1, 0], [9, 0, 1]], "trained": false, "weights": [], "confidence": []}}, "synonyms": {}})";
  auto loaded = ConceptStore::Load(path, Cache());
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  EXPECT_EQ(loaded->options().weighting, ContextWeighting::kCorrelation);
  EXPECT_TRUE(loaded->Find("yellow")->trained());  // contexts differ: retrained from the labels
  std::remove(path.c_str());
}

// Version 2 files (no ridges, vote_target, prior_threshold; kernel written)
// keep the options they were trained with, not today's defaults, and their
// stored confidences.
TEST(ConceptStore, LoadsVersionTwoFilesWithTheOptionsTheyWereTrainedWith) {
  std::string contexts = "[";
  for (const ContextFeatures& c : Cache()->contexts()) contexts += (contexts.size() > 1 ? ",\"" : "\"") + c.name + "\"";
  contexts += "]";
  std::string path = TempPath("v2.json");
  std::ofstream(path) << R"({"magic": "gda-concepts", "version": 2,
    "options": {"classifier": "kernel_ridge", "kernel": "linear", "weighting": "pair_boost",
                "combination": "average_scores", "weight_power": 1.0, "ridge": 1.0, "class_balanced": true,
                "score_scale": 3.0, "boost_gain": 2.0, "boost_threshold": 0.8},
    "contexts": )" + contexts + R"(, "predicates": {"yellow": {"labels": [[4, 1, 0], [0, 0, 1], [5, 1, 0],
    [3, 0, 1]], "trained": true, "weights": [0.2, 0.2, 0.2, 0.2, 0.2], "confidence": [[6, 0.25], [13, 0.75]]}},
    "synonyms": {}})";
  auto loaded = ConceptStore::Load(path, Cache());
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  const ConceptModelOptions& o = loaded->options();
  EXPECT_EQ(o.kernel, Kernel::kLinear);
  EXPECT_TRUE(o.ridges.empty());
  EXPECT_EQ(o.vote_target, VoteTarget::kMajority);
  EXPECT_FALSE(o.prior_threshold);
  EXPECT_EQ(o.vote_pseudocount, 0.0) << "every object weighed the same, as then";
  EXPECT_EQ(loaded->Confidence("yellow", 13), 0.75);  // restored, not retrained
  EXPECT_EQ(loaded->Confidence("yellow", 6), 0.25);
  std::remove(path.c_str());
}

// Version 3 writes every option; they read back as written.
TEST(ConceptStore, VersionFiveRoundTripsEveryOption) {
  ConceptModelOptions o;
  o.kernel = Kernel::kRbf;
  o.combination = Combination::kAverageRanks;
  o.classifier = Classifier::kTrialRidge;
  o.ridges = {0.5, 2.0};
  o.vote_target = VoteTarget::kRelativeSoft;
  o.prior_threshold = false;
  o.vote_pseudocount = 5.0;
  ConceptStore store(Cache(), o);
  ASSERT_TRUE(store.AddPredicate("squeaky").ok());
  const std::string path = TempPath("v3.json");
  ASSERT_TRUE(store.Save(path).ok());
  auto loaded = ConceptStore::Load(path, Cache());
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  const ConceptModelOptions& l = loaded->options();
  EXPECT_EQ(l.kernel, Kernel::kRbf);
  EXPECT_EQ(l.combination, Combination::kAverageRanks);
  EXPECT_EQ(l.classifier, Classifier::kTrialRidge);
  EXPECT_EQ(l.ridges, o.ridges);
  EXPECT_EQ(l.vote_target, VoteTarget::kRelativeSoft);
  EXPECT_FALSE(l.prior_threshold);
  EXPECT_EQ(l.vote_pseudocount, 5.0);
  std::ifstream in(path);
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("\"version\":5"), std::string::npos);
  std::remove(path.c_str());
}

TEST(ConceptStore, RejectsFilesThatAreNotConceptModels) {
  const std::string path = TempPath("bad_magic.json");
  std::ofstream(path) << R"({"magic": "something-else", "version": 1})";
  auto loaded = ConceptStore::Load(path, Cache());
  EXPECT_EQ(loaded.status().code(), StatusCode::kCorruption);
  std::ofstream(path) << "not json";
  EXPECT_FALSE(ConceptStore::Load(path, Cache()).ok());
  std::ofstream(path) << R"({"magic": "gda-concepts", "version": 1, "contexts": 3, "predicates": {}})";
  EXPECT_EQ(ConceptStore::Load(path, Cache()).status().code(), StatusCode::kCorruption);
  EXPECT_EQ(ConceptStore::Load(TempPath("missing.json"), Cache()).status().code(), StatusCode::kIoError);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace gda::perception
