#include "agent/perception/evaluation.h"

#include <algorithm>
#include <array>
#include <atomic>
#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <set>
#include <thread>
#include <tuple>
#include <utility>

#include "agent/perception/context_classifier.h"
#include "agent/perception/metrics.h"
#include "agent/util/parallel.h"

namespace gda::perception {
namespace {

struct Accumulator {
  PredicateScore score;
  double auc = 0, f1 = 0, kappa = 0;
};

// Held-out confidences of one predicate and their true classes.
struct Scored {
  std::vector<double> conf;
  std::vector<bool> truth;
  void Add(double c, bool t) { conf.push_back(c), truth.push_back(t); }
  bool BothClasses() const {
    return std::count(truth.begin(), truth.end(), true) > 0 && std::count(truth.begin(), truth.end(), false) > 0;
  }
  void Metrics(double* auc, double* f1, double* kappa) const {
    std::vector<bool> decision(conf.size());
    for (size_t i = 0; i < conf.size(); ++i) decision[i] = conf[i] > 0.5;
    *auc = RocAuc(conf, truth);
    *f1 = F1(decision, truth);
    *kappa = CohenKappa(decision, truth);
  }
};

const std::map<int, LabelVotes>& VotesOf(const LabelSet& labels, const std::string& predicate) {
  static const std::map<int, LabelVotes> kNone;
  auto it = labels.votes.find(predicate);
  return it == labels.votes.end() ? kNone : it->second;
}

int Count(const std::map<int, LabelVotes>& votes, int cls) {
  int n = 0;
  for (const auto& [oidx, v] : votes) n += v.Majority() == cls;
  return n;
}

// Positives and negatives of the training set `options` builds from `votes`
// (what the rule counts: with VoteTarget::kRelative an object may be positive
// without a majority of yes votes).
std::pair<int, int> TrainClasses(const ContextCache& cache, const std::map<int, LabelVotes>& votes,
                                 const ConceptModelOptions& options) {
  TrainingSet set = ConceptModel::MakeTrainingSet(cache, votes, options.vote_target, options.vote_pseudocount);
  return {set.positives(), set.size() - set.positives()};
}

ConceptModel TrainOn(const ContextCache& cache, const std::map<int, LabelVotes>& votes,
                     const ConceptModelOptions& options) {
  ConceptModel model;
  for (const auto& [oidx, v] : votes) model.SetVotes(oidx, v);
  model.Train(cache, options);
  return model;
}

// The test objects' majority classes and `model`'s classifier confidences (ties skipped);
// `with_descriptions`: Confidence() (what the agent grounds with) where the model holds no votes for the object.
Scored ScoreModel(const ConceptModel& model, const std::map<int, LabelVotes>& test, bool with_descriptions = false) {
  Scored s;
  for (const auto& [oidx, v] : test) {
    if (v.Majority() == 0) continue;
    const bool described = with_descriptions && !model.labels().count(oidx);
    s.Add(described ? model.Confidence(oidx) : model.ClassifierConfidence(oidx), v.Majority() > 0);
  }
  return s;
}

std::set<std::string> Predicates(const LabelSet& a, const LabelSet& b) {
  std::set<std::string> names;
  for (const auto& [p, v] : a.votes) names.insert(p);
  for (const auto& [p, v] : b.votes) names.insert(p);
  return names;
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

// One outer fold's results: per predicate, the held-out confidences (when the
// predicate met the training rule); and what nested selection chose.
struct FoldResult {
  std::map<std::string, Scored> scored;
  int chosen = -1;
  double inner_auc = 0;
};


}  // namespace

Method Method::Paper() {
  Method m;
  m.model = ConceptModelOptions();
  m.model.classifier = Classifier::kLinearSvm;
  m.model.weighting = ContextWeighting::kKappa;
  m.model.combination = Combination::kAverageScores;
  m.model.weight_power = 1.0;
  m.model.class_balanced = false;
  m.model.ridges.clear();
  m.model.vote_target = VoteTarget::kMajority;
  m.model.kernel = Kernel::kLinear;
  m.model.prior_threshold = false;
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
                               const ConceptModelOptions& options, int min_train_per_class) {
  std::map<std::string, Accumulator> acc;
  for (const std::string& p : Predicates(train, test)) {
    const auto& tr_votes = VotesOf(train, p);
    const auto& te_votes = VotesOf(test, p);
    Accumulator& a = acc[p];
    std::tie(a.score.train_pos, a.score.train_neg) = TrainClasses(cache, tr_votes, options);
    a.score.test_pos = Count(te_votes, 1);
    a.score.test_neg = Count(te_votes, -1);
    const int rule = std::max(1, min_train_per_class);
    if (a.score.train_pos < rule || a.score.train_neg < rule || a.score.test_pos == 0 || a.score.test_neg == 0)
      continue;
    ScoreModel(TrainOn(cache, tr_votes, options), te_votes).Metrics(&a.auc, &a.f1, &a.kappa);
    a.score.folds = 1;
  }
  return Finish(acc);
}

EvaluationReport EvaluateStore(const ConceptStore& store, const LabelSet& test, bool with_descriptions) {
  std::map<std::string, Accumulator> acc;
  for (const auto& [p, te_votes] : test.votes) {
    Accumulator& a = acc[p];
    a.score.test_pos = Count(te_votes, 1);
    a.score.test_neg = Count(te_votes, -1);
    const ConceptModel* model = store.Find(p);
    if (!model) continue;
    a.score.train_pos = Count(model->labels(), 1);
    a.score.train_neg = Count(model->labels(), -1);
    const bool described = with_descriptions && !model->descriptions().empty();
    if ((!model->trained() && !described) || a.score.test_pos == 0 || a.score.test_neg == 0) continue;
    ScoreModel(*model, te_votes, with_descriptions).Metrics(&a.auc, &a.f1, &a.kappa);
    a.score.folds = 1;
  }
  return Finish(acc);
}

EvaluationReport CrossValidate(const ContextCache& cache, const LabelSet& labels, const ConceptModelOptions& options,
                               const CrossValidationOptions& cv) {
  return CrossValidate(cache, labels, labels, options, cv);
}

EvaluationReport CrossValidate(const ContextCache& cache, const LabelSet& train_labels, const LabelSet& test_labels,
                               const ConceptModelOptions& options, const CrossValidationOptions& cv) {
  const std::vector<int> objects = test_labels.Objects();
  const bool by_group = !cv.groups.empty();
  const bool loo = !by_group && cv.folds <= 0 && cv.test_objects <= 0;
  const int repeats = loo || by_group ? 1 : std::max(1, cv.repeats);
  // Every outer fold's test objects, repeat by repeat.
  std::vector<std::set<int>> tests;
  std::vector<int> repeat_of;
  for (int r = 0; r < repeats; ++r) {
    std::vector<int> order = objects;
    if (!loo) {
      std::mt19937_64 rng(cv.seed + static_cast<uint64_t>(r));
      std::shuffle(order.begin(), order.end(), rng);
    }
    if (by_group) {
      for (const std::set<int>& g : cv.groups) {
        std::set<int> t;
        for (int o : objects)
          if (g.count(o)) t.insert(o);
        if (!t.empty()) tests.push_back(std::move(t)), repeat_of.push_back(r);
      }
    } else if (loo) {
      for (int o : order) tests.push_back({o}), repeat_of.push_back(r);
    } else if (cv.test_objects > 0) {
      const int k = std::min<int>(cv.test_objects, static_cast<int>(order.size()) - 1);
      tests.emplace_back(order.begin(), order.begin() + k);
      repeat_of.push_back(r);
    } else {
      for (int f = 0; f < cv.folds; ++f) {
        std::set<int> t;
        for (size_t i = 0; i < order.size(); ++i)
          if (static_cast<int>(i % cv.folds) == f) t.insert(order[i]);
        tests.push_back(std::move(t));
        repeat_of.push_back(r);
      }
    }
  }
  const std::set<std::string> names = Predicates(train_labels, test_labels);
  const int rule = std::max(1, cv.min_train_per_class);
  std::vector<FoldResult> results(tests.size());
  gda::ParallelFor(static_cast<int>(tests.size()), cv.threads, [&](int i) {
    std::set<int> train_objects;
    for (int o : objects)
      if (!tests[i].count(o)) train_objects.insert(o);
    // Conversation votes may name objects the scored labels lack; never a test object.
    for (int o : train_labels.Objects())
      if (!tests[i].count(o) && !std::binary_search(objects.begin(), objects.end(), o)) train_objects.insert(o);
    LabelSet train = train_labels.Restrict(train_objects);
    LabelSet test = test_labels.Restrict(tests[i]);
    ConceptModelOptions fold_options = options;
    FoldResult& out = results[i];
    if (!cv.candidates.empty()) {
      CrossValidationOptions inner;
      inner.folds = cv.inner_folds;
      inner.repeats = cv.inner_repeats;
      inner.min_train_per_class = cv.min_train_per_class;
      inner.seed = cv.seed * 1000003u + static_cast<uint64_t>(i);
      LabelSet inner_test = test_labels.Restrict(train_objects);
      out.chosen = SelectByCrossValidation(cache, train, inner_test, cv.candidates, inner, &out.inner_auc);
      fold_options = cv.candidates[out.chosen];
    }
    for (const std::string& p : names) {
      const auto& tr = VotesOf(train, p);
      const auto& te = VotesOf(test, p);
      if (te.empty()) continue;
      auto [pos, neg] = TrainClasses(cache, tr, fold_options);
      if (pos < rule || neg < rule) continue;
      out.scored[p] = ScoreModel(TrainOn(cache, tr, fold_options), te);
    }
  });

  std::map<std::string, Accumulator> acc;
  for (const std::string& p : names) {
    Accumulator& a = acc[p];
    a.score.train_pos = Count(VotesOf(train_labels, p), 1);
    a.score.train_neg = Count(VotesOf(train_labels, p), -1);
    a.score.test_pos = Count(VotesOf(test_labels, p), 1);
    a.score.test_neg = Count(VotesOf(test_labels, p), -1);
  }
  EvaluationReport report;
  for (int r = 0; r < repeats; ++r) {
    // Per predicate: this repeat's metrics (per fold, or once over the pooled folds).
    std::map<std::string, std::vector<std::array<double, 3>>> in_repeat;
    std::map<std::string, Scored> pooled;
    for (size_t i = 0; i < tests.size(); ++i) {
      if (repeat_of[i] != r) continue;
      for (const auto& [p, s] : results[i].scored) {
        if (loo) {
          Scored& all = pooled[p];
          all.conf.insert(all.conf.end(), s.conf.begin(), s.conf.end());
          all.truth.insert(all.truth.end(), s.truth.begin(), s.truth.end());
        } else if (s.BothClasses()) {
          std::array<double, 3> m;
          s.Metrics(&m[0], &m[1], &m[2]);
          in_repeat[p].push_back(m);
        }
      }
    }
    for (const auto& [p, s] : pooled) {
      if (!s.BothClasses()) continue;
      std::array<double, 3> m;
      s.Metrics(&m[0], &m[1], &m[2]);
      in_repeat[p].push_back(m);
    }
    double repeat_sum = 0;
    for (const auto& [p, ms] : in_repeat) {
      Accumulator& a = acc[p];
      double mean = 0;
      for (const auto& m : ms) {
        a.auc += m[0], a.f1 += m[1], a.kappa += m[2];
        a.score.folds += 1;
        mean += m[0] / ms.size();
      }
      repeat_sum += mean;
    }
    if (!in_repeat.empty()) report.repeat_auc.push_back(repeat_sum / in_repeat.size());
  }
  EvaluationReport finished = Finish(acc);
  finished.repeat_auc = std::move(report.repeat_auc);
  if (finished.repeat_auc.size() > 1) {
    double m = 0, v = 0;
    for (double x : finished.repeat_auc) m += x / finished.repeat_auc.size();
    for (double x : finished.repeat_auc) v += (x - m) * (x - m) / (finished.repeat_auc.size() - 1);
    finished.repeat_auc_sd = std::sqrt(v);
  }
  if (!cv.candidates.empty()) {
    finished.chosen.assign(cv.candidates.size(), 0);
    for (const FoldResult& f : results) {
      ++finished.chosen[f.chosen];
      finished.inner_auc += f.inner_auc / results.size();
    }
  }
  return finished;
}

std::vector<Candidate> SelectionCandidates(const ConceptModelOptions& base) {
  std::vector<Candidate> out;
  auto add = [&](Combination comb, Kernel kernel, Classifier classifier, double gain, int ridge) {
    Candidate c{"", base};
    c.options.classifier = classifier;
    c.options.kernel = kernel;
    c.options.combination = comb;
    c.options.weighting = ContextWeighting::kPairBoost;
    c.options.boost_gain = gain;
    c.options.boost_threshold = 0.8;
    c.options.ridges.clear();
    c.options.ridge = 1.0;
    if (ridge == 3) c.options.ridges = {0.3, 1.0, 3.0, 10.0};
    else c.options.ridge = ridge == 0 ? 0.3 : ridge == 1 ? 1.0 : 3.0;
    char buf[160];
    std::snprintf(buf, sizeof buf, "%s%s%s %s %s", comb == Combination::kAverageRanks ? "ranks" : "scores",
                  kernel == Kernel::kRbf ? " rbf" : kernel == Kernel::kMixed ? " mixed" : "", classifier == Classifier::kTrialRidge ? " trials" : "",
                  gain == 0 ? "uniform" : ("boost" + std::to_string(static_cast<int>(gain)) + "/0.8").c_str(),
                  ridge == 3 ? "ridges{0.3,1,3,10}" : (ridge == 0 ? "ridge0.3" : ridge == 1 ? "ridge1" : "ridge3"));
    c.name = buf;
    out.push_back(c);
  };
  const Classifier krr = Classifier::kKernelRidge;
  for (double gain : {0.0, 1.0, 2.0, 5.0})
    for (int ridge = 0; ridge < 4; ++ridge) add(Combination::kAverageScores, Kernel::kLinear, krr, gain, ridge);
  for (double gain : {0.0, 2.0}) {
    add(Combination::kAverageRanks, Kernel::kLinear, krr, gain, 1);
    add(Combination::kAverageScores, Kernel::kRbf, krr, gain, 1);
    add(Combination::kAverageScores, Kernel::kMixed, krr, gain, 1);
    add(Combination::kAverageScores, Kernel::kMixed, krr, gain, 3);
  }
  add(Combination::kAverageScores, Kernel::kLinear, Classifier::kTrialRidge, 0.0, 1);
  return out;
}

int SelectByCrossValidation(const ContextCache& cache, const LabelSet& train_labels, const LabelSet& test_labels,
                            const std::vector<ConceptModelOptions>& candidates, const CrossValidationOptions& cv,
                            double* auc) {
  CrossValidationOptions plain = cv;
  plain.candidates.clear();
  plain.threads = 1;
  int best = 0;
  double best_auc = -1;
  for (size_t i = 0; i < candidates.size(); ++i) {
    double a = CrossValidate(cache, train_labels, test_labels, candidates[i], plain).mean_auc;
    if (a > best_auc + 1e-12) best_auc = a, best = static_cast<int>(i);
  }
  if (auc) *auc = best_auc;
  return best;
}

int SelectByCrossValidation(const ContextCache& cache, const LabelSet& labels,
                            const std::vector<ConceptModelOptions>& candidates, const CrossValidationOptions& cv) {
  return SelectByCrossValidation(cache, labels, labels, candidates, cv);
}

}  // namespace gda::perception
