// Scores concept models on objects they were not trained on: one train/test
// split (what `gda eval-perception` prints) or leave-objects-out
// cross-validation over one label set. A predicate counts when its training
// objects hold >= 3 majority positives and >= 3 majority negatives and its test
// objects hold both classes. Pure functions; thread-safe.
#ifndef GDA_AGENT_PERCEPTION_EVALUATION_H_
#define GDA_AGENT_PERCEPTION_EVALUATION_H_

#include <cstdint>
#include <string>
#include <vector>

#include "agent/perception/concept_model.h"
#include "agent/perception/context_cache.h"
#include "agent/perception/label_set.h"

namespace gda::perception {

// A way of building concept models: the classifier and the features it sees.
struct Method {
  ConceptModelOptions model;
  ContextCacheOptions cache;
  // Ours: kernel ridge on standardised, square-rooted features, modalities pooled.
  static Method Ours() { return {}; }
  // The paper's: a linear SVM per context on every trial, Cohen's-kappa weights,
  // no class balancing, all 17 contexts; standardised features (as in the re-run).
  static Method Paper();
  // "ours" or "paper"; nullopt-like failure as an InvalidArgument.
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
  std::vector<int> chosen;  // nested CV: how many outer folds chose each candidate
  // "mean_auc=0.712 mean_f1=0.541 mean_kappa=0.301 predicates=43"
  std::string SummaryLine() const;
  // One line per predicate: name, class counts, F1, kappa, AUC (counted ones; all with `all`).
  std::string Table(bool all = false) const;
};

// Trains every predicate of `train` on its objects and scores the objects of `test`.
EvaluationReport EvaluateSplit(const ContextCache& cache, const LabelSet& train, const LabelSet& test,
                               const ConceptModelOptions& options);

struct CrossValidationOptions {
  int folds = 3;         // k of k-fold over objects; 0 = leave-one-object-out, pooled
  int repeats = 10;      // random partitions for k-fold (ignored for LOO)
  uint64_t seed = 2019;  // partitions are a deterministic function of the seed
  // Nested selection (k-fold only): when non-empty, each outer fold trains with
  // the candidate whose mean AUC is highest by an inner `inner_folds`-fold x
  // `inner_repeats` CV over that fold's training objects alone (first on ties);
  // the `options` argument is then unused.
  std::vector<ConceptModelOptions> candidates;
  int inner_folds = 3;
  int inner_repeats = 2;
};

// The candidates `gda eval-perception --nested` selects among: kPairBoost with
// gain 0 (uniform weights), 2, 5 and 20, thresholds 0.8 and 0.9.
std::vector<ConceptModelOptions> PairBoostCandidates(const ConceptModelOptions& base);
// The candidate with the best mean AUC by `cv` (k-fold) over `labels`; index into `candidates`.
int SelectByCrossValidation(const ContextCache& cache, const LabelSet& labels,
                            const std::vector<ConceptModelOptions>& candidates, const CrossValidationOptions& cv);

// k-fold: each repeat shuffles the labelled objects and splits them into k folds;
// every (predicate, fold) that meets the rule is scored on the fold's objects;
// a predicate's figure is the mean over its scored folds, the report's the mean
// over predicates. LOO (folds = 0): each object is scored by models trained on
// all the others, and a predicate's AUC/F1/kappa are computed once over the
// pooled held-out confidences of all objects; it counts when all its labelled
// objects hold >= 3 of each class.
EvaluationReport CrossValidate(const ContextCache& cache, const LabelSet& labels, const ConceptModelOptions& options,
                               const CrossValidationOptions& cv);

}  // namespace gda::perception

#endif  // GDA_AGENT_PERCEPTION_EVALUATION_H_
