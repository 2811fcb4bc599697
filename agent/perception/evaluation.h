// Scores concept models on objects they were not trained on: one train/test
// split (what `gda eval-perception --test-labels` prints), or cross-validation
// over objects (whole objects held out: k-fold, random splits of a fixed test
// size, leave-one-object-out), optionally nested (each outer fold picks its
// method among candidates by an inner cross-validation over its own training
// objects only). Training labels may differ from the labels scored (e.g. train
// on workers' conversation votes, score against the gold annotations). A
// predicate counts in a fold when the fold's training objects hold
// >= min_train_per_class majority positives and as many negatives and its test
// objects hold both classes. Pure functions; thread-safe.
#ifndef GDA_AGENT_PERCEPTION_EVALUATION_H_
#define GDA_AGENT_PERCEPTION_EVALUATION_H_

#include <cstdint>
#include <set>
#include <string>
#include <vector>

#include "agent/perception/concept_model.h"
#include "agent/perception/concept_store.h"
#include "agent/perception/context_cache.h"
#include "agent/perception/label_set.h"

namespace gda::perception {

// A way of building concept models: the classifier and the features it sees.
struct Method {
  ConceptModelOptions model;
  ContextCacheOptions cache;
  // Ours: the defaults of ConceptModelOptions and ContextCacheOptions (see README).
  static Method Ours() { return {}; }
  // The paper's: a linear SVM per context on every trial, Cohen's-kappa weights,
  // no class balancing, all 17 contexts; standardised features (as in the re-run).
  static Method Paper();
  // "ours" or "paper"; otherwise InvalidArgument.
  static Result<Method> Named(const std::string& name);
};

struct PredicateScore {
  std::string predicate;
  int train_pos = 0, train_neg = 0, test_pos = 0, test_neg = 0;
  bool counted = false;  // met the class-count rule (in at least one fold for CV)
  int folds = 0;         // folds it was scored in (1 for a split)
  double auc = 0, f1 = 0, kappa = 0;  // means over those folds
};

struct EvaluationReport {
  std::vector<PredicateScore> predicates;  // by name
  double mean_auc = 0, mean_f1 = 0, mean_kappa = 0;
  int counted = 0;
  // Cross-validation: each repeat's mean AUC over its counted predicates, and
  // their standard deviation (how much the estimate moves with the partition).
  std::vector<double> repeat_auc;
  double repeat_auc_sd = 0;
  // Nested: how many outer folds chose each candidate, and the mean over outer
  // folds of the chosen candidate's inner-CV AUC (what selection saw).
  std::vector<int> chosen;
  double inner_auc = 0;
  double optimism() const { return inner_auc - mean_auc; }
  // "mean_auc=0.712 mean_f1=0.541 mean_kappa=0.301 predicates=43"
  std::string SummaryLine() const;
  // One line per predicate: name, class counts, F1, kappa, AUC (counted ones; all with `all`).
  std::string Table(bool all = false) const;
};

// Trains every predicate of `train` on its objects and scores the objects of
// `test` (rule: >= min_train_per_class of each class in training).
EvaluationReport EvaluateSplit(const ContextCache& cache, const LabelSet& train, const LabelSet& test,
                               const ConceptModelOptions& options, int min_train_per_class = 3);

// Scores a store's own models, as they are (no retraining), on the objects of
// `test`: every predicate with a trained model and both classes in `test`
// counts. Train counts in the report are the model's majority classes.
// `with_descriptions`: score what the agent grounds with (Confidence(): the
// classifier moved by the workers' descriptions of the object) on the test
// objects the model holds no votes for, and count models trained on
// descriptions alone; otherwise the classifier alone.
EvaluationReport EvaluateStore(const ConceptStore& store, const LabelSet& test, bool with_descriptions = false);

struct CrossValidationOptions {
  int folds = 3;         // k of k-fold over objects; 0 = leave-one-object-out, pooled
  int repeats = 10;      // random partitions (ignored for LOO)
  uint64_t seed = 2019;  // partitions are a deterministic function of the seed
  // > 0: each repeat is one random split that holds out this many objects
  // (train on the rest; the real test trains on 24 and scores 8); folds unused.
  int test_objects = 0;
  // Non-empty: leave one group out (one repeat, a fold per group; folds,
  // test_objects and repeats unused). The study's own groups (objects.csv's
  // train1 / train2 / train3) are how its 8 test objects were held out: a
  // group is one draw of the real test, random folds are not.
  std::vector<std::set<int>> groups;
  int min_train_per_class = 3;
  // Nested selection: when non-empty, each outer fold trains with the candidate
  // whose mean AUC is highest by an inner `inner_folds`-fold x `inner_repeats`
  // CV over that fold's training objects alone (first on ties); the `options`
  // argument is then unused.
  std::vector<ConceptModelOptions> candidates;
  int inner_folds = 3;
  int inner_repeats = 2;
  int threads = 1;  // outer folds run in parallel on this many threads (results do not depend on it)
};

// k-fold / random splits: each repeat partitions the objects of `test_labels`;
// every (predicate, fold) that meets the rule is trained on `train_labels` of the
// fold's training objects and scored on `test_labels` of its test objects; a
// predicate's figure is the mean over its scored folds, the report's the mean
// over predicates. LOO (folds = 0): each object is scored by models trained on
// all the others, and a predicate's AUC/F1/kappa are computed once over the
// pooled held-out confidences of all objects.
EvaluationReport CrossValidate(const ContextCache& cache, const LabelSet& train_labels, const LabelSet& test_labels,
                               const ConceptModelOptions& options, const CrossValidationOptions& cv);
// Training and scored labels the same (gold annotations).
EvaluationReport CrossValidate(const ContextCache& cache, const LabelSet& labels, const ConceptModelOptions& options,
                               const CrossValidationOptions& cv);

// A candidate of the nested selection and a short name for reports.
struct Candidate {
  std::string name;
  ConceptModelOptions options;
};
// What `gda eval-perception --nested` selects among: context weighting
// (uniform or leave-pair-out boost), combination (clamped scores or ranks), one
// ridge or an ensemble over ridges, and how votes become targets.
std::vector<Candidate> SelectionCandidates(const ConceptModelOptions& base);
// The candidate with the best mean AUC by `cv` over the objects of
// `test_labels`; index into `candidates`; its AUC in *auc when non-null.
int SelectByCrossValidation(const ContextCache& cache, const LabelSet& train_labels, const LabelSet& test_labels,
                            const std::vector<ConceptModelOptions>& candidates, const CrossValidationOptions& cv,
                            double* auc = nullptr);
int SelectByCrossValidation(const ContextCache& cache, const LabelSet& labels,
                            const std::vector<ConceptModelOptions>& candidates, const CrossValidationOptions& cv);

}  // namespace gda::perception

#endif  // GDA_AGENT_PERCEPTION_EVALUATION_H_
