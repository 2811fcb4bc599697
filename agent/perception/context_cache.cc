#include "agent/perception/context_cache.h"

#include <algorithm>
#include <cmath>
#include <set>

namespace gda::perception {
namespace {

// Squared Euclidean distances between the rows of `m`.
Eigen::MatrixXd SquaredDistances(const Eigen::MatrixXd& m) {
  Eigen::VectorXd norms = m.rowwise().squaredNorm();
  Eigen::MatrixXd d = (norms.replicate(1, m.rows()) + norms.transpose().replicate(m.rows(), 1)) - 2.0 * m * m.transpose();
  return d.cwiseMax(0.0);
}

ContextFeatures BuildContext(const world::FeatureContext& src, const std::vector<int>& oidx,
                             const ContextCacheOptions& options) {
  ContextFeatures ctx;
  ctx.name = src.name;
  ctx.dim = src.dim;
  const int n = static_cast<int>(oidx.size());
  ctx.trials = static_cast<int>(src.RowsOf(oidx[0]).size());
  Eigen::MatrixXd raw = src.features.cast<double>();
  if (options.transform == FeatureTransform::kSignedSqrt)
    raw = raw.unaryExpr([](double x) { return x < 0 ? -std::sqrt(-x) : std::sqrt(x); });
  // Centred over every observation, then either z-scored per dimension (a
  // constant dimension carries no information and is left at zero rather than
  // divided by zero) or divided by one scale, the root of the dimensions' mean
  // variance, so that <x, x> / dim averages 1 either way and the kernels and
  // the ridge penalty keep their units.
  Eigen::RowVectorXd mean = raw.colwise().mean();
  Eigen::MatrixXd centred = raw.rowwise() - mean;
  Eigen::RowVectorXd var = centred.colwise().squaredNorm() / std::max<Eigen::Index>(1, raw.rows() - 1);
  Eigen::RowVectorXd inv_sd(var.size());
  if (options.standardize == Standardize::kPerDimension) {
    for (Eigen::Index d = 0; d < var.size(); ++d) inv_sd(d) = var(d) > 1e-24 ? 1.0 / std::sqrt(var(d)) : 0.0;
  } else {
    double mean_var = var.mean();
    inv_sd.setConstant(mean_var > 1e-24 ? 1.0 / std::sqrt(mean_var) : 0.0);
  }
  Eigen::MatrixXd z = centred.array().rowwise() * inv_sd.array();

  ctx.trial_features.resize(static_cast<Eigen::Index>(n) * ctx.trials, ctx.dim);
  ctx.object_means.resize(n, ctx.dim);
  for (int j = 0; j < n; ++j) {
    std::vector<int> rows = src.RowsOf(oidx[j]);
    Eigen::RowVectorXd sum = Eigen::RowVectorXd::Zero(ctx.dim);
    for (int t = 0; t < ctx.trials; ++t) {
      ctx.trial_features.row(static_cast<Eigen::Index>(j) * ctx.trials + t) = z.row(rows[t]);
      sum += z.row(rows[t]);
    }
    ctx.object_means.row(j) = sum / ctx.trials;
  }
  ctx.linear_kernel = ctx.object_means * ctx.object_means.transpose() / ctx.dim;
  ctx.trial_linear_kernel = ctx.trial_features * ctx.trial_features.transpose() / ctx.dim;
  // RBF bandwidth fixed a priori from the data alone: the median distance between
  // distinct objects, so every context's kernel has the same scale.
  Eigen::MatrixXd d2 = SquaredDistances(ctx.object_means);
  std::vector<double> off;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) off.push_back(d2(i, j));
  double median = 1.0;
  if (!off.empty()) {
    std::nth_element(off.begin(), off.begin() + off.size() / 2, off.end());
    median = std::max(off[off.size() / 2] * options.rbf_scale, 1e-12);
  }
  ctx.rbf_kernel = (-d2 / median).array().exp();
  ctx.mixed_kernel = 0.5 * (ctx.linear_kernel + ctx.rbf_kernel);
  return ctx;
}

// The mean of `members` as one context named after their modality.
ContextFeatures Pool(const std::string& name, const std::vector<ContextFeatures>& members) {
  ContextFeatures pooled;
  pooled.name = name;
  pooled.trials = members[0].trials;
  const Eigen::Index n = members[0].object_means.rows();
  for (const ContextFeatures& m : members) pooled.dim += m.dim;
  pooled.trial_features.resize(members[0].trial_features.rows(), pooled.dim);
  pooled.object_means.resize(n, pooled.dim);
  pooled.linear_kernel = Eigen::MatrixXd::Zero(n, n);
  pooled.rbf_kernel = Eigen::MatrixXd::Zero(n, n);
  pooled.mixed_kernel = Eigen::MatrixXd::Zero(n, n);
  pooled.trial_linear_kernel = Eigen::MatrixXd::Zero(members[0].trial_linear_kernel.rows(), members[0].trial_linear_kernel.cols());
  int col = 0;
  for (const ContextFeatures& m : members) {
    // Scaled so that every member adds the same amount to the pooled features' norm.
    double scale = std::sqrt(static_cast<double>(pooled.dim) / (m.dim * members.size()));
    pooled.trial_features.middleCols(col, m.dim) = m.trial_features * scale;
    pooled.object_means.middleCols(col, m.dim) = m.object_means * scale;
    col += m.dim;
    pooled.linear_kernel += m.linear_kernel / members.size();
    pooled.rbf_kernel += m.rbf_kernel / members.size();
    pooled.mixed_kernel += m.mixed_kernel / members.size();
    pooled.trial_linear_kernel += m.trial_linear_kernel / members.size();
  }
  return pooled;
}

}  // namespace

Result<ContextCache> ContextCache::Build(const world::ObjectSet& objects, const ContextCacheOptions& options) {
  ContextCache cache;
  for (const world::Object& o : objects.objects()) {
    cache.index_[o.oidx] = static_cast<int>(cache.oidx_.size());
    cache.oidx_.push_back(o.oidx);
  }
  if (cache.oidx_.empty()) return Status::InvalidArgument("no objects to build concept models over");
  std::set<std::string> wanted(options.contexts.begin(), options.contexts.end());
  std::set<std::string> found;
  for (const world::FeatureContext& src : objects.contexts()) {
    if (!wanted.empty() && !wanted.count(src.name)) continue;
    found.insert(src.name);
    cache.contexts_.push_back(BuildContext(src, cache.oidx_, options));
  }
  for (const std::string& name : wanted)
    if (!found.count(name)) return Status::InvalidArgument("unknown context '" + name + "'");
  if (options.pool_modalities) {
    std::vector<std::string> order;
    std::map<std::string, std::vector<ContextFeatures>> by_modality;
    std::vector<ContextFeatures> kept = std::move(cache.contexts_);
    cache.contexts_.clear();
    for (ContextFeatures& c : kept) {
      std::string modality = c.name.substr(c.name.find('-') + 1);
      if (!by_modality.count(modality)) order.push_back(modality);
      by_modality[modality].push_back(std::move(c));
    }
    for (const std::string& m : order) {
      auto& members = by_modality[m];
      if (members.size() == 1) cache.contexts_.push_back(std::move(members[0]));
      else cache.contexts_.push_back(Pool("*-" + m, members));
    }
  }
  if (cache.contexts_.empty()) return Status::InvalidArgument("no feature contexts");
  return cache;
}

int ContextCache::Index(int oidx) const {
  auto it = index_.find(oidx);
  return it == index_.end() ? -1 : it->second;
}

}  // namespace gda::perception
