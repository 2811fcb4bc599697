// Prints the figures behind the concept models' defaults: every candidate of
// the nested selection scored by plain cross-validation over objects (for
// reference only: choosing by this table would be selection on the test
// folds), then the nested estimate (each outer fold picks its candidate by an
// inner CV on its own training objects), with the inner score of the chosen
// candidates and the optimism (inner - outer), under three protocols:
// 3-fold x R, random 16/8 object splits x R, and leave-one-object-out.
//   selection_bench [--repeats R] [--splits S] [--threads T] [--votes FILE] [--min-train N]
//                   [--protocols kfold,split,loo] [--no-candidates] [--no-nested] [--paper]
// --votes FILE trains on those votes (e.g. conversation_votes_icra2019.csv)
// and scores against the gold annotations of the held-out objects.
#include <atomic>
#include <chrono>
#include <thread>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "agent/util/parallel.h"
#include "agent/perception/concept_store.h"
#include "agent/perception/context_cache.h"
#include "agent/perception/evaluation.h"
#include "agent/perception/label_set.h"
#include "agent/util/strings.h"
#include "agent/world/world.h"

using namespace gda;
using namespace gda::perception;

int main(int argc, char** argv) {
  int repeats = 10, splits = 30, threads = 2, min_train = 3;
  std::string votes_path, grid_filter;
  std::vector<VoteTarget> vote_targets = {VoteTarget::kMajority, VoteTarget::kMargin, VoteTarget::kSoft,
                                          VoteTarget::kRelative, VoteTarget::kRelativeSoft};
  std::vector<std::string> protocols = {"kfold", "split", "loo"};
  bool candidates_table = true, nested = true, paper = false, table = false, final_pick = false;
  int inner_repeats = 2;
  bool prior = false;
  std::vector<std::string> only;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--repeats") repeats = std::atoi(next().c_str());
    else if (a == "--splits") splits = std::atoi(next().c_str());
    else if (a == "--threads") threads = std::atoi(next().c_str());
    else if (a == "--votes") votes_path = next();
    else if (a == "--min-train") min_train = std::atoi(next().c_str());
    else if (a == "--protocols") protocols = Split(next(), ',');
    else if (a == "--no-candidates") candidates_table = false;
    else if (a == "--no-nested") nested = false;
    else if (a == "--paper") paper = true;
    else if (a == "--table") table = true;
    else if (a == "--final") final_pick = true;
    else if (a == "--prior-threshold") prior = true;  // every candidate with ConceptModelOptions::prior_threshold  // run the inner selection on all objects: what the defaults are
    else if (a == "--inner-repeats") inner_repeats = std::atoi(next().c_str());  // per-predicate AUC of every candidate
    else if (a == "--predicates") only = Split(next(), ',');  // train on these predicates only
    else if (a == "--grid") grid_filter = next();  // keep the candidates whose name contains this
    else if (a == "--targets") {
      vote_targets.clear();
      for (const std::string& t : Split(next(), ','))
        for (VoteTarget v : {VoteTarget::kMajority, VoteTarget::kMargin, VoteTarget::kSoft, VoteTarget::kRelative,
                             VoteTarget::kRelativeSoft})
          if (ToString(v) == t) vote_targets.push_back(v);
    }
    else { std::fprintf(stderr, "unknown flag %s\n", a.c_str()); return 2; }
  }
  auto world = world::World::Load(world::WorldPaths::Default());
  if (!world.ok()) { std::fprintf(stderr, "%s\n", world.status().message().c_str()); return 1; }
  auto cache = ContextCache::Build(world->objects(), Method::Ours().cache);
  if (!cache.ok()) { std::fprintf(stderr, "%s\n", cache.status().message().c_str()); return 1; }
  LabelSet gold = LabelSet::FromAnnotations(world->annotations());
  LabelSet train = gold;
  if (!votes_path.empty()) {
    auto v = LoadLabelFile(votes_path, world->objects());
    if (!v.ok()) { std::fprintf(stderr, "%s\n", v.status().message().c_str()); return 1; }
    train = *v;
  }
  if (!only.empty()) {
    LabelSet kept;
    for (const std::string& p : only)
      if (train.votes.count(p)) kept.votes[p] = train.votes.at(p);
    train = kept;
  }
  std::vector<Candidate> grid = SelectionCandidates(Method::Ours().model);
  if (!grid_filter.empty()) {
    std::vector<Candidate> kept;
    for (const Candidate& c : grid)
      if (c.name.find(grid_filter) != std::string::npos) kept.push_back(c);
    grid = kept;
  }
  if (!votes_path.empty()) {
    // With votes, how they become targets is a choice too.
    std::vector<Candidate> more;
    for (const Candidate& c : grid)
      for (VoteTarget t : vote_targets) {
        Candidate d = c;
        d.options.vote_target = t;
        d.name += " " + ToString(t);
        more.push_back(d);
      }
    grid = more;
  }
  if (prior)
    for (Candidate& c : grid) c.options.prior_threshold = true, c.name += " prior";
  std::vector<ConceptModelOptions> options;
  for (const Candidate& c : grid) options.push_back(c.options);
  std::printf("train labels: %s; scored: gold annotations; %zu candidates; rule >= %d of each class in training\n",
              votes_path.empty() ? "gold annotations" : votes_path.c_str(), grid.size(), min_train);
  if (final_pick) {
    // The selection the nested estimate measures, run once on every labelled
    // object: its pick is what Method::Ours() should be.
    CrossValidationOptions inner;
    inner.folds = 3;
    inner.repeats = inner_repeats;
    inner.min_train_per_class = min_train;
    inner.seed = 77;
    std::printf("\n== selection on all objects: inner 3-fold x %d ==\n", inner_repeats);
    std::vector<double> scores(grid.size());
    gda::ParallelFor(static_cast<int>(grid.size()), threads, [&](int i) {
      scores[i] = CrossValidate(*cache, train, gold, grid[i].options, inner).mean_auc;
    });
    size_t best = 0;
    for (size_t i = 0; i < grid.size(); ++i) {
      std::printf("%-44s inner auc %.4f\n", grid[i].name.c_str(), scores[i]);
      if (scores[i] > scores[best] + 1e-12) best = i;
    }
    std::printf("PICK %s (%.4f)\n", grid[best].name.c_str(), scores[best]);
  }
  for (const std::string& proto : protocols) {
    CrossValidationOptions cv;
    cv.threads = threads;
    cv.min_train_per_class = min_train;
    if (proto == "kfold") cv.folds = 3, cv.repeats = repeats;
    else if (proto == "split") cv.test_objects = 8, cv.repeats = splits;
    else if (proto == "loo") cv.folds = 0;
    else if (proto == "groups")
      for (const char* g : {"train1", "train2", "train3"}) {
        std::vector<int> in = world->objects().InSplit(g);
        cv.groups.emplace_back(in.begin(), in.end());
      }
    else { std::fprintf(stderr, "unknown protocol %s\n", proto.c_str()); return 2; }
    std::string label = proto == "kfold" ? "3-fold x " + std::to_string(repeats)
                        : proto == "split" ? "16/8 splits x " + std::to_string(splits)
                        : proto == "groups" ? "leave one object group out (train1/2/3)" : "leave-one-object-out pooled";
    std::printf("\n== %s ==\n", label.c_str());
    auto t0 = std::chrono::steady_clock::now();
    if (paper) {
      auto paper_cache = ContextCache::Build(world->objects(), Method::Paper().cache);
      EvaluationReport r = CrossValidate(*paper_cache, train, gold, Method::Paper().model, cv);
      std::printf("%-44s auc %.4f sd %.4f f1 %.3f kappa %.3f n=%d\n", "paper's method", r.mean_auc, r.repeat_auc_sd,
                  r.mean_f1, r.mean_kappa, r.counted);
    }
    if (candidates_table) {
      for (const Candidate& c : grid) {
        EvaluationReport r = CrossValidate(*cache, train, gold, c.options, cv);
        std::printf("%-44s auc %.4f sd %.4f f1 %.3f kappa %.3f n=%d", c.name.c_str(), r.mean_auc, r.repeat_auc_sd,
                    r.mean_f1, r.mean_kappa, r.counted);
        // By group: each group's own figure (trained on the other two).
        for (const std::set<int>& g : cv.groups) {
          CrossValidationOptions one = cv;
          one.groups = {g};
          std::printf(" %.3f", CrossValidate(*cache, train, gold, c.options, one).mean_auc);
        }
        std::printf("\n");
        if (table) {
          for (const PredicateScore& s : r.predicates)
            if (s.counted) std::printf("  %s=%.2f", s.predicate.c_str(), s.auc);
          std::printf("\n");
        }
        std::fflush(stdout);
      }
    }
    if (nested) {
      cv.candidates = options;
      cv.inner_repeats = inner_repeats;
      EvaluationReport r = CrossValidate(*cache, train, gold, Method::Ours().model, cv);
      std::printf("NESTED outer auc %.4f sd %.4f f1 %.3f kappa %.3f n=%d | inner (selected) %.4f | optimism %+.4f\n",
                  r.mean_auc, r.repeat_auc_sd, r.mean_f1, r.mean_kappa, r.counted, r.inner_auc, r.optimism());
      std::printf("chosen:");
      for (size_t i = 0; i < r.chosen.size(); ++i)
        if (r.chosen[i]) std::printf(" [%s]=%d", grid[i].name.c_str(), r.chosen[i]);
      std::printf("\n");
    }
    std::printf("(%.1f s)\n", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    std::fflush(stdout);
  }
  return 0;
}
