// A ConceptModel is what the agent knows of one perceptual predicate ("yellow",
// "rattles"): the labels people gave for objects, and an ensemble over the
// behavior-modality contexts, one classifier per context, each weighted by how
// well it ranks held-out labelled objects (by default uniform plus a boost for a
// high leave-pair-out AUC; the paper's kappa weight as an option). It owns its
// state; it reads a ContextCache only while training. Not thread-safe to mutate;
// const methods may be called concurrently.
#ifndef GDA_AGENT_PERCEPTION_CONCEPT_MODEL_H_
#define GDA_AGENT_PERCEPTION_CONCEPT_MODEL_H_

#include <map>
#include <memory>
#include <string>
#include <vector>

#include "agent/perception/context_cache.h"

namespace gda::perception {

enum class Classifier {
  kKernelRidge,  // class-balanced kernel ridge per context, closed-form LOO (default)
  kTrialRidge,   // linear kernel ridge with every trial a sample; an object's score is its trials' mean
  kLinearSvm,    // the paper's method: cv::ml::SVM, linear, C = 1, every trial a sample
};

enum class ContextWeighting {
  kKappa,  // Cohen's kappa of the LOO decisions, clipped at 0 (the paper)
  kAuc,    // 2 * LOO ROC-AUC - 1, clipped at 0 (uses the ranking, not just the sign)
  kUniform,  // every context the same weight
  kCorrelation,  // Pearson correlation of the LOO scores with the classes, clipped at 0
  // Uniform, plus boost_gain * max(0, A_c - boost_threshold) for a context whose
  // leave-pair-out AUC A_c (kernel ridge only; LOO AUC otherwise) is high. LOO
  // scores of kernel ridge are biased against the held-out object's class, so
  // an uninformative context scores LOO AUC well below 0.5; leave-pair-out
  // (Airola et al. 2011) is nearly unbiased for AUC.
  kPairBoost,
};

enum class Combination {
  kAverageScores,  // confidence from the weighted mean of the contexts' scores, each clamped to [-1, 1] (the paper)
  kSumKernels,     // one kernel ridge on the weighted sum of the contexts' kernels
  // The weighted mean of each context's ranking of all objects of the cache
  // (rank / (N - 1), in [0, 1]); scale-free, so no context dominates by the size
  // of its scores. The decision threshold is the quantile of the mean rank
  // that predicts the training objects' rate of positives.
  kAverageRanks,
};

// How the votes for one object become a training target.
enum class VoteTarget {
  kMajority,  // the majority class, weight 1; ties left out (the paper; gold labels are one vote each)
  kMargin,    // the majority class, weight |pos - neg| / (pos + neg); ties left out
  kSoft,      // target (pos - neg) / (pos + neg) in [-1, 1], weight 1; ties left out
  // Relative to the predicate's base rate b (all its positive votes / all its
  // votes): an object is positive when its smoothed rate of positive votes
  // (pos + 2b) / (n + 2) exceeds b. Workers answer "which of these are X?" with
  // a few objects or "none", so even objects that are X collect more no's than
  // yes's; their rate is still above the base rate. One vote each: the majority.
  kRelative,
  // kRelative's class, target (rate - b) / max over objects |rate - b|.
  kRelativeSoft,
  // kSoft where the majorities hold both classes; otherwise kRelative. Most
  // words asked about in dialog ("white", "pringles") never win a majority on
  // any object, so kSoft leaves them untrained (confidence 0.5 everywhere) and
  // grounding cannot use them at all.
  kSoftOrRelative,
};

struct ConceptModelOptions {
  Combination combination = Combination::kAverageScores;
  Classifier classifier = Classifier::kKernelRidge;
  // Linear, chosen by leaving out one of the study's object groups (how its
  // test objects were held out): better than mixed and RBF in each of the
  // three groups (0.738 / 0.721 / 0.689), though random folds, whose training
  // objects share a group with the test ones, favour the RBF part (0.738 / 0.744).
  Kernel kernel = Kernel::kLinear;
  ContextWeighting weighting = ContextWeighting::kPairBoost;
  double weight_power = 1.0;  // weights are raised to this power before normalising
  double ridge = 1.0;         // kernel ridge penalty, in units of the (unit-diagonal) kernel
  bool class_balanced = true; // weigh each class as if both had the same number of objects
  double score_scale = 3.0;   // confidence = logistic(score_scale * ensemble score in [-1, 1])
  double boost_gain = 2.0;       // kPairBoost: extra weight per unit of pair AUC above the threshold (0 = uniform)
  double boost_threshold = 0.8;  // kPairBoost: pair AUC in [0.5, 1] a context must exceed to be boosted
  // Non-empty: each context's score is the mean of kernel ridge fits at these
  // ridge values (an ensemble instead of one tuned ridge); `ridge` is unused.
  std::vector<double> ridges;
  VoteTarget vote_target = VoteTarget::kSoft;
  // kAverageScores: move the decision threshold (confidence 0.5) so that, among
  // the objects the model was not trained on, the fraction decided positive is
  // the training objects' rate of positives; a monotone shift per predicate, so
  // rankings and AUC are unchanged; F1 and kappa change.
  bool prior_threshold = true;
  // VoteTarget::kSoft: an object's weight is n / (n + vote_pseudocount) for
  // its n votes, the inverse of its target's variance (the sampling noise of a
  // margin from n answers, c / n, on top of what the features cannot explain,
  // s: weight 1 / (s + c / n) ~ n / (n + c / s)), so an object one worker
  // answered about counts less than one twenty did. 2 as in the labels'
  // (1 + pos) / (n + 2): not tuned. One vote each (the gold annotations):
  // uniform, the same models. 0: every object weight 1 (files before it).
  double vote_pseudocount = 2.0;
};

// Votes for one object: how many times people said the word applies / does not.
struct LabelVotes {
  int positive = 0;
  int negative = 0;
  int total() const { return positive + negative; }
  // The object's class for training: +1, -1, or 0 on a tie.
  int Majority() const { return positive > negative ? 1 : (negative > positive ? -1 : 0); }
};

struct TrainingSet;  // context_classifier.h

class ConceptModel {
 public:
  ConceptModel() = default;

