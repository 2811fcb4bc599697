// `gda eval-perception`: trains concept models on one label file and scores
// the objects of another (objects the models never saw), or estimates the same
// by leave-objects-out cross-validation over one label file.
#include <iostream>

#include "agent/perception/context_cache.h"
#include "agent/perception/evaluation.h"
#include "agent/perception/label_set.h"
#include "agent/util/strings.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"
#include "server/cli/world_flags.h"

namespace gda::cli {

class EvalPerceptionCommand : public Command {
 public:
  std::string Name() const override { return "eval-perception"; }
  std::string Synopsis() const override {
    return "gda eval-perception --train-labels FILE (--test-labels FILE | --cv-folds K|loo) [--contexts LIST] "
           "[--method ours|paper] [--nested]";
  }
  std::string Summary() const override { return "score concept models on held-out objects (F1, kappa, ROC-AUC)"; }
  void DefineFlags(FlagSet& flags) override {
    world_.Define(flags);
    flags.Add("train-labels", &train_path_, "oidx,predicate,label CSV the models are trained on");
    flags.Add("test-labels", &test_path_, "oidx,predicate,label CSV of the objects to score");
    flags.Add("contexts", &contexts_, "comma-separated contexts to use, e.g. look-fc7,lift-haptics (default all)");
    flags.Add("method", &method_, "ours (kernel ridge, pooled modalities) or paper (linear SVM per context)");
    flags.Add("cv-folds", &cv_folds_, "instead of --test-labels: K-fold over the objects of --train-labels, "
                                      "or loo (leave-one-object-out, AUC over pooled held-out confidences)");
    flags.Add("cv-repeats", &cv_repeats_, "random partitions for --cv-folds K");
    flags.Add("seed", &seed_, "seed of the cross-validation partitions");
    flags.Add("nested", &nested_, "with --cv-folds K: each outer fold picks the context-weight boost "
                                  "(pair_boost gain/threshold) by an inner 3-fold x 2 CV on its training objects");
    flags.Add("all", &all_, "also list predicates that do not meet the 3-positive/3-negative rule");
  }
  int Run() override {
    if (train_path_.empty() || (test_path_.empty() == cv_folds_.empty())) {
      std::cerr << "eval-perception: give --train-labels and exactly one of --test-labels, --cv-folds\n";
      return 2;
    }
    auto method = perception::Method::Named(method_);
    if (!method.ok()) return Fail(method.status());
    if (!contexts_.empty()) method->cache.contexts = Split(contexts_, ',');
    auto world = world_.Load();
    if (!world.ok()) return 1;
    auto cache = perception::ContextCache::Build(world->objects(), method->cache);
    if (!cache.ok()) return Fail(cache.status());
    auto train = perception::LoadLabelFile(train_path_, world->objects());
    if (!train.ok()) return Fail(train.status());
    perception::EvaluationReport report;
    if (!cv_folds_.empty()) {
      perception::CrossValidationOptions cv;
      cv.repeats = cv_repeats_;
      cv.seed = static_cast<uint64_t>(seed_);
      if (cv_folds_ == "loo") {
        cv.folds = 0;
      } else {
        auto k = ParseInt(cv_folds_);
        if (!k || *k < 2) return Fail(Status::InvalidArgument("--cv-folds must be an integer >= 2 or 'loo'"));
        cv.folds = *k;
      }
      std::cout << "cross-validation: "
                << (cv.folds == 0 ? std::string("leave-one-object-out, pooled")
                                  : std::to_string(cv.folds) + "-fold over objects x " + std::to_string(cv.repeats) +
                                        " repeats (seed " + std::to_string(seed_) + "), mean over folds")
                << ", method " << method_ << ", " << cache->num_contexts() << " contexts\n";
      if (nested_) {
        if (cv.folds == 0) return Fail(Status::InvalidArgument("--nested needs --cv-folds K"));
        cv.candidates = perception::PairBoostCandidates(method->model);
      }
      report = perception::CrossValidate(*cache, *train, method->model, cv);
      if (nested_) {
        std::cout << "nested selection (folds per candidate gain/threshold):";
        for (size_t i = 0; i < report.chosen.size(); ++i)
          std::cout << " " << cv.candidates[i].boost_gain << "/" << cv.candidates[i].boost_threshold << "="
                    << report.chosen[i];
        std::cout << "\n";
      }
    } else {
      auto test = perception::LoadLabelFile(test_path_, world->objects());
      if (!test.ok()) return Fail(test.status());
      std::cout << "train " << train->Objects().size() << " objects, test " << test->Objects().size()
                << " objects, method " << method_ << ", " << cache->num_contexts() << " contexts\n";
      report = perception::EvaluateSplit(*cache, *train, *test, method->model);
    }
    std::cout << report.Table(all_) << report.SummaryLine() << "\n";
    return 0;
  }

 private:
  static int Fail(const Status& s) {
    std::cerr << "eval-perception: " << s.message() << "\n";
    return 1;
  }

  WorldFlags world_;
  std::string train_path_, test_path_, contexts_, method_ = "ours", cv_folds_;
  int cv_repeats_ = 10, seed_ = 2019;
  bool all_ = false, nested_ = false;
};

GDA_DEFINE_COMMAND_FACTORY(EvalPerceptionCommand)

}  // namespace gda::cli
