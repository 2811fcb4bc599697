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

namespace {

// Mid-ranks of `v` scaled to [0, 1] (ties share their mean rank).
Eigen::VectorXd Ranks(const Eigen::VectorXd& v) {
  const Eigen::Index n = v.size();
  std::vector<Eigen::Index> order(n);
  for (Eigen::Index i = 0; i < n; ++i) order[i] = i;
  std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return v(a) < v(b); });
  Eigen::VectorXd r(n);
  for (Eigen::Index i = 0; i < n;) {
    Eigen::Index j = i;
    while (j + 1 < n && v(order[j + 1]) == v(order[i])) ++j;
    for (Eigen::Index k = i; k <= j; ++k) r(order[k]) = 0.5 * (i + j);
    i = j + 1;
  }
  return n > 1 ? Eigen::VectorXd(r / static_cast<double>(n - 1)) : Eigen::VectorXd::Constant(n, 0.5);
}

double Logistic(double x) { return 1.0 / (1.0 + std::exp(-x)); }

}  // namespace

TrainingSet ConceptModel::MakeTrainingSet(const ContextCache& cache, const std::map<int, LabelVotes>& labels,
                                          VoteTarget mode, double vote_pseudocount) {
  TrainingSet set;
  if (mode == VoteTarget::kSoftOrRelative) {
    bool positive = false, negative = false;
    for (const auto& [oidx, votes] : labels)
      if (cache.Index(oidx) >= 0) positive |= votes.Majority() > 0, negative |= votes.Majority() < 0;
    mode = positive && negative ? VoteTarget::kSoft : VoteTarget::kRelative;
  }
  const bool relative = mode == VoteTarget::kRelative || mode == VoteTarget::kRelativeSoft;
  double pos = 0, all = 0;
  for (const auto& [oidx, votes] : labels)
    if (cache.Index(oidx) >= 0) pos += votes.positive, all += votes.total();
  const double base = all > 0 ? pos / all : 0.5;
  double max_dev = 0;
  for (const auto& [oidx, votes] : labels) {
    int dense = cache.Index(oidx);
    if (dense < 0 || votes.total() == 0) continue;
    if (relative) {
      const double dev = (votes.positive + 2.0 * base) / (votes.total() + 2.0) - base;
      if (dev == 0) continue;  // no evidence either way
      set.objects.push_back(dense);
      set.y.push_back(dev > 0 ? 1 : -1);
      set.target.push_back(mode == VoteTarget::kRelativeSoft ? dev : (dev > 0 ? 1.0 : -1.0));
      set.weight.push_back(1.0);
      max_dev = std::max(max_dev, std::abs(dev));
      continue;
    }
    if (votes.Majority() == 0) continue;  // a tie: no class to learn
    const double margin = static_cast<double>(votes.positive - votes.negative) / votes.total();
    set.objects.push_back(dense);
    set.y.push_back(votes.Majority());
    set.target.push_back(mode == VoteTarget::kSoft ? margin : votes.Majority());
    const double n = votes.total();
    set.weight.push_back(mode == VoteTarget::kMargin ? std::abs(margin)
                         : mode == VoteTarget::kSoft ? n / (n + vote_pseudocount)
                                                     : 1.0);
  }
  if (mode == VoteTarget::kRelativeSoft && max_dev > 0)
    for (double& t : set.target) t /= max_dev;
  return set;
}

