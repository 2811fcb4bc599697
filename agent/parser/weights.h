// Weights is the sparse linear model over derivation features, with the
// bookkeeping of an averaged perceptron (lazy sums, so an update costs the
// size of the update, not of the model). Saved as a binary file that starts
// with a magic and a version. Reads are thread-safe; updates are not.
#ifndef GDA_AGENT_PARSER_WEIGHTS_H_
#define GDA_AGENT_PARSER_WEIGHTS_H_

#include <cstdint>
#include <string>
#include <unordered_map>

#include "agent/parser/features.h"
#include "agent/util/status.h"

namespace gda::parser {

class Weights {
 public:
  // Empty (all zero) weights.
  Weights() = default;
  // Weights holding the priors an untrained parser needs: a skipped token
  // costs 1, a borrowed entry costs 4 per unit of dissimilarity and 1 per nat
  // of rival meanings (ln(1 + rivals)), composition
  // and type raising cost a little so plain application is preferred.
  static Weights WithPriors();

  float Get(uint64_t key) const {
    auto it = w_.find(key);
    return it == w_.end() ? 0.0f : it->second;
  }
  void Set(uint64_t key, float value) { w_[key] = value; }
  double Dot(const FeatureVector& f) const;
  size_t size() const { return w_.size(); }

  // Perceptron: w += rate * (plus - minus), recorded for averaging at the
  // current step. Call Tick() once per training example.
  void Update(const FeatureVector& plus, const FeatureVector& minus, float rate);
  void Tick() { ++step_; }
  // The average of the weights over all steps so far (Collins 2002).
  Weights Averaged() const;

  Status Save(const std::string& path) const;
  static Result<Weights> Load(const std::string& path);

  static constexpr char kMagic[8] = {'G', 'D', 'A', 'P', 'W', 'G', 'T', 'S'};
  static constexpr uint32_t kVersion = 1;

 private:
  void AddAt(uint64_t key, float delta);

  std::unordered_map<uint64_t, float> w_;
  std::unordered_map<uint64_t, double> u_;  // sum over updates of step * delta
  uint64_t step_ = 1;
};

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_WEIGHTS_H_