  // Records one vote; takes effect in Confidence() at once, in the classifier
  // after the next Train().
  void AddLabel(int oidx, bool applies);
  void SetVotes(int oidx, LabelVotes votes);
  const std::map<int, LabelVotes>& labels() const { return labels_; }
  // Descriptions: how many workers named this object with the word in a task
  // they then saw done ("bring the blue pringles can" and oidx_13 delivered),
  // and how many described the object at all (`describers`, the store's, the
  // same for every word; empty in files before version 5). About objects never
  // shown in a concept question; they move Confidence() but never train the
  // classifiers, so the ensemble still meets those objects unseen.
  void SetDescriptions(std::map<int, int> described, const std::map<int, int>& describers);
  const std::map<int, int>& descriptions() const { return described_; }

  // Retrains from the labels on the objects of `cache`. The model stays
  // untrained (confidence 0.5) unless some object is a majority positive and
  // some other a majority negative. Deterministic.
  void Train(const ContextCache& cache, const ConceptModelOptions& options);

  bool trained() const { return trained_; }
  // Confidence in [0, 1] that the word applies to `oidx`: Laplace-smoothed
  // votes (1 + pos) / (n + 2) when the object has labels, else the ensemble's
  // confidence, else 0.5 (untrained or unknown object). For an object that
  // workers described, once the word has described something: the share r of
  // workers who would say yes if asked (what the labels estimate), from a
  // Beta(2c, 2(1-c)) prior and d of the object's n describers using the word,
  // each with probability r q, where q = max over objects of (d + 1) / (n + 2)
  // (a fitting word is not always said). "bottle" said of oidx_6 by 11
  // workers, of oidx_22 by 2 and never of the much-described coke can: 6 far
  // above 22, the can last (when each description halved the doubt, 6 and 22
  // were near-equal). Without a count of describers (older files) each
  // description halves the doubt: 1 - (1 - c) / 2^d.
  double Confidence(int oidx) const;
  // The ensemble's confidence alone, ignoring direct labels (what evaluation on
  // unseen objects scores); 0.5 when untrained.
  double ClassifierConfidence(int oidx) const;
  // The decision: the word applies when Confidence(oidx) > 0.5.
  bool Decision(int oidx) const { return Confidence(oidx) > 0.5; }

  // Normalised per-context weights after training (sum 1), in cache order.
  const std::vector<double>& context_weights() const { return context_weights_; }
  const std::vector<std::string>& context_names() const { return context_names_; }

  // The classifiers' view of `labels` on `cache`'s objects under `mode`.
  static TrainingSet MakeTrainingSet(const ContextCache& cache, const std::map<int, LabelVotes>& labels,
                                     VoteTarget mode, double vote_pseudocount = 0);

  // State for saving and loading (ConceptStore's file format).
  const std::map<int, double>& classifier_confidence() const { return classifier_confidence_; }
  void Restore(bool trained, std::vector<std::string> context_names, std::vector<double> weights,
               std::map<int, double> classifier_confidence);

 private:
  std::map<int, LabelVotes> labels_;
  std::map<int, int> described_;  // oidx -> workers who described it so
  // oidx -> the described rate for c = 0, 1/32, ..., 1; null when there is none.
  // Shared by copies: every dialog copies the store, and the tables never change.
  std::shared_ptr<const std::map<int, std::vector<double>>> described_rate_;
  bool trained_ = false;
  std::vector<std::string> context_names_;
  std::vector<double> context_weights_;
  std::map<int, double> classifier_confidence_;  // oidx -> ensemble confidence
};

}  // namespace gda::perception

#endif  // GDA_AGENT_PERCEPTION_CONCEPT_MODEL_H_
