// The per-context classifiers of a ConceptModel. Each fit trains on the
// labelled objects of one context and returns, in [-1, 1]-ish units, both the
// leave-one-object-out scores of the training objects (for the kappa weight)
// and the score of every object of the cache. Pure functions; thread-safe.
#ifndef GDA_AGENT_PERCEPTION_CONTEXT_CLASSIFIER_H_
#define GDA_AGENT_PERCEPTION_CONTEXT_CLASSIFIER_H_

#include <Eigen/Dense>
#include <vector>

#include "agent/perception/concept_model.h"
#include "agent/perception/context_cache.h"

namespace gda::perception {

struct ContextFit {
  std::vector<double> loo_scores;  // per training object, from a model trained without it
  Eigen::VectorXd scores;          // per dense object of the cache, from the model trained on all
  // Leave-pair-out AUC over the training objects: for every (positive, negative)
  // pair, a model trained without both ranks them; < 0 when not computed.
  double pair_auc = -1;
};

// `train` holds dense object indices, `y` their classes (+1 / -1), same length,
// both classes present.
// Kernel ridge (a least-squares SVM) on the object means with a constant added
// to the kernel for the bias; the LOO scores are exact and closed-form
// (y_i - alpha_i / [C^-1]_ii), so a fit costs one n x n inverse.
ContextFit FitKernelRidge(const ContextFeatures& ctx, const std::vector<int>& train, const std::vector<int>& y,
                          const ConceptModelOptions& options);
// The same on any object-by-object kernel (e.g. a weighted sum of contexts').
ContextFit FitKernelRidgeOn(const Eigen::MatrixXd& kernel, const std::vector<int>& train, const std::vector<int>& y,
                            const ConceptModelOptions& options);
// Linear kernel ridge on single trials (5 per object): within-object variation
// counts as noise, which shrinks the directions in which trials of one object differ.
ContextFit FitTrialRidge(const ContextFeatures& ctx, const std::vector<int>& train, const std::vector<int>& y,
                         const ConceptModelOptions& options);
// The paper's classifier: OpenCV's linear C-SVM with every trial a sample; an
// object's score is 2 * (fraction of its trials predicted positive) - 1; LOO by
// retraining once per held-out object.
ContextFit FitLinearSvm(const ContextFeatures& ctx, const std::vector<int>& train, const std::vector<int>& y,
                        const ConceptModelOptions& options);

}  // namespace gda::perception

#endif  // GDA_AGENT_PERCEPTION_CONTEXT_CLASSIFIER_H_
