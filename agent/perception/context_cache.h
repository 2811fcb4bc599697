// A ContextCache holds, per behavior-modality context, what every concept model
// needs and never changes: features centred and scaled (per context or per dimension), the per-object
// mean of the trials, and object-by-object kernel matrices (linear and RBF).
// Built once from an ObjectSet (about 0.1 s); immutable and safe to share
// between threads and between every ConceptModel of a ConceptStore.
#ifndef GDA_AGENT_PERCEPTION_CONTEXT_CACHE_H_
#define GDA_AGENT_PERCEPTION_CONTEXT_CACHE_H_

#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

#include "agent/util/status.h"
#include "agent/world/objects.h"

namespace gda::perception {

enum class Kernel {
  kLinear,
  kRbf,
  kMixed,  // (linear + RBF) / 2: both have a mean diagonal of 1
};

// Applied to every raw value before standardising.
enum class FeatureTransform {
  kNone,
  kSignedSqrt,  // sign(x) sqrt|x|: tames heavy-tailed histogram bins and DFT energies
};

// How a context's (transformed) values are scaled after centring each dimension.
enum class Standardize {
  kPerContext,    // one scale for the whole context: the dimensions' mean variance becomes 1
                  // (keeps high-variance dimensions, e.g. low DFT bins, dominant; default)
  kPerDimension,  // z-score every dimension (a near-constant, noisy dimension weighs as much as any)
};

struct ContextCacheOptions {
  FeatureTransform transform = FeatureTransform::kSignedSqrt;
  double rbf_scale = 1.0;  // RBF bandwidth^2 = rbf_scale * median squared distance between objects
  std::vector<std::string> contexts;  // keep only these; empty = all
  // Pool contexts of the same modality (the 7 haptics, the 7 audio; color, fc7
  // and fpfh stay alone) into one context whose kernels are the members' means:
  // 5 candidates for the kappa weights instead of 17, so the weights are less
  // often won by noise on a couple of dozen labelled objects.
  bool pool_modalities = true;
  Standardize standardize = Standardize::kPerContext;  // last, so older brace initialisers still compile
};

// One context. Objects are addressed by their dense index (ContextCache::Index).
struct ContextFeatures {
  std::string name;  // "lift-haptics"
  int dim = 0;
  int trials = 0;                  // trials per object
  Eigen::MatrixXd trial_features;  // (objects * trials) x dim, centred and scaled; rows of object j: j*trials ...
  Eigen::MatrixXd object_means;    // objects x dim: mean of the object's standardised trials
  Eigen::MatrixXd linear_kernel;   // objects x objects: <m_i, m_j> / dim
  Eigen::MatrixXd rbf_kernel;      // objects x objects: exp(-|m_i - m_j|^2 / median distance^2)
  Eigen::MatrixXd mixed_kernel;    // (linear_kernel + rbf_kernel) / 2

  Eigen::MatrixXd trial_linear_kernel;  // (objects*trials)^2: <x_r, x_s> / dim between single trials

  const Eigen::MatrixXd& KernelOf(Kernel k) const {
    return k == Kernel::kLinear ? linear_kernel : k == Kernel::kRbf ? rbf_kernel : mixed_kernel;
  }
};

class ContextCache {
 public:
  // Centres and scales every context over all observations of all objects (no labels
  // are used, so this is unsupervised and may include objects never labelled).
  // `options.contexts`, when non-empty, keeps only those contexts; an unknown
  // name is an InvalidArgument error.
  static Result<ContextCache> Build(const world::ObjectSet& objects, const ContextCacheOptions& options = {});

  int num_objects() const { return static_cast<int>(oidx_.size()); }
  int num_contexts() const { return static_cast<int>(contexts_.size()); }
  const std::vector<ContextFeatures>& contexts() const { return contexts_; }
  const std::vector<int>& oidx() const { return oidx_; }
  // Dense index of object `oidx`, or -1 when unknown.
  int Index(int oidx) const;

 private:
  std::vector<int> oidx_;  // dense index -> oidx
  std::map<int, int> index_;
  std::vector<ContextFeatures> contexts_;
};

}  // namespace gda::perception

#endif  // GDA_AGENT_PERCEPTION_CONTEXT_CACHE_H_
