// The per-context classifiers of a ConceptModel. Each fit trains on the
// labelled objects of one context and returns the score of every object of the
// cache (in [-1, 1]-ish units) and, when asked for, the leave-one-object-out
// scores of the training objects and the leave-pair-out AUC (for context
// weights). Pure functions; thread-safe.
#ifndef GDA_AGENT_PERCEPTION_CONTEXT_CLASSIFIER_H_
#define GDA_AGENT_PERCEPTION_CONTEXT_CLASSIFIER_H_

#include <Eigen/Dense>
#include <vector>

#include "agent/perception/concept_model.h"
#include "agent/perception/context_cache.h"

namespace gda::perception {

// The labelled objects of one predicate as a classifier sees them; all vectors
// have one entry per object, both classes present.
struct TrainingSet {
  std::vector<int> objects;    // dense indices into the cache
  std::vector<int> y;          // class, +1 / -1 (ties are left out before this)
  std::vector<double> target;  // regression target in [-1, 1]: y, or the vote margin (VoteTarget::kSoft)
  std::vector<double> weight;  // > 0, before class balancing: 1, or |margin| (VoteTarget::kMargin)

  // Every object target y and weight 1.
  static TrainingSet Hard(std::vector<int> objects, std::vector<int> y);
  int size() const { return static_cast<int>(objects.size()); }
  int positives() const;
  // The same without the entries at `skip` (indices into this set, ascending).
  TrainingSet Without(std::initializer_list<int> skip) const;
};

struct ContextFit {
  std::vector<double> loo_scores;  // per training object, from a model trained without it; empty unless asked
  Eigen::VectorXd scores;          // per dense object of the cache, from the model trained on all
  // Leave-pair-out AUC over the training objects: for every (positive, negative)
  // pair, a model trained without both ranks them; < 0 when not computed.
  double pair_auc = -1;
};

// What a fit computes besides the scores (each costs refits).
struct FitNeeds {
  bool loo = false;
  bool pair_auc = false;
};

// Kernel ridge (a least-squares SVM) on the object means with a constant added
// to the kernel for the bias, weighted least squares on `set.target`; with
// options.ridges non-empty, the scores are the mean over those ridge values.
ContextFit FitKernelRidge(const ContextFeatures& ctx, const TrainingSet& set, const ConceptModelOptions& options,
                          FitNeeds needs);
// The same on any object-by-object kernel (e.g. a weighted sum of contexts').
ContextFit FitKernelRidgeOn(const Eigen::MatrixXd& kernel, const TrainingSet& set, const ConceptModelOptions& options,
                            FitNeeds needs);
// Linear kernel ridge on single trials (5 per object): within-object variation
// counts as noise, which shrinks the directions in which trials of one object
// differ. No pair AUC (LOO only).
ContextFit FitTrialRidge(const ContextFeatures& ctx, const TrainingSet& set, const ConceptModelOptions& options,
                         FitNeeds needs);
// The paper's classifier: OpenCV's linear C-SVM with every trial a sample; an
// object's score is 2 * (fraction of its trials predicted positive) - 1; LOO by
// retraining once per held-out object. Uses the classes only.
ContextFit FitLinearSvm(const ContextFeatures& ctx, const TrainingSet& set, const ConceptModelOptions& options,
                        FitNeeds needs);

}  // namespace gda::perception

#endif  // GDA_AGENT_PERCEPTION_CONTEXT_CLASSIFIER_H_
