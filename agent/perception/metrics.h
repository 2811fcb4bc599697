// Agreement measures between binary labels and scores, shared by the context
// weighting of ConceptModel and by evaluation: ROC-AUC, F1, Cohen's kappa.
// Pure functions; thread-safe.
#ifndef GDA_AGENT_PERCEPTION_METRICS_H_
#define GDA_AGENT_PERCEPTION_METRICS_H_

#include <vector>

namespace gda::perception {

// Area under the ROC curve of `scores` for `labels` (true = positive): the
// probability that a random positive outranks a random negative, ties counting
// half. 0.5 when either class is missing.
double RocAuc(const std::vector<double>& scores, const std::vector<bool>& labels);

// F1 of the positive class; 0 when there are no true positives.
double F1(const std::vector<bool>& decisions, const std::vector<bool>& labels);

// Cohen's kappa: (observed - chance agreement) / (1 - chance agreement); 0 when
// chance agreement is 1 (a constant predictor on a one-class set).
double CohenKappa(const std::vector<bool>& decisions, const std::vector<bool>& labels);

}  // namespace gda::perception

#endif  // GDA_AGENT_PERCEPTION_METRICS_H_
