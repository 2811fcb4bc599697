// PerceptronTrainer learns parser weights (and new lexical entries) with an
// averaged structured perceptron: parse, and when the best analysis is not an
// acceptable one, move the weights toward the best acceptable derivation and
// away from the predicted one. Two entry points: gold utterance / form pairs
// (with lexicon induction when the gold form is out of reach), and latent
// examples whose acceptable forms are given as a set or a callback (e.g.
// forms whose grounding matches a task). Mutates the parser's lexicon; not
// thread-safe.
#ifndef GDA_AGENT_PARSER_PERCEPTRON_TRAINER_H_
#define GDA_AGENT_PARSER_PERCEPTRON_TRAINER_H_

#include <functional>
#include <string>
#include <vector>

#include "agent/parser/cky_parser.h"
#include "agent/parser/lexicon_inducer.h"
#include "agent/parser/weights.h"

namespace gda::parser {

struct TrainingPair {
  std::string utterance;
  std::string category = "M";
  std::string form;  // gold logical form in the lexicon's notation
  int line = 0;      // the form's line in its file, when read from one
};

// Decides whether a candidate analysis is acceptable; may inspect its form
// through result.pool() (e.g. ground it). Called from the training thread.
using AcceptFn = std::function<bool(ParseResult& result, const Parse& candidate)>;

struct LatentExample {
  std::string utterance;
  AcceptFn accept;
  // An example accepting any of these forms (category, notation).
  static LatentExample FromForms(std::string utterance, std::vector<std::pair<std::string, std::string>> forms);
};

struct TrainOptions {
  int epochs = 30;  // see SeedOptions::epochs
  float rate = 1.0f;
  bool induce = true;  // gold pairs only
  bool shuffle = true;
  uint64_t seed = 7;
  ParseOptions parse;
  // Gold training searches for the gold derivation in a chart restricted to
  // the gold constants, with this beam.
  int constrained_beam = 32;
  InductionOptions induction;
};

struct EpochStats {
  int examples = 0;
  int correct = 0;      // best analysis acceptable before the update
  int updates = 0;
  int unreachable = 0;  // no acceptable derivation found
  int induced = 0;      // entries added this epoch
  double seconds = 0;
};

class PerceptronTrainer {
 public:
  // `parser` supplies the lexicon (which gains induced entries) and the
  // similarity index; its weights are replaced while training.
  PerceptronTrainer(CkyParser* parser, TrainOptions options);

  // Trains `weights` in place (start from Weights::WithPriors()); on return
  // they are the averaged weights. Errors for malformed gold forms.
  Result<std::vector<EpochStats>> Train(const std::vector<TrainingPair>& pairs, Weights* weights);
  Result<std::vector<EpochStats>> TrainLatent(const std::vector<LatentExample>& examples, Weights* weights);

 private:
  // Epochs over n examples in shuffled order, `step` updating the weights;
  // the weights end averaged and the parser gets its own weights back.
  Result<std::vector<EpochStats>> RunEpochs(size_t n,
                                            const std::function<Status(size_t, Weights*, EpochStats*)>& step,
                                            Weights* weights);
  // One perceptron step on one gold pair, with induction when needed.
  Status StepGold(const TrainingPair& pair, Weights* w, EpochStats* stats);
  Status StepLatent(const LatentExample& ex, Weights* w, EpochStats* stats);

  CkyParser* parser_;
  TrainOptions options_;
};

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_PERCEPTRON_TRAINER_H_
