#include "agent/parser/perceptron_trainer.h"

#include <algorithm>
#include <chrono>
#include <numeric>
#include <random>

#include "agent/parser/tokenizer.h"
#include "agent/semantics/term_reader.h"

namespace gda::parser {

using semantics::TermId;

LatentExample LatentExample::FromForms(std::string utterance, std::vector<std::pair<std::string, std::string>> forms) {
  LatentExample ex;
  ex.utterance = std::move(utterance);
  ex.accept = [forms = std::move(forms)](ParseResult& res, const Parse& p) {
    for (const auto& [cat, form] : forms) {
      if (res.CategoryString(p) != cat) continue;
      Result<TermId> t = semantics::ReadTerm(&res.pool(), form);
      if (t.ok() && res.pool().Canonical(*t) == p.canonical) return true;
    }
    return false;
  };
  return ex;
}

PerceptronTrainer::PerceptronTrainer(CkyParser* parser, TrainOptions options)
    : parser_(parser), options_(std::move(options)) {}

namespace {

// Finds the best analysis of `res` in category `cat` equal to `goal`.
const Parse* FindGold(const ParseResult& res, CategoryId cat, TermId goal) {
  for (const Parse& p : res.ranked()) {
    if (p.category == cat && p.canonical == goal) return &p;
  }
  return nullptr;
}

}  // namespace

Status PerceptronTrainer::StepGold(const TrainingPair& pair, Weights* w, EpochStats* stats) {
  Lexicon& lex = parser_->lexicon();
  std::vector<std::string> tokens = Tokenize(pair.utterance);
  Result<CategoryId> cat = lex.categories().Parse(pair.category);
  if (!cat.ok()) return cat.status();
  ++stats->examples;

  FeatureVector predicted;
  {
    Result<std::unique_ptr<ParseResult>> r = parser_->ParseTokens(tokens, options_.parse);
    if (!r.ok()) return r.status();
    ParseResult& res = **r;
    Result<TermId> gold = semantics::ReadTerm(&res.pool(), pair.form);
    if (!gold.ok()) return Status::InvalidArgument("gold form of '" + pair.utterance + "': " + gold.status().message());
    TermId goal = res.pool().Canonical(*gold);
    if (!res.parses().empty()) {
      const Parse& top = res.parses()[0];
      if (top.category == *cat && top.canonical == goal) {
        ++stats->correct;
        return Status::Ok();
      }
      predicted = res.Features(top);
    }
  }
  // Find the gold derivation in a chart restricted to the gold constants.
  Result<TermId> gold_base = semantics::ReadTerm(&lex.pool(), pair.form);
  if (!gold_base.ok()) return gold_base.status();
  std::vector<semantics::ConstId> allowed;
  lex.pool().CollectConstants(*gold_base, &allowed);
  std::sort(allowed.begin(), allowed.end());
  ParseOptions constrained = options_.parse;
  constrained.allowed_constants = &allowed;
  constrained.cell_beam = options_.constrained_beam;
  constrained.k = 1 << 20;
  for (int attempt = 0; attempt < 2; ++attempt) {
    {
      Result<std::unique_ptr<ParseResult>> r = parser_->ParseTokens(tokens, constrained);
      if (!r.ok()) return r.status();
      ParseResult& res = **r;
      TermId goal = res.pool().Canonical(*semantics::ReadTerm(&res.pool(), pair.form));
      if (const Parse* g = FindGold(res, *cat, goal)) {
        w->Update(res.Features(*g), predicted, options_.rate);
        ++stats->updates;
        return Status::Ok();
      }
    }
    if (attempt == 1 || !options_.induce) break;
    LexiconInducer inducer(parser_, options_.induction, constrained);
    Result<std::vector<LexicalEntry>> entries = inducer.Induce(tokens, pair.category, pair.form);
    if (!entries.ok()) return entries.status();
    if (entries->empty()) break;
    for (LexicalEntry& e : *entries) {
      e.source = EntrySource::kInduced;
      lex.Add(std::move(e));
      ++stats->induced;
    }
  }
  ++stats->unreachable;
  return Status::Ok();
}

Status PerceptronTrainer::StepLatent(const LatentExample& ex, Weights* w, EpochStats* stats) {
  ++stats->examples;
  ParseOptions wide = options_.parse;
  wide.k = 1 << 20;
  Result<std::unique_ptr<ParseResult>> r = parser_->Parse(ex.utterance, wide);
  if (!r.ok()) return r.status();
  ParseResult& res = **r;
  if (res.ranked().empty()) {
    ++stats->unreachable;
    return Status::Ok();
  }
  const Parse& top = res.ranked()[0];
  if (ex.accept(res, top)) {
    ++stats->correct;
    return Status::Ok();
  }
  for (const Parse& p : res.ranked()) {
    if (ex.accept(res, p)) {
      w->Update(res.Features(p), res.Features(top), options_.rate);
      ++stats->updates;
      return Status::Ok();
    }
  }
  ++stats->unreachable;
  return Status::Ok();
}

Result<std::vector<EpochStats>> PerceptronTrainer::RunEpochs(
    size_t n, const std::function<Status(size_t, Weights*, EpochStats*)>& step, Weights* weights) {
  std::vector<EpochStats> out;
  std::vector<size_t> order(n);
  std::iota(order.begin(), order.end(), 0);
  std::mt19937_64 rng(options_.seed);
  const Weights* saved = &parser_->weights();
  parser_->set_weights(weights);
  for (int epoch = 0; epoch < options_.epochs; ++epoch) {
    auto start = std::chrono::steady_clock::now();
    if (options_.shuffle) std::shuffle(order.begin(), order.end(), rng);
    EpochStats stats;
    for (size_t i : order) {
      Status s = step(i, weights, &stats);
      weights->Tick();
      if (!s.ok()) {
        parser_->set_weights(saved);
        return s;
      }
    }
    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.push_back(stats);
  }
  *weights = weights->Averaged();
  parser_->set_weights(saved);
  return out;
}

Result<std::vector<EpochStats>> PerceptronTrainer::Train(const std::vector<TrainingPair>& pairs, Weights* weights) {
  return RunEpochs(
      pairs.size(), [&](size_t i, Weights* w, EpochStats* stats) { return StepGold(pairs[i], w, stats); }, weights);
}

Result<std::vector<EpochStats>> PerceptronTrainer::TrainLatent(const std::vector<LatentExample>& examples,
                                                               Weights* weights) {
  return RunEpochs(
      examples.size(), [&](size_t i, Weights* w, EpochStats* stats) { return StepLatent(examples[i], w, stats); },
      weights);
}

}  // namespace gda::parser
