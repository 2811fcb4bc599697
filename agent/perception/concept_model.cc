#include "agent/perception/concept_model.h"

#include <algorithm>
#include <cmath>

#include "agent/perception/context_classifier.h"
#include "agent/perception/metrics.h"

namespace gda::perception {
namespace {

double Correlation(const std::vector<double>& a, const std::vector<int>& b) {
  const double n = static_cast<double>(a.size());
  double ma = 0, mb = 0;
  for (size_t i = 0; i < a.size(); ++i) ma += a[i] / n, mb += b[i] / n;
  double sab = 0, saa = 0, sbb = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    sab += (a[i] - ma) * (b[i] - mb);
    saa += (a[i] - ma) * (a[i] - ma);
    sbb += (b[i] - mb) * (b[i] - mb);
  }
  return saa <= 0 || sbb <= 0 ? 0.0 : sab / std::sqrt(saa * sbb);
}

}  // namespace

void ConceptModel::AddLabel(int oidx, bool applies) {
  LabelVotes& v = labels_[oidx];
  (applies ? v.positive : v.negative) += 1;
}

void ConceptModel::SetVotes(int oidx, LabelVotes votes) {
  if (votes.total() == 0) labels_.erase(oidx);
  else labels_[oidx] = votes;
}

void ConceptModel::Train(const ContextCache& cache, const ConceptModelOptions& options) {
  trained_ = false;
  context_names_.clear();
  context_weights_.clear();
  classifier_confidence_.clear();
  std::vector<int> train, y;
  int pos = 0;
  for (const auto& [oidx, votes] : labels_) {
    int dense = cache.Index(oidx);
    if (dense < 0 || votes.Majority() == 0) continue;  // unknown object or a tie: no class to learn
    train.push_back(dense);
    y.push_back(votes.Majority());
    pos += votes.Majority() > 0;
  }
  if (pos == 0 || pos == static_cast<int>(train.size())) return;

  std::vector<bool> truth(y.size());
  for (size_t i = 0; i < y.size(); ++i) truth[i] = y[i] > 0;
  const int n_ctx = cache.num_contexts();
  std::vector<Eigen::VectorXd> scores(n_ctx);
  std::vector<double> weights(n_ctx, 0.0);
  for (int c = 0; c < n_ctx; ++c) {
    const ContextFeatures& ctx = cache.contexts()[c];
    ContextFit fit = options.classifier == Classifier::kLinearSvm    ? FitLinearSvm(ctx, train, y, options)
                     : options.classifier == Classifier::kTrialRidge ? FitTrialRidge(ctx, train, y, options)
                                                                     : FitKernelRidge(ctx, train, y, options);
    double agreement = 0;
    if (options.weighting == ContextWeighting::kKappa) {
      std::vector<bool> decisions(fit.loo_scores.size());
      for (size_t i = 0; i < decisions.size(); ++i) decisions[i] = fit.loo_scores[i] > 0;
      agreement = CohenKappa(decisions, truth);
    } else if (options.weighting == ContextWeighting::kUniform) {
      agreement = 1.0;
    } else if (options.weighting == ContextWeighting::kCorrelation) {
      agreement = Correlation(fit.loo_scores, y);
    } else if (options.weighting == ContextWeighting::kPairBoost) {
      double a = fit.pair_auc >= 0 ? fit.pair_auc : RocAuc(fit.loo_scores, truth);
      agreement = 1.0 / n_ctx + options.boost_gain * std::max(0.0, a - options.boost_threshold);
    } else {
      agreement = 2.0 * RocAuc(fit.loo_scores, truth) - 1.0;
    }
    weights[c] = std::pow(std::max(0.0, agreement), options.weight_power);
    scores[c] = std::move(fit.scores);
    context_names_.push_back(ctx.name);
  }
  double total = 0;
  for (double w : weights) total += w;
  // No context agrees with the labels better than chance: trust them all equally
  // rather than answer 0.5 for every object.
  for (double& w : weights) w = total > 0 ? w / total : 1.0 / n_ctx;
  context_weights_ = weights;
  if (options.combination == Combination::kSumKernels && options.classifier == Classifier::kKernelRidge) {
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(cache.num_objects(), cache.num_objects());
    for (int c = 0; c < n_ctx; ++c) k += weights[c] * cache.contexts()[c].KernelOf(options.kernel);
    ContextFit fit = FitKernelRidgeOn(k, train, y, options);
    for (int j = 0; j < cache.num_objects(); ++j)
      classifier_confidence_[cache.oidx()[j]] = 1.0 / (1.0 + std::exp(-options.score_scale * fit.scores(j)));
    trained_ = true;
    return;
  }
  for (int j = 0; j < cache.num_objects(); ++j) {
    double s = 0;
    for (int c = 0; c < n_ctx; ++c) s += weights[c] * std::clamp(scores[c](j), -1.0, 1.0);
    classifier_confidence_[cache.oidx()[j]] = 1.0 / (1.0 + std::exp(-options.score_scale * s));
  }
  trained_ = true;
}

double ConceptModel::Confidence(int oidx) const {
  auto it = labels_.find(oidx);
  if (it != labels_.end() && it->second.total() > 0)
    return (1.0 + it->second.positive) / (it->second.total() + 2.0);
  return ClassifierConfidence(oidx);
}

double ConceptModel::ClassifierConfidence(int oidx) const {
  if (!trained_) return 0.5;
  auto it = classifier_confidence_.find(oidx);
  return it == classifier_confidence_.end() ? 0.5 : it->second;
}

void ConceptModel::Restore(bool trained, std::vector<std::string> context_names, std::vector<double> weights,
                           std::map<int, double> classifier_confidence) {
  trained_ = trained;
  context_names_ = std::move(context_names);
  context_weights_ = std::move(weights);
  classifier_confidence_ = std::move(classifier_confidence);
}

}  // namespace gda::perception
