#include "agent/perception/context_classifier.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

namespace gda::perception {

TrainingSet TrainingSet::Hard(std::vector<int> objects, std::vector<int> y) {
  TrainingSet s;
  s.objects = std::move(objects);
  s.target.assign(y.begin(), y.end());
  s.weight.assign(y.size(), 1.0);
  s.y = std::move(y);
  return s;
}

int TrainingSet::positives() const { return static_cast<int>(std::count(y.begin(), y.end(), 1)); }

TrainingSet TrainingSet::Without(std::initializer_list<int> skip) const {
  TrainingSet s;
  const size_t n = objects.size() - skip.size();
  s.objects.reserve(n), s.y.reserve(n), s.target.reserve(n), s.weight.reserve(n);
  auto next = skip.begin();
  for (int i = 0; i < size(); ++i) {
    if (next != skip.end() && *next == i) {
      ++next;
      continue;
    }
    s.objects.push_back(objects[i]);
    s.y.push_back(y[i]);
    s.target.push_back(target[i]);
    s.weight.push_back(weight[i]);
  }
  return s;
}

namespace {

// Per-sample weights: `set.weight`, rescaled so that both classes have the same
// total when `balanced` (mean weight 1 either way).
std::vector<double> SampleWeights(const TrainingSet& set, bool balanced) {
  double pos = 0, neg = 0;
  for (int i = 0; i < set.size(); ++i) (set.y[i] > 0 ? pos : neg) += set.weight[i];
  std::vector<double> w(set.weight);
  const double total = pos + neg;
  if (!balanced || pos <= 0 || neg <= 0) {
    for (double& v : w) v *= set.size() / total;
    return w;
  }
  for (int i = 0; i < set.size(); ++i) w[i] *= set.size() / (2.0 * (set.y[i] > 0 ? pos : neg));
  return w;
}

// Scores of every object of `k` from class-balanced weighted kernel ridge on
// `set` at one ridge value; the constant 1 added to the kernel is the bias.
Eigen::VectorXd KernelRidgeScores(const Eigen::MatrixXd& k, const TrainingSet& set, double ridge, bool balanced) {
  const int n = set.size();
  std::vector<double> w = SampleWeights(set, balanced);
  Eigen::MatrixXd c(n, n);
  Eigen::VectorXd target(n);
  for (int i = 0; i < n; ++i) {
    target(i) = set.target[i];
    for (int j = 0; j < n; ++j) c(i, j) = k(set.objects[i], set.objects[j]) + 1.0;
    c(i, i) += ridge / w[i];
  }
  Eigen::VectorXd alpha = c.llt().solve(target);
  Eigen::VectorXd scores = Eigen::VectorXd::Constant(k.rows(), alpha.sum());
  for (int i = 0; i < n; ++i) scores += alpha(i) * k.col(set.objects[i]);
  return scores;
}

// The mean over options.ridges (or options.ridge alone).
Eigen::VectorXd EnsembleScores(const Eigen::MatrixXd& k, const TrainingSet& set, const ConceptModelOptions& options) {
  if (options.ridges.empty()) return KernelRidgeScores(k, set, options.ridge, options.class_balanced);
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(k.rows());
  for (double r : options.ridges) sum += KernelRidgeScores(k, set, r, options.class_balanced);
  return sum / static_cast<double>(options.ridges.size());
}

bool BothClasses(const TrainingSet& s) {
  int pos = s.positives();
  return pos > 0 && pos < s.size();
}

// Leave-one-object-out scores and leave-pair-out AUC of any fit
// `scores_of(subset)` -> scores of every object. Every fold is refitted (not the
// closed-form hat-matrix shortcut: that keeps the class weights of the full set,
// so leaving a positive out tilts the bias against it and an uninformative
// context scores an AUC far below 0.5; re-balancing every fold removes that).
template <typename ScoresOf>
void Resample(const TrainingSet& set, FitNeeds needs, ScoresOf scores_of, ContextFit* fit) {
  const int n = set.size();
  if (needs.loo) {
    fit->loo_scores.resize(n);
    for (int held = 0; held < n; ++held) {
      TrainingSet rest = set.Without({held});
      fit->loo_scores[held] = BothClasses(rest) ? scores_of(rest)(set.objects[held]) : (rest.y[0] > 0 ? 1.0 : -1.0);
    }
  }
  if (needs.pair_auc) {
    // n+ * n- refits of an (n-2)-object fit: ~150 x 22^3 flops with 24 objects.
    double wins = 0;
    int pairs = 0;
    for (int p = 0; p < n; ++p) {
      if (set.y[p] <= 0) continue;
      for (int q = 0; q < n; ++q) {
        if (set.y[q] > 0) continue;
        TrainingSet rest = set.Without({std::min(p, q), std::max(p, q)});
        if (!BothClasses(rest)) continue;
        Eigen::VectorXd s = scores_of(rest);
        double fp = s(set.objects[p]), fq = s(set.objects[q]);
        wins += fp > fq ? 1.0 : (fp == fq ? 0.5 : 0.0);
        ++pairs;
      }
    }
    fit->pair_auc = pairs > 0 ? wins / pairs : 0.5;
  }
}

}  // namespace

ContextFit FitKernelRidge(const ContextFeatures& ctx, const TrainingSet& set, const ConceptModelOptions& options,
                          FitNeeds needs) {
  return FitKernelRidgeOn(ctx.KernelOf(options.kernel), set, options, needs);
}

ContextFit FitKernelRidgeOn(const Eigen::MatrixXd& k, const TrainingSet& set, const ConceptModelOptions& options,
                            FitNeeds needs) {
  ContextFit fit;
  auto scores_of = [&](const TrainingSet& s) { return EnsembleScores(k, s, options); };
  Resample(set, needs, scores_of, &fit);
  fit.scores = scores_of(set);
  return fit;
}

namespace {

// Scores of every object (the mean over its trials) from linear kernel ridge
// over the trials of `set`, each object's trials together weighing as one object.
Eigen::VectorXd TrialRidgeScores(const ContextFeatures& ctx, const TrainingSet& set, double ridge, bool balanced) {
  const int t = ctx.trials;
  const int n = set.size() * t;
  std::vector<double> w = SampleWeights(set, balanced);
  Eigen::MatrixXd c(n, n);
  Eigen::VectorXd target(n);
  std::vector<int> rows(n);
  for (int i = 0; i < n; ++i) rows[i] = set.objects[i / t] * t + i % t;
  for (int i = 0; i < n; ++i) {
    target(i) = set.target[i / t];
    for (int j = 0; j < n; ++j) c(i, j) = ctx.trial_linear_kernel(rows[i], rows[j]) + 1.0;
    c(i, i) += ridge * t / w[i / t];
  }
  Eigen::VectorXd alpha = c.llt().solve(target);
  const int all = static_cast<int>(ctx.object_means.rows());
  Eigen::VectorXd trial_scores = Eigen::VectorXd::Constant(ctx.trial_linear_kernel.rows(), alpha.sum());
  for (int i = 0; i < n; ++i) trial_scores += alpha(i) * ctx.trial_linear_kernel.col(rows[i]);
  Eigen::VectorXd scores(all);
  for (int j = 0; j < all; ++j) scores(j) = trial_scores.segment(static_cast<Eigen::Index>(j) * t, t).mean();
  return scores;
}

}  // namespace

ContextFit FitTrialRidge(const ContextFeatures& ctx, const TrainingSet& set, const ConceptModelOptions& options,
                         FitNeeds needs) {
  ContextFit fit;
  auto scores_of = [&](const TrainingSet& s) {
    if (options.ridges.empty()) return TrialRidgeScores(ctx, s, options.ridge, options.class_balanced);
    Eigen::VectorXd sum = Eigen::VectorXd::Zero(ctx.object_means.rows());
    for (double r : options.ridges) sum += TrialRidgeScores(ctx, s, r, options.class_balanced);
    return Eigen::VectorXd(sum / static_cast<double>(options.ridges.size()));
  };
  needs.pair_auc = false;
  Resample(set, needs, scores_of, &fit);
  fit.scores = scores_of(set);
  return fit;
}

namespace {

// Trains a linear SVM on the trials of `objects` (dense indices) with classes `y`.
cv::Ptr<cv::ml::SVM> TrainSvm(const ContextFeatures& ctx, const std::vector<int>& objects, const std::vector<int>& y,
                              bool balanced) {
  const int t = ctx.trials;
  cv::Mat samples(static_cast<int>(objects.size()) * t, ctx.dim, CV_32F);
  cv::Mat responses(samples.rows, 1, CV_32S);
  int pos = 0;
  for (size_t i = 0; i < objects.size(); ++i) {
    pos += y[i] > 0;
    for (int r = 0; r < t; ++r) {
      int row = static_cast<int>(i) * t + r;
      for (int d = 0; d < ctx.dim; ++d)
        samples.at<float>(row, d) = static_cast<float>(ctx.trial_features(objects[i] * t + r, d));
      responses.at<int>(row) = y[i] > 0 ? 1 : 0;
    }
  }
  auto svm = cv::ml::SVM::create();
  svm->setType(cv::ml::SVM::C_SVC);
  svm->setKernel(cv::ml::SVM::LINEAR);
  svm->setC(1.0);
  svm->setTermCriteria(cv::TermCriteria(cv::TermCriteria::MAX_ITER + cv::TermCriteria::EPS, 1000, 1e-3));
  if (balanced) {
    const double n = static_cast<double>(objects.size());
    cv::Mat weights = (cv::Mat_<double>(2, 1) << n / (2.0 * (n - pos)), n / (2.0 * pos));
    svm->setClassWeights(weights);
  }
  svm->train(samples, cv::ml::ROW_SAMPLE, responses);
  return svm;
}

double SvmScore(const cv::ml::SVM& svm, const ContextFeatures& ctx, int object) {
  const int t = ctx.trials;
  cv::Mat samples(t, ctx.dim, CV_32F);
  for (int r = 0; r < t; ++r)
    for (int d = 0; d < ctx.dim; ++d) samples.at<float>(r, d) = static_cast<float>(ctx.trial_features(object * t + r, d));
  cv::Mat out;
  svm.predict(samples, out);
  double positive = 0;
  for (int r = 0; r < t; ++r) positive += out.at<float>(r) > 0.5f;
  return 2.0 * positive / t - 1.0;
}

}  // namespace

ContextFit FitLinearSvm(const ContextFeatures& ctx, const TrainingSet& set, const ConceptModelOptions& options,
                        FitNeeds needs) {
  const int n = set.size();
  ContextFit fit;
  if (needs.loo) {
    fit.loo_scores.assign(n, 0.0);
    for (int held = 0; held < n; ++held) {
      TrainingSet rest = set.Without({held});
      int pos = rest.positives();
      if (pos == 0 || pos == n - 1) {  // one class left: predict it
        fit.loo_scores[held] = pos == 0 ? -1.0 : 1.0;
        continue;
      }
      auto svm = TrainSvm(ctx, rest.objects, rest.y, options.class_balanced);
      fit.loo_scores[held] = SvmScore(*svm, ctx, set.objects[held]);
    }
  }
  auto svm = TrainSvm(ctx, set.objects, set.y, options.class_balanced);
  const int all = static_cast<int>(ctx.object_means.rows());
  fit.scores.resize(all);
  for (int j = 0; j < all; ++j) fit.scores(j) = SvmScore(*svm, ctx, j);
  return fit;
}

}  // namespace gda::perception
