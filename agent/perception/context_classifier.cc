#include "agent/perception/context_classifier.h"

#include <algorithm>
#include <opencv2/core.hpp>
#include <opencv2/ml.hpp>

namespace gda::perception {
namespace {

// Per-sample weights that give both classes the same total (mean weight 1).
std::vector<double> ClassWeights(const std::vector<int>& y, bool balanced) {
  int pos = 0;
  for (int v : y) pos += v > 0;
  const double n = static_cast<double>(y.size());
  std::vector<double> w(y.size(), 1.0);
  if (!balanced || pos == 0 || pos == static_cast<int>(y.size())) return w;
  for (size_t i = 0; i < y.size(); ++i) w[i] = y[i] > 0 ? n / (2.0 * pos) : n / (2.0 * (n - pos));
  return w;
}

}  // namespace

namespace {

// Dual coefficients of class-balanced kernel ridge on the objects `train`
// (dense indices) with classes `y`; the constant 1 added to the kernel is the bias.
Eigen::VectorXd SolveKernelRidge(const Eigen::MatrixXd& k, const std::vector<int>& train, const std::vector<int>& y,
                                 const ConceptModelOptions& options) {
  const int n = static_cast<int>(train.size());
  std::vector<double> w = ClassWeights(y, options.class_balanced);
  Eigen::MatrixXd c(n, n);
  Eigen::VectorXd target(n);
  for (int i = 0; i < n; ++i) {
    target(i) = y[i];
    for (int j = 0; j < n; ++j) c(i, j) = k(train[i], train[j]) + 1.0;
    c(i, i) += options.ridge / w[i];
  }
  return c.llt().solve(target);
}

// Each training object's score from a model fitted without it:
// fit_predict(rest_objects, rest_labels, held_object).
template <typename FitPredict>
std::vector<double> LeaveOneOutScores(const std::vector<int>& train, const std::vector<int>& y,
                                      FitPredict fit_predict) {
  const int n = static_cast<int>(train.size());
  std::vector<double> scores(n);
  std::vector<int> rest_objects(n - 1), rest_y(n - 1);
  for (int held = 0; held < n; ++held) {
    for (int i = 0, r = 0; i < n; ++i) {
      if (i == held) continue;
      rest_objects[r] = train[i];
      rest_y[r++] = y[i];
    }
    scores[held] = fit_predict(rest_objects, rest_y, train[held]);
  }
  return scores;
}

double Predict(const Eigen::MatrixXd& k, const std::vector<int>& train, const Eigen::VectorXd& alpha, int object) {
  double f = 0;
  for (size_t i = 0; i < train.size(); ++i) f += alpha(static_cast<Eigen::Index>(i)) * (k(train[i], object) + 1.0);
  return f;
}

}  // namespace

ContextFit FitKernelRidge(const ContextFeatures& ctx, const std::vector<int>& train, const std::vector<int>& y,
                          const ConceptModelOptions& options) {
  return FitKernelRidgeOn(ctx.KernelOf(options.kernel), train, y, options);
}

ContextFit FitKernelRidgeOn(const Eigen::MatrixXd& k, const std::vector<int>& train, const std::vector<int>& y,
                            const ConceptModelOptions& options) {
  const int n = static_cast<int>(train.size());
  ContextFit fit;
  // Leave-one-object-out by refitting, not by the closed-form hat-matrix
  // shortcut: the shortcut keeps the class weights of the full set, so leaving a
  // positive out tilts the bias against it and an uninformative context scores
  // an AUC far below 0.5. Re-balancing every fold removes that artefact.
  using Objects = std::vector<int>;
  fit.loo_scores = LeaveOneOutScores(train, y, [&](const Objects& rest, const Objects& rest_y, int held) {
    return Predict(k, rest, SolveKernelRidge(k, rest, rest_y, options), held);
  });
  if (options.weighting == ContextWeighting::kPairBoost) {
    // n+ * n- refits of an (n-2)-object ridge: ~150 x 22^3 flops with 24 objects.
    std::vector<int> pair_objects(n - 2), pair_y(n - 2);
    double wins = 0;
    int pairs = 0;
    for (int p = 0; p < n; ++p) {
      if (y[p] <= 0) continue;
      for (int q = 0; q < n; ++q) {
        if (y[q] > 0) continue;
        for (int i = 0, r = 0; i < n; ++i) {
          if (i == p || i == q) continue;
          pair_objects[r] = train[i];
          pair_y[r++] = y[i];
        }
        bool both = std::count(pair_y.begin(), pair_y.end(), 1) > 0 && std::count(pair_y.begin(), pair_y.end(), -1) > 0;
        if (!both) continue;
        Eigen::VectorXd a = SolveKernelRidge(k, pair_objects, pair_y, options);
        double fp = Predict(k, pair_objects, a, train[p]), fq = Predict(k, pair_objects, a, train[q]);
        wins += fp > fq ? 1.0 : (fp == fq ? 0.5 : 0.0);
        ++pairs;
      }
    }
    fit.pair_auc = pairs > 0 ? wins / pairs : 0.5;
  }
  Eigen::VectorXd alpha = SolveKernelRidge(k, train, y, options);
  fit.scores.resize(k.rows());
  for (int j = 0; j < k.rows(); ++j) fit.scores(j) = Predict(k, train, alpha, j);
  return fit;
}

namespace {

// Dual coefficients over the trials of `train`, class-balanced per object.
Eigen::VectorXd SolveTrialRidge(const ContextFeatures& ctx, const std::vector<int>& train, const std::vector<int>& y,
                                const ConceptModelOptions& options) {
  const int t = ctx.trials;
  const int n = static_cast<int>(train.size()) * t;
  std::vector<double> w = ClassWeights(y, options.class_balanced);
  Eigen::MatrixXd c(n, n);
  Eigen::VectorXd target(n);
  for (int i = 0; i < n; ++i) {
    target(i) = y[i / t];
    int ri = train[i / t] * t + i % t;
    for (int j = 0; j < n; ++j) c(i, j) = ctx.trial_linear_kernel(ri, train[j / t] * t + j % t) + 1.0;
    c(i, i) += options.ridge * t / w[i / t];  // each object's trials together weigh as one object
  }
  return c.llt().solve(target);
}

double PredictTrials(const ContextFeatures& ctx, const std::vector<int>& train, const Eigen::VectorXd& alpha, int object) {
  const int t = ctx.trials;
  double f = 0;
  for (int r = 0; r < t; ++r)
    for (Eigen::Index i = 0; i < alpha.size(); ++i)
      f += alpha(i) * (ctx.trial_linear_kernel(object * t + r, train[i / t] * t + i % t) + 1.0);
  return f / t;
}

}  // namespace

ContextFit FitTrialRidge(const ContextFeatures& ctx, const std::vector<int>& train, const std::vector<int>& y,
                         const ConceptModelOptions& options) {
  ContextFit fit;
  using Objects = std::vector<int>;
  fit.loo_scores = LeaveOneOutScores(train, y, [&](const Objects& rest, const Objects& rest_y, int held) {
    return PredictTrials(ctx, rest, SolveTrialRidge(ctx, rest, rest_y, options), held);
  });
  Eigen::VectorXd alpha = SolveTrialRidge(ctx, train, y, options);
  const int all = static_cast<int>(ctx.object_means.rows());
  fit.scores.resize(all);
  for (int j = 0; j < all; ++j) fit.scores(j) = PredictTrials(ctx, train, alpha, j);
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

ContextFit FitLinearSvm(const ContextFeatures& ctx, const std::vector<int>& train, const std::vector<int>& y,
                        const ConceptModelOptions& options) {
  const int n = static_cast<int>(train.size());
  ContextFit fit;
  fit.loo_scores.assign(n, 0.0);
  for (int held = 0; held < n; ++held) {
    std::vector<int> objects, classes;
    int pos = 0;
    for (int i = 0; i < n; ++i) {
      if (i == held) continue;
      objects.push_back(train[i]);
      classes.push_back(y[i]);
      pos += y[i] > 0;
    }
    if (pos == 0 || pos == n - 1) {  // one class left: predict it
      fit.loo_scores[held] = pos == 0 ? -1.0 : 1.0;
      continue;
    }
    auto svm = TrainSvm(ctx, objects, classes, options.class_balanced);
    fit.loo_scores[held] = SvmScore(*svm, ctx, train[held]);
  }
  auto svm = TrainSvm(ctx, train, y, options.class_balanced);
  const int all = static_cast<int>(ctx.object_means.rows());
  fit.scores.resize(all);
  for (int j = 0; j < all; ++j) fit.scores(j) = SvmScore(*svm, ctx, j);
  return fit;
}

}  // namespace gda::perception
