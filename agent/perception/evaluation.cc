#include "agent/perception/evaluation.h"

#include <algorithm>
#include <cstdio>
#include <map>
#include <random>
#include <set>

#include "agent/perception/metrics.h"

namespace gda::perception {
namespace {

struct Accumulator {
  PredicateScore score;
  double auc = 0, f1 = 0, kappa = 0;
};

ConceptModel TrainOn(const ContextCache& cache, const std::map<int, LabelVotes>& votes,
                     const ConceptModelOptions& options) {
  ConceptModel model;
  for (const auto& [oidx, v] : votes) model.SetVotes(oidx, v);
  model.Train(cache, options);
  return model;
}

// Scores `model` on the majority classes of `test` (ties skipped).
void Score(const ConceptModel& model, const std::map<int, LabelVotes>& test, double* auc, double* f1, double* kappa) {
  std::vector<double> conf;
  std::vector<bool> truth, decision;
  for (const auto& [oidx, v] : test) {
    if (v.Majority() == 0) continue;
    double c = model.ClassifierConfidence(oidx);
    conf.push_back(c);
    decision.push_back(c > 0.5);
    truth.push_back(v.Majority() > 0);
  }
  *auc = RocAuc(conf, truth);
  *f1 = F1(decision, truth);
  *kappa = CohenKappa(decision, truth);
}

int Count(const std::map<int, LabelVotes>& votes, int cls) {
  int n = 0;
  for (const auto& [oidx, v] : votes) n += v.Majority() == cls;
  return n;
}

EvaluationReport Finish(std::map<std::string, Accumulator>& acc) {
  EvaluationReport report;
  for (auto& [name, a] : acc) {
    PredicateScore s = a.score;
    s.predicate = name;
    if (s.folds > 0) {
      s.counted = true;
      s.auc = a.auc / s.folds;
      s.f1 = a.f1 / s.folds;
      s.kappa = a.kappa / s.folds;
      report.mean_auc += s.auc;
      report.mean_f1 += s.f1;
      report.mean_kappa += s.kappa;
      ++report.counted;
    }
    report.predicates.push_back(s);
  }
  if (report.counted > 0) {
    report.mean_auc /= report.counted;
    report.mean_f1 /= report.counted;
    report.mean_kappa /= report.counted;
  }
  return report;
}

}  // namespace

Method Method::Paper() {
  Method m;
  m.model.classifier = Classifier::kLinearSvm;
  m.model.weighting = ContextWeighting::kKappa;
  m.model.weight_power = 1.0;
  m.model.class_balanced = false;
  m.cache.transform = FeatureTransform::kNone;
  m.cache.standardize = Standardize::kPerDimension;
  m.cache.pool_modalities = false;
  return m;
}

Result<Method> Method::Named(const std::string& name) {
  if (name == "ours") return Ours();
  if (name == "paper") return Paper();
  return Status::InvalidArgument("unknown method '" + name + "' (ours, paper)");
}

std::string EvaluationReport::SummaryLine() const {
  char buf[160];
  std::snprintf(buf, sizeof buf, "mean_auc=%.4f mean_f1=%.4f mean_kappa=%.4f predicates=%d", mean_auc, mean_f1,
                mean_kappa, counted);
  return buf;
}

std::string EvaluationReport::Table(bool all) const {
  std::string out = "predicate            train+ train- test+ test- folds     f1  kappa    auc\n";
  char buf[200];
  for (const PredicateScore& s : predicates) {
    if (!s.counted && !all) continue;
    std::snprintf(buf, sizeof buf, "%-20s %6d %6d %5d %5d %5d %6.3f %6.3f %6.3f%s\n", s.predicate.c_str(), s.train_pos,
                  s.train_neg, s.test_pos, s.test_neg, s.folds, s.f1, s.kappa, s.auc, s.counted ? "" : "  (not counted)");
    out += buf;
  }
  return out;
}

EvaluationReport EvaluateSplit(const ContextCache& cache, const LabelSet& train, const LabelSet& test,
                               const ConceptModelOptions& options) {
  std::map<std::string, Accumulator> acc;
  static const std::map<int, LabelVotes> kNone;
  std::set<std::string> names;
  for (const auto& [p, v] : train.votes) names.insert(p);
  for (const auto& [p, v] : test.votes) names.insert(p);
  for (const std::string& p : names) {
    auto tr = train.votes.find(p);
    auto te = test.votes.find(p);
    const auto& tr_votes = tr == train.votes.end() ? kNone : tr->second;
    const auto& te_votes = te == test.votes.end() ? kNone : te->second;
    Accumulator& a = acc[p];
    a.score.train_pos = Count(tr_votes, 1);
    a.score.train_neg = Count(tr_votes, -1);
    a.score.test_pos = Count(te_votes, 1);
    a.score.test_neg = Count(te_votes, -1);
    if (a.score.train_pos < 3 || a.score.train_neg < 3 || a.score.test_pos == 0 || a.score.test_neg == 0) continue;
    ConceptModel model = TrainOn(cache, tr_votes, options);
    Score(model, te_votes, &a.auc, &a.f1, &a.kappa);
    a.score.folds = 1;
  }
  return Finish(acc);
}

EvaluationReport CrossValidate(const ContextCache& cache, const LabelSet& labels, const ConceptModelOptions& options,
                               const CrossValidationOptions& cv) {
  std::vector<int> objects = labels.Objects();
  std::map<std::string, Accumulator> acc;
  std::vector<int> chosen;
  if (cv.folds <= 0) {  // leave-one-object-out, pooled
    for (const auto& [p, votes] : labels.votes) {
      Accumulator& a = acc[p];
      a.score.train_pos = a.score.test_pos = Count(votes, 1);
      a.score.train_neg = a.score.test_neg = Count(votes, -1);
      if (a.score.train_pos < 3 || a.score.train_neg < 3) continue;
      std::vector<double> conf;
      std::vector<bool> truth, decision;
      for (const auto& [held, v] : votes) {
        if (v.Majority() == 0) continue;
        std::map<int, LabelVotes> rest = votes;
        rest.erase(held);
        double c = TrainOn(cache, rest, options).ClassifierConfidence(held);
        conf.push_back(c);
        decision.push_back(c > 0.5);
        truth.push_back(v.Majority() > 0);
      }
      a.auc = RocAuc(conf, truth);
      a.f1 = F1(decision, truth);
      a.kappa = CohenKappa(decision, truth);
      a.score.folds = 1;
    }
    return Finish(acc);
  }
  for (int r = 0; r < cv.repeats; ++r) {
    std::vector<int> order = objects;
    std::mt19937_64 rng(cv.seed + static_cast<uint64_t>(r));
    std::shuffle(order.begin(), order.end(), rng);
    for (int f = 0; f < cv.folds; ++f) {
      std::set<int> test_objects, train_objects;
      for (size_t i = 0; i < order.size(); ++i)
        (static_cast<int>(i % cv.folds) == f ? test_objects : train_objects).insert(order[i]);
      LabelSet train = labels.Restrict(train_objects);
      LabelSet test = labels.Restrict(test_objects);
      ConceptModelOptions fold_options = options;
      if (!cv.candidates.empty()) {
        CrossValidationOptions inner;
        inner.folds = cv.inner_folds;
        inner.repeats = cv.inner_repeats;
        inner.seed = cv.seed * 1000003u + static_cast<uint64_t>(r * cv.folds + f);
        int best = SelectByCrossValidation(cache, train, cv.candidates, inner);
        fold_options = cv.candidates[best];
        chosen.resize(cv.candidates.size());
        ++chosen[best];
      }
      EvaluationReport fold = EvaluateSplit(cache, train, test, fold_options);
      for (const PredicateScore& s : fold.predicates) {
        Accumulator& a = acc[s.predicate];
        if (r == 0 && f == 0) {
          a.score.train_pos = labels.CountClass(s.predicate, 1);
          a.score.train_neg = labels.CountClass(s.predicate, -1);
        }
        if (!s.counted) continue;
        a.auc += s.auc;
        a.f1 += s.f1;
        a.kappa += s.kappa;
        a.score.folds += 1;
      }
    }
  }
  for (auto& [p, a] : acc) {
    a.score.train_pos = labels.CountClass(p, 1);
    a.score.train_neg = labels.CountClass(p, -1);
  }
  EvaluationReport report = Finish(acc);
  report.chosen = chosen;
  return report;
}

std::vector<ConceptModelOptions> PairBoostCandidates(const ConceptModelOptions& base) {
  std::vector<ConceptModelOptions> out;
  ConceptModelOptions o = base;
  o.weighting = ContextWeighting::kPairBoost;
  o.boost_gain = 0;
  out.push_back(o);
  for (double gain : {2.0, 5.0, 20.0})
    for (double threshold : {0.8, 0.9}) {
      o.boost_gain = gain;
      o.boost_threshold = threshold;
      out.push_back(o);
    }
  return out;
}

int SelectByCrossValidation(const ContextCache& cache, const LabelSet& labels,
                            const std::vector<ConceptModelOptions>& candidates, const CrossValidationOptions& cv) {
  CrossValidationOptions plain = cv;
  plain.candidates.clear();
  int best = 0;
  double best_auc = -1;
  for (size_t i = 0; i < candidates.size(); ++i) {
    double auc = CrossValidate(cache, labels, candidates[i], plain).mean_auc;
    if (auc > best_auc + 1e-12) best_auc = auc, best = static_cast<int>(i);
  }
  return best;
}

}  // namespace gda::perception