void ConceptModel::Train(const ContextCache& cache, const ConceptModelOptions& options) {
  trained_ = false;
  context_names_.clear();
  context_weights_.clear();
  classifier_confidence_.clear();
  const TrainingSet set = MakeTrainingSet(cache, labels_, options.vote_target, options.vote_pseudocount);
  const int pos = set.positives();
  if (pos == 0 || pos == set.size()) return;

  std::vector<bool> truth(set.size());
  for (int i = 0; i < set.size(); ++i) truth[i] = set.y[i] > 0;
  const int n_ctx = cache.num_contexts();
  const bool uniform = options.weighting == ContextWeighting::kUniform ||
                       (options.weighting == ContextWeighting::kPairBoost && options.boost_gain == 0);
  FitNeeds needs;
  needs.pair_auc = !uniform && options.weighting == ContextWeighting::kPairBoost &&
                   options.classifier == Classifier::kKernelRidge;
  needs.loo = !uniform && !needs.pair_auc;
  std::vector<Eigen::VectorXd> scores(n_ctx);
  std::vector<double> weights(n_ctx, 0.0);
  for (int c = 0; c < n_ctx; ++c) {
    const ContextFeatures& ctx = cache.contexts()[c];
    const bool want_scores = options.combination != Combination::kSumKernels || needs.loo || needs.pair_auc;
    ContextFit fit;
    if (want_scores)
      fit = options.classifier == Classifier::kLinearSvm    ? FitLinearSvm(ctx, set, options, needs)
            : options.classifier == Classifier::kTrialRidge ? FitTrialRidge(ctx, set, options, needs)
                                                            : FitKernelRidge(ctx, set, options, needs);
    double agreement = 1.0;
    if (uniform) {
      agreement = 1.0;
    } else if (options.weighting == ContextWeighting::kKappa) {
      std::vector<bool> decisions(fit.loo_scores.size());
      for (size_t i = 0; i < decisions.size(); ++i) decisions[i] = fit.loo_scores[i] > 0;
      agreement = CohenKappa(decisions, truth);
    } else if (options.weighting == ContextWeighting::kCorrelation) {
      agreement = Correlation(fit.loo_scores, set.y);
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
  const int n = cache.num_objects();
  if (options.combination == Combination::kSumKernels && options.classifier == Classifier::kKernelRidge) {
    Eigen::MatrixXd k = Eigen::MatrixXd::Zero(n, n);
    for (int c = 0; c < n_ctx; ++c) k += weights[c] * cache.contexts()[c].KernelOf(options.kernel);
    ContextFit fit = FitKernelRidgeOn(k, set, options, FitNeeds{});
    for (int j = 0; j < n; ++j) classifier_confidence_[cache.oidx()[j]] = Logistic(options.score_scale * fit.scores(j));
    trained_ = true;
    return;
  }
  if (options.combination == Combination::kAverageRanks) {
    Eigen::VectorXd mean_rank = Eigen::VectorXd::Zero(n);
    for (int c = 0; c < n_ctx; ++c) mean_rank += weights[c] * Ranks(scores[c]);
    // Predict as many positives among all objects as the training objects have.
    std::vector<double> sorted(mean_rank.data(), mean_rank.data() + n);
    std::sort(sorted.begin(), sorted.end());
    const double rate = static_cast<double>(pos) / set.size();
    const int first = std::clamp(static_cast<int>(std::floor((1.0 - rate) * n)), 1, n - 1);
    const double cut = 0.5 * (sorted[first - 1] + sorted[first]);  // below the lowest predicted positive
    // Ranks span 1 where clamped scores span 2: twice the scale.
    for (int j = 0; j < n; ++j)
      classifier_confidence_[cache.oidx()[j]] = Logistic(2.0 * options.score_scale * (mean_rank(j) - cut));
    trained_ = true;
    return;
  }
  Eigen::VectorXd ensemble = Eigen::VectorXd::Zero(n);
  for (int c = 0; c < n_ctx; ++c) ensemble += weights[c] * scores[c].cwiseMax(-1.0).cwiseMin(1.0);
  double cut = 0;
  if (options.prior_threshold) {
    // Among the objects it was not trained on, predict as many positives as the
    // training objects' rate (a monotone shift: rankings and AUC unchanged).
    std::vector<bool> trained_on(n, false);
    for (int o : set.objects) trained_on[o] = true;
    std::vector<double> unseen;
    for (int j = 0; j < n; ++j)
      if (!trained_on[j]) unseen.push_back(ensemble(j));
    if (unseen.size() >= 2) {
      std::sort(unseen.begin(), unseen.end());
      const int m = static_cast<int>(unseen.size());
      const double rate = static_cast<double>(pos) / set.size();
      const int first = std::clamp(static_cast<int>(std::lround((1.0 - rate) * m)), 1, m - 1);
      cut = 0.5 * (unseen[first - 1] + unseen[first]);
    }
  }
  for (int j = 0; j < n; ++j) classifier_confidence_[cache.oidx()[j]] = Logistic(options.score_scale * (ensemble(j) - cut));
  trained_ = true;
}

namespace {

constexpr int kPriorGrid = 32;  // c in steps of 1/32: the described rate is interpolated between them

// The posterior mean of r, the share of workers who would say yes if asked
// whether the word fits the object, from a Beta(2c, 2(1-c)) prior (the
// classifier's or the labels' c, as strong as the labels' own Laplace prior)
// and d of n describers using the word, each with probability r q (a word
// that fits is not always said: q is how often it is said of the object it
// fits best).
double DescribedRate(double c, int d, int n, double q) {
  constexpr int kGrid = 64;
  c = std::clamp(c, 0.02, 0.98);
  const double a = 2 * c, b = 2 * (1 - c);
  double log_w[kGrid], top = -INFINITY;
  for (int i = 0; i < kGrid; ++i) {
    const double r = (i + 0.5) / kGrid;
    log_w[i] = (a - 1) * std::log(r) + (b - 1) * std::log1p(-r) + d * std::log(r * q) + (n - d) * std::log1p(-r * q);
    top = std::max(top, log_w[i]);
  }
  double num = 0, den = 0;
  for (int i = 0; i < kGrid; ++i) {
    const double w = std::exp(log_w[i] - top);
    num += w * (i + 0.5) / kGrid;
    den += w;
  }
  return num / den;
}

}  // namespace

void ConceptModel::SetDescriptions(std::map<int, int> described, const std::map<int, int>& describers) {
  described_ = std::move(described);
  described_rate_.reset();
  double q = 0;
  for (const auto& [oidx, d] : described_) {
    auto n = describers.find(oidx);
    if (n != describers.end() && n->second >= d) q = std::max(q, (d + 1.0) / (n->second + 2.0));
  }
  if (q <= 0) return;  // the word described nothing that has a count of describers
  auto rates = std::make_shared<std::map<int, std::vector<double>>>();
  for (const auto& [oidx, n] : describers) {
    auto it = described_.find(oidx);
    const int d = it == described_.end() ? 0 : it->second;
    if (d > n) continue;
    std::vector<double>& table = (*rates)[oidx];
    for (int j = 0; j <= kPriorGrid; ++j) table.push_back(DescribedRate(static_cast<double>(j) / kPriorGrid, d, n, q));
  }
  described_rate_ = std::move(rates);
}

double ConceptModel::Confidence(int oidx) const {
  auto it = labels_.find(oidx);
  const double c = it != labels_.end() && it->second.total() > 0
                       ? (1.0 + it->second.positive) / (it->second.total() + 2.0)
                       : ClassifierConfidence(oidx);
  if (described_rate_) {
    if (auto t = described_rate_->find(oidx); t != described_rate_->end()) {
      const double x = std::clamp(c, 0.0, 1.0) * kPriorGrid;
      const int j = std::min(static_cast<int>(x), kPriorGrid - 1);
      return t->second[j] + (x - j) * (t->second[j + 1] - t->second[j]);
    }
  }
  auto d = described_.find(oidx);  // no count of describers (older files): each halves the doubt
  return d == described_.end() ? c : 1.0 - (1.0 - c) * std::ldexp(1.0, -std::min(d->second, 30));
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
