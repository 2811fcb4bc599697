// Prints the figures of the concept models: the leave-objects-out cross-
// validation estimate of mean ROC-AUC / F1 / kappa on the 24 annotated objects
// (for our method and the paper's), and the latency of adding one label and
// retraining a predicate with 24 labelled objects.
//   perception_bench [--folds K|loo] [--repeats R] [--classifier krr|svm]
//                    [--kernel mixed|rbf|linear] [--zero-threshold] [--weighting pair|corr|auc|kappa|uniform]
//                    [--boost GAIN,THRESHOLD] [--power P] [--ridge L] [--unbalanced]
//                    [--per-dimension] [--contexts a,b] [--table] [--latency-only]
// The paper's method: --classifier svm --weighting kappa --unbalanced --no-pool
// --transform none --per-dimension --zero-threshold.
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include <algorithm>

#include "agent/perception/concept_store.h"
#include "agent/perception/context_cache.h"
#include "agent/perception/evaluation.h"
#include "agent/perception/label_set.h"
#include "agent/util/strings.h"
#include "agent/world/world.h"

using namespace gda;
using namespace gda::perception;

int main(int argc, char** argv) {
  ConceptModelOptions opt;
  CrossValidationOptions cv;
  ContextCacheOptions cache_opt;
  bool table = false, latency_only = false, by_group = false;  // --folds groups: leave one object group out
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--folds") { std::string v = next(); by_group = v == "groups"; cv.folds = v == "loo" ? 0 : std::atoi(v.c_str()); }
    else if (a == "--repeats") cv.repeats = std::atoi(next().c_str());
    else if (a == "--classifier") { std::string v = next(); opt.classifier = v == "svm" ? Classifier::kLinearSvm : v == "trial" ? Classifier::kTrialRidge : Classifier::kKernelRidge; }
    else if (a == "--kernel") { std::string v = next(); opt.kernel = v == "linear" ? Kernel::kLinear : v == "rbf" ? Kernel::kRbf : Kernel::kMixed; }
    else if (a == "--votes-target") { std::string v = next(); opt.vote_target = v == "majority" ? VoteTarget::kMajority : v == "margin" ? VoteTarget::kMargin : VoteTarget::kSoft; }
    else if (a == "--zero-threshold") opt.prior_threshold = false;
    else if (a == "--weighting") { std::string v = next(); opt.weighting = v == "kappa" ? ContextWeighting::kKappa : v == "uniform" ? ContextWeighting::kUniform : v == "corr" ? ContextWeighting::kCorrelation : v == "pair" ? ContextWeighting::kPairBoost : ContextWeighting::kAuc; }
    else if (a == "--boost") { auto v = Split(next(), ','); opt.boost_gain = std::atof(v.at(0).c_str()); opt.boost_threshold = std::atof(v.at(1).c_str()); }
    else if (a == "--per-dimension") cache_opt.standardize = Standardize::kPerDimension;
    else if (a == "--power") opt.weight_power = std::atof(next().c_str());
    else if (a == "--ridge") opt.ridge = std::atof(next().c_str());
    else if (a == "--unbalanced") opt.class_balanced = false;
    else if (a == "--contexts") cache_opt.contexts = Split(next(), ',');
    else if (a == "--transform") cache_opt.transform = next() == "none" ? FeatureTransform::kNone : FeatureTransform::kSignedSqrt;
    else if (a == "--rbf-scale") cache_opt.rbf_scale = std::atof(next().c_str());
    else if (a == "--sum-kernels") opt.combination = Combination::kSumKernels;
    else if (a == "--no-pool") cache_opt.pool_modalities = false;
    else if (a == "--table") table = true;
    else if (a == "--latency-only") latency_only = true;
    else { std::fprintf(stderr, "unknown flag %s\n", a.c_str()); return 2; }
  }
  auto world = world::World::Load(world::WorldPaths::Default());
  if (!world.ok()) { std::fprintf(stderr, "%s\n", world.status().message().c_str()); return 1; }
  if (by_group)
    for (const char* g : {"train1", "train2", "train3"}) {
      std::vector<int> in = world->objects().InSplit(g);
      cv.groups.emplace_back(in.begin(), in.end());
    }
  auto t0 = std::chrono::steady_clock::now();
  auto cache = ContextCache::Build(world->objects(), cache_opt);
  if (!cache.ok()) { std::fprintf(stderr, "%s\n", cache.status().message().c_str()); return 1; }
  auto t1 = std::chrono::steady_clock::now();
  std::printf("context cache: %d contexts, %d objects, built in %.1f ms\n", cache->num_contexts(), cache->num_objects(),
              std::chrono::duration<double, std::milli>(t1 - t0).count());
  LabelSet labels = LabelSet::FromAnnotations(world->annotations());
  if (!latency_only) {
    auto c0 = std::chrono::steady_clock::now();
    EvaluationReport report = CrossValidate(*cache, labels, opt, cv);
    auto c1 = std::chrono::steady_clock::now();
    if (table) std::printf("%s", report.Table().c_str());
    std::printf("cv=%s %s (%.1f s)\n", by_group ? "by-group" : cv.folds == 0 ? "loo-pooled" : (std::to_string(cv.folds) + "fold-x" + std::to_string(cv.repeats)).c_str(),
                report.SummaryLine().c_str(), std::chrono::duration<double>(c1 - c0).count());
  }
  // Online learning: a store trained on all 81 predicates of the 24 annotated
  // objects; each step adds one label for one predicate (cycling over the
  // predicates and the 8 test objects) and retrains that predicate.
  auto shared = std::make_shared<const ContextCache>(std::move(*cache));
  ConceptStore store(shared, opt);
  if (Status s = store.AddLabels(labels); !s.ok()) { std::fprintf(stderr, "%s\n", s.message().c_str()); return 1; }
  std::vector<std::string> preds = store.Predicates();
  std::vector<int> test = world->objects().InSplit("test");
  std::vector<double> ms;
  for (int step = 0; step < 200; ++step) {
    const std::string& p = preds[step % preds.size()];
    auto s0 = std::chrono::steady_clock::now();
    Status s = store.AddLabel(p, test[step % test.size()], step % 3 == 0);
    ms.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - s0).count());
    if (!s.ok()) { std::fprintf(stderr, "%s\n", s.message().c_str()); return 1; }
  }
  std::sort(ms.begin(), ms.end());
  std::printf("online add-one-label+retrain (24-25 labelled objects, %d contexts, %zu samples): p50=%.3f ms p99=%.3f ms max=%.3f ms\n",
              shared->num_contexts(), ms.size(), ms[ms.size() / 2], ms[ms.size() * 99 / 100], ms.back());
  return 0;
}
