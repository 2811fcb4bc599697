#include "agent/perception/metrics.h"

#include <cstddef>

namespace gda::perception {

double RocAuc(const std::vector<double>& scores, const std::vector<bool>& labels) {
  // O(n^2) is fine: n is the number of objects (tens).
  double wins = 0;
  int pairs = 0;
  for (size_t i = 0; i < scores.size(); ++i) {
    if (!labels[i]) continue;
    for (size_t j = 0; j < scores.size(); ++j) {
      if (labels[j]) continue;
      ++pairs;
      if (scores[i] > scores[j]) wins += 1;
      else if (scores[i] == scores[j]) wins += 0.5;
    }
  }
  return pairs == 0 ? 0.5 : wins / pairs;
}

double F1(const std::vector<bool>& decisions, const std::vector<bool>& labels) {
  int tp = 0, fp = 0, fn = 0;
  for (size_t i = 0; i < labels.size(); ++i) {
    if (decisions[i] && labels[i]) ++tp;
    else if (decisions[i]) ++fp;
    else if (labels[i]) ++fn;
  }
  return tp == 0 ? 0.0 : 2.0 * tp / (2.0 * tp + fp + fn);
}

double CohenKappa(const std::vector<bool>& decisions, const std::vector<bool>& labels) {
  const double n = static_cast<double>(labels.size());
  if (n == 0) return 0;
  double agree = 0, pred_pos = 0, true_pos = 0;
  for (size_t i = 0; i < labels.size(); ++i) {
    agree += decisions[i] == labels[i];
    pred_pos += decisions[i];
    true_pos += labels[i];
  }
  double observed = agree / n;
  double chance = (pred_pos / n) * (true_pos / n) + (1 - pred_pos / n) * (1 - true_pos / n);
  if (chance >= 1.0 - 1e-12) return 0;
  return (observed - chance) / (1 - chance);
}

}  // namespace gda::perception
