// Prints the parser's figures (issue 3):
//   seed      training accuracy on the 44 seed pairs after 10 epochs
//   loo       leave-one-out exact match over the 44 seed pairs
//   latency   p50/p99 parse time of 12-token commands, seed lexicon plus a
//             few hundred induced entries
//   train600  wall time of 10 epochs over 600 pairs
// Usage: gda_parser_bench [seed|loo|latency|train600|all] [--data DIR] [--no-deadline]
// --no-deadline lifts the per-parse time bound, so that a run under valgrind
// does the same work as a native one (instruction counts compare builds).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <memory>
#include <string>
#include <vector>

#include "agent/parser/cky_parser.h"
#include "agent/parser/parser_model.h"
#include "agent/parser/perceptron_trainer.h"
#include "agent/parser/similarity_index.h"
#include "agent/parser/training_pairs.h"
#include "agent/parser/wordnet_vectors.h"
#include "agent/semantics/term_reader.h"
#include "synthetic_pairs.h"

using namespace gda;
using namespace gda::parser;
using namespace gda::bench;

namespace {

using Clock = std::chrono::steady_clock;
double Seconds(Clock::time_point since) { return std::chrono::duration<double>(Clock::now() - since).count(); }

std::string g_data = GDA_SOURCE_DIR "/data";
std::shared_ptr<const WordVectors> g_vectors;
ParseOptions g_parse;  // per-parse options; see --no-deadline

bool TopIsGold(CkyParser& parser, const TrainingPair& p) {
  auto r = parser.Parse(p.utterance, g_parse);
  if (!r.ok() || (*r)->parses().empty()) return false;
  ParseResult& res = **r;
  auto gold = semantics::ReadTerm(&res.pool(), p.form);
  return gold.ok() && res.parses()[0].canonical == res.pool().Canonical(*gold) &&
         res.CategoryString(res.parses()[0]) == p.category;
}

struct Trained {
  ParserModel model;
  std::unique_ptr<SimilarityIndex> sim;
  std::unique_ptr<CkyParser> parser;
  std::vector<EpochStats> stats;
};

Trained Train(const std::vector<TrainingPair>& pairs, int epochs) {
  Trained t;
  t.model = ParserModel::LoadSeed(g_data).value();
  // As the Initial agent: training sees only known words, parsing borrows.
  t.parser = std::make_unique<CkyParser>(t.model.lexicon.get(), &t.model.weights);
  TrainOptions opt;
  opt.epochs = epochs;
  opt.parse.max_millis = g_parse.max_millis;
  PerceptronTrainer trainer(t.parser.get(), opt);
  auto stats = trainer.Train(pairs, &t.model.weights);
  if (!stats.ok()) {
    std::fprintf(stderr, "training failed: %s\n", stats.status().message().c_str());
    std::exit(1);
  }
  t.stats = *stats;
  t.parser->set_weights(&t.model.weights);
  if (g_vectors) {
    t.sim = std::make_unique<SimilarityIndex>(g_vectors, t.model.lexicon->BorrowableWords());
    t.parser->set_similarity(t.sim.get());
  }
  return t;
}

std::vector<TrainingPair> SeedPairs() {
  auto pairs = LoadTrainingPairs(g_data + "/parsing/parser_init_commands.txt");
  if (!pairs.ok()) {
    std::fprintf(stderr, "%s\n", pairs.status().message().c_str());
    std::exit(1);
  }
  return *pairs;
}

void SeedAccuracy() {
  std::vector<TrainingPair> pairs = SeedPairs();
  auto start = Clock::now();
  Trained t = Train(pairs, 10);
  double secs = Seconds(start);
  int ok = 0;
  for (const TrainingPair& p : pairs) ok += TopIsGold(*t.parser, p);
  std::printf("seed-pair training accuracy: %d/%zu = %.1f%% (10 epochs, %.2f s, %zu induced entries)\n", ok,
              pairs.size(), 100.0 * ok / pairs.size(), secs, t.model.lexicon->CountSource(EntrySource::kInduced));
}

void LeaveOneOut() {
  std::vector<TrainingPair> pairs = SeedPairs();
  int ok = 0;
  auto start = Clock::now();
  for (size_t i = 0; i < pairs.size(); ++i) {
    std::vector<TrainingPair> rest;
    for (size_t j = 0; j < pairs.size(); ++j) {
      if (j != i) rest.push_back(pairs[j]);
    }
    Trained t = Train(rest, 10);
    bool hit = TopIsGold(*t.parser, pairs[i]);
    ok += hit;
    std::printf("  %s %s\n", hit ? "ok  " : "miss", pairs[i].utterance.c_str());
  }
  std::printf("leave-one-out exact match over the seed pairs: %d/%zu = %.1f%% (%.1f s)\n", ok, pairs.size(),
              100.0 * ok / pairs.size(), Seconds(start));
}

void Latency() {
  // Seed lexicon plus entries induced from synthetic pairs with unseen
  // synonyms; then padded with induced-style entries for words that the
  // test commands never use, to reach a few hundred induced entries.
  std::vector<TrainingPair> train = SyntheticPairs(600, 11);
  std::vector<TrainingPair> seed = SeedPairs();
  train.insert(train.end(), seed.begin(), seed.end());
  Trained t = Train(train, 3);
  Lexicon& lex = *t.model.lexicon;
  size_t induced = lex.CountSource(EntrySource::kInduced);
  for (int k = 0; induced < 300; ++k) {
    const LexicalEntry& src = lex.entry(static_cast<size_t>(k) % 140);
    LexicalEntry e = src;
    e.tokens = {"unused" + std::to_string(k)};
    e.key = 0;
    e.source = EntrySource::kInduced;
    lex.Add(std::move(e));
    induced = lex.CountSource(EntrySource::kInduced);
  }
  std::vector<std::string> commands = SyntheticCommands(300, 12, 99);
  std::vector<double> ms;
  std::vector<std::pair<double, std::string>> slow;
  int parsed = 0;
  for (int rep = 0; rep < 2; ++rep) {  // first pass warms caches
    ms.clear();
    for (const std::string& c : commands) {
      auto start = Clock::now();
      auto r = t.parser->Parse(c, g_parse);
      ms.push_back(Seconds(start) * 1000);
      if (rep == 1 && r.ok() && !(*r)->parses().empty()) ++parsed;
      if (rep == 1 && r.ok()) slow.emplace_back(ms.back(), c + " [work " + std::to_string((*r)->work()) + "]");
    }
  }
  std::sort(ms.begin(), ms.end());
  std::sort(slow.rbegin(), slow.rend());
  for (size_t i = 0; i < 3 && i < slow.size(); ++i) std::printf("  slowest: %.3f ms  %s\n", slow[i].first, slow[i].second.c_str());
  auto pct = [&](double q) { return ms[std::min(ms.size() - 1, static_cast<size_t>(q * ms.size()))]; };
  std::printf("parse latency, %zu commands of 12 tokens, lexicon %zu entries (%zu induced)%s: p50 %.3f ms, p90 %.3f ms, "
              "p99 %.3f ms, max %.3f ms; %d/%zu with a parse\n",
              ms.size(), lex.entries().size(), induced, g_vectors ? ", word vectors on" : "", pct(0.5), pct(0.9),
              pct(0.99), ms.back(), parsed, commands.size());
}

void Train600() {
  std::vector<TrainingPair> pairs = SyntheticPairs(600, 5);
  auto start = Clock::now();
  Trained t = Train(pairs, 10);
  double secs = Seconds(start);
  std::vector<TrainingPair> held = SyntheticPairs(200, 6);
  int ok = 0;
  for (const TrainingPair& p : held) ok += TopIsGold(*t.parser, p);
  std::printf("10 epochs over 600 pairs: %.2f s (per epoch:", secs);
  for (const EpochStats& s : t.stats) std::printf(" %.2f", s.seconds);
  std::printf("); last epoch %d/%d correct before update; %zu induced entries; held-out synthetic exact match %d/%zu\n",
              t.stats.back().correct, t.stats.back().examples, t.model.lexicon->CountSource(EntrySource::kInduced), ok,
              held.size());
}

}  // namespace

int main(int argc, char** argv) {
  std::string what = "all";
  bool vectors = true;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--data") && i + 1 < argc) {
      g_data = argv[++i];
    } else if (!std::strcmp(argv[i], "--no-deadline")) {
      g_parse.max_millis = 1e12;
    } else if (!std::strcmp(argv[i], "--no-vectors")) {
      vectors = false;
    } else {
      what = argv[i];
    }
  }
  if (vectors) {
    auto v = LoadDefaultWordVectors(g_data);
    if (v.ok()) g_vectors = std::make_shared<WordVectors>(std::move(*v));
  }
  if (what == "seed" || what == "all") SeedAccuracy();
  if (what == "loo" || what == "all") LeaveOneOut();
  if (what == "latency" || what == "all") Latency();
  if (what == "train600" || what == "all") Train600();
  return 0;
}
