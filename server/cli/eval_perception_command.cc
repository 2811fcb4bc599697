// `gda eval-perception`: trains concept models on one label file and scores
// the objects of another (objects the models never saw); or estimates the same
// by leave-objects-out cross-validation over one label file (k-fold, random
// splits with a fixed number of test objects, leave-one-object-out), optionally
// nested (every choice of method made on each outer fold's training objects
// only); or scores a snapshot's own concept models as they are.
#include <cstdio>
#include <iostream>
#include <set>
#include <memory>

#include "agent/perception/concept_store.h"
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
    return "gda eval-perception (--train-labels FILE (--test-labels FILE | --cv-folds K|loo|groups | --cv-test-objects N) "
           "| --model DIR --test-labels FILE) [--score-labels FILE] [--nested] [--method ours|paper] "
           "[--contexts LIST] [--min-train N]";
  }
  std::string Summary() const override { return "score concept models on held-out objects (F1, kappa, ROC-AUC)"; }
  void DefineFlags(FlagSet& flags) override {
    world_.Define(flags);
    flags.Add("train-labels", &train_path_, "oidx,predicate,label CSV the models are trained on (a repeated row "
                                            "is one more vote, e.g. workers' conversation votes)");
    flags.Add("test-labels", &test_path_, "oidx,predicate,label CSV of the objects to score");
    flags.Add("model", &model_dir_, "with --test-labels: score this snapshot folder's own concept models "
                                    "(DIR/concepts.json) as they are, without retraining");
    flags.Add("contexts", &contexts_, "comma-separated contexts to use, e.g. look-fc7,lift-haptics (default all)");
    flags.Add("method", &method_, "ours (the defaults, Method::Ours) or paper (linear SVM per context)");
    flags.Add("cv-folds", &cv_folds_, "instead of --test-labels: K-fold over the objects of --train-labels (of --score-labels when given), "
                                      "or loo (leave-one-object-out, AUC over pooled held-out confidences), "
                                      "or groups (leave out one of the study's object groups train1/2/3, as its "
                                      "test objects were held out)");
    flags.Add("cv-test-objects", &cv_test_objects_, "instead of --cv-folds: each repeat is one random split "
                                                    "holding out N objects (8: train 16, test 8)");
    flags.Add("cv-repeats", &cv_repeats_, "random partitions for --cv-folds K / splits for --cv-test-objects");
    flags.Add("score-labels", &score_path_, "with --cv-*: score the held-out objects against these labels (e.g. "
                                            "the gold annotations) while training on --train-labels");
    flags.Add("seed", &seed_, "seed of the cross-validation partitions");
    flags.Add("nested", &nested_, "with --cv-*: each outer fold picks its method among the selection candidates "
                                  "(weighting, combination, ridge) by an inner 3-fold x 2 CV on its training "
                                  "objects; prints the inner score of the chosen ones and the optimism");
    flags.Add("min-train", &min_train_, "a predicate counts when training holds this many of each class");
    flags.Add("threads", &threads_, "outer folds in parallel");
    flags.Add("vote-target", &vote_target_, "how an object's votes become its target: soft (default), "
                                            "soft_or_relative, relative, relative_soft, margin or majority");
    flags.Add("all", &all_, "also list predicates that do not meet the class-count rule");
    flags.Add("with-descriptions", &with_descriptions_, "with --model: score the confidence the agent grounds with "
                                                        "(the classifier moved by workers' descriptions of the "
                                                        "object) where the model holds no votes for it");
  }
  int Run() override {
    auto method = perception::Method::Named(method_);
    if (!method.ok()) return Fail(method.status());
    if (!contexts_.empty()) method->cache.contexts = Split(contexts_, ',');
    if (!vote_target_.empty()) {
      auto target = perception::ParseVoteTarget(vote_target_);
      if (!target.ok()) return Fail(target.status());
      method->model.vote_target = *target;
    }
    if (!model_dir_.empty()) return RunModel();
    const bool cv_mode = !cv_folds_.empty() || cv_test_objects_ > 0;
    if (train_path_.empty() || test_path_.empty() == !cv_mode || (!cv_folds_.empty() && cv_test_objects_ > 0)) {
      std::cerr << "eval-perception: give --train-labels and exactly one of --test-labels, --cv-folds, "
                   "--cv-test-objects (or --model DIR --test-labels FILE)\n";
      return 2;
    }
    auto world = world_.Load();
    if (!world.ok()) return 1;
    auto cache = perception::ContextCache::Build(world->objects(), method->cache);
    if (!cache.ok()) return Fail(cache.status());
    auto train = perception::LoadLabelFile(train_path_, world->objects());
    if (!train.ok()) return Fail(train.status());
    perception::EvaluationReport report;
    if (cv_mode) {
      perception::CrossValidationOptions cv;
      cv.repeats = cv_repeats_;
      cv.seed = static_cast<uint64_t>(seed_);
      cv.min_train_per_class = min_train_;
      cv.threads = threads_;
      cv.test_objects = cv_test_objects_;
      if (cv_folds_ == "loo") {
        cv.folds = 0;
      } else if (cv_folds_ == "groups") {
        for (const char* g : {"train1", "train2", "train3"}) {
          std::vector<int> in = world->objects().InSplit(g);
          cv.groups.emplace_back(in.begin(), in.end());
        }
      } else if (!cv_folds_.empty()) {
        auto k = ParseInt(cv_folds_);
        if (!k || *k < 2) return Fail(Status::InvalidArgument("--cv-folds must be an integer >= 2 or 'loo'"));
        cv.folds = *k;
      }
      perception::LabelSet scored = *train;
      if (!score_path_.empty()) {
        auto s = perception::LoadLabelFile(score_path_, world->objects());
        if (!s.ok()) return Fail(s.status());
        scored = std::move(*s);
      }
      std::string protocol =
          !cv.groups.empty() ? std::string("leave one object group out (train1, train2, train3)")
          : cv.test_objects > 0 ? "random splits holding out " + std::to_string(cv.test_objects) + " objects x " +
                                    std::to_string(cv.repeats)
          : cv.folds == 0     ? std::string("leave-one-object-out, pooled")
                              : std::to_string(cv.folds) + "-fold over objects x " + std::to_string(cv.repeats);
      std::cout << "cross-validation: " << protocol << " (seed " << seed_ << "), method " << method_ << ", "
                << cache->num_contexts() << " contexts"
                << (score_path_.empty() ? "" : ", scored against " + score_path_) << "\n";
      std::vector<perception::Candidate> grid;
      if (nested_) {
        grid = perception::SelectionCandidates(method->model);
        for (const auto& c : grid) cv.candidates.push_back(c.options);
      }
      report = perception::CrossValidate(*cache, *train, scored, method->model, cv);
      if (nested_) {
        std::cout << "nested selection (outer folds per candidate):";
        for (size_t i = 0; i < report.chosen.size(); ++i)
          if (report.chosen[i]) std::cout << " [" << grid[i].name << "]=" << report.chosen[i];
        std::cout << "\n";
        std::printf("inner_auc_of_chosen=%.4f outer_auc=%.4f optimism=%+.4f\n", report.inner_auc, report.mean_auc,
                    report.optimism());
      }
      if (report.repeat_auc.size() > 1)
        std::printf("repeats=%zu auc_sd_over_repeats=%.4f\n", report.repeat_auc.size(), report.repeat_auc_sd);
    } else {
      auto test = perception::LoadLabelFile(test_path_, world->objects());
      if (!test.ok()) return Fail(test.status());
      std::cout << "train " << train->Objects().size() << " objects, test " << test->Objects().size()
                << " objects, method " << method_ << ", " << cache->num_contexts() << " contexts\n";
      report = perception::EvaluateSplit(*cache, *train, *test, method->model, min_train_);
    }
    std::cout << report.Table(all_) << report.SummaryLine() << "\n";
    return 0;
  }

 private:
  // --model DIR --test-labels FILE: the snapshot's models as they are.
  int RunModel() {
    if (test_path_.empty() || !train_path_.empty() || !cv_folds_.empty() || cv_test_objects_ > 0) {
      std::cerr << "eval-perception: --model DIR takes --test-labels FILE only (no --train-labels, --cv-*)\n";
      return 2;
    }
    auto world = world_.Load();
    if (!world.ok()) return 1;
    // The same cache a snapshot's agent loads its concepts with (AgentModel::Load).
    auto cache = perception::ContextCache::Build(world->objects());
    if (!cache.ok()) return Fail(cache.status());
    auto store = perception::ConceptStore::Load(model_dir_ + "/concepts.json",
                                                std::make_shared<const perception::ContextCache>(std::move(*cache)));
    if (!store.ok()) return Fail(store.status());
    auto test = perception::LoadLabelFile(test_path_, world->objects());
    if (!test.ok()) return Fail(test.status());
    // Objects the models were told about are not held out: say so.
    std::set<int> test_objects;
    for (int o : test->Objects()) test_objects.insert(o);
    std::set<int> seen;
    for (const std::string& p : store->Predicates())
      for (const auto& [oidx, v] : store->Find(p)->labels())
        if (test_objects.count(oidx)) seen.insert(oidx);
    std::cout << "model " << model_dir_ << ": " << store->Predicates().size() << " predicates, test "
              << test_objects.size() << " objects";
    if (!seen.empty()) std::cout << " (" << seen.size() << " of them labelled in the model: not held out)";
    std::cout << "\n";
    perception::EvaluationReport report = perception::EvaluateStore(*store, *test, with_descriptions_);
    std::cout << report.Table(all_) << report.SummaryLine() << "\n";
    return 0;
  }

  static int Fail(const Status& s) {
    std::cerr << "eval-perception: " << s.message() << "\n";
    return 1;
  }

  WorldFlags world_;
  std::string train_path_, test_path_, model_dir_, score_path_, contexts_, method_ = "ours", cv_folds_;
  std::string vote_target_;
  int cv_repeats_ = 10, seed_ = 2019, cv_test_objects_ = 0, min_train_ = 3, threads_ = 2;
  bool all_ = false, nested_ = false, with_descriptions_ = false;
};

GDA_DEFINE_COMMAND_FACTORY(EvalPerceptionCommand)

}  // namespace gda::cli
