// The latent-parse search: for each utterance / denotation pair, the k best
// parses under the current parser (unknown words borrowing from similar ones),
// each grounded; parses of the pair's category whose groundings name the
// pair's denotation near the top, with no other room or person as near it,
// are kept (ties over objects are the concept models' and count; a form that
// leaves two pods as likely skipped the worker's "top left"), and the one with the best
// parse score + log(1 + grounding confidence) becomes an utterance / logical
// form training pair; failing that, a form is assembled from the denotation
// (see LatentSearchOptions::construct). A role answer that is a command ("go
// to office B") counts when it parses to the confirmed task, and never as the
// role's value with its verb left out. Runs on several threads, each with its own copy of the
// lexicon (a parse interns categories) and knowledge base.
#ifndef GDA_AGENT_LEARNING_LATENT_SEARCH_H_
#define GDA_AGENT_LEARNING_LATENT_SEARCH_H_

#include <functional>
#include <vector>

#include "agent/grounding/grounder.h"
#include "agent/learning/pair_induction.h"
#include "agent/parser/parser_model.h"
#include "agent/parser/perceptron_trainer.h"
#include "agent/parser/similarity_index.h"
#include "agent/world/office.h"

namespace gda::learning {

struct LatentSearchOptions {
  int k = 32;              // parses grounded per utterance
  int cell_beam = 16;      // items kept per span while searching
  double max_millis = 250;  // per utterance
  int threads = 2;
  // A grounding counts when its confidence is at least this share of the
  // best grounding's: ties from untrained concept words still count.
  double near_top = 0.5;
  // When no parse grounds to the denotation, assemble a gold form from it
  // (arguments from the chart's sub-spans, people's constants, rooms by owner
  // or type) and leave the words in between to lexicon induction.
  enum class Assemble { kNone, kAnswers, kAll };  // for no pair, role answers only, or commands too
  Assemble construct = Assemble::kAll;
};

struct LatentSearchStats {
  int searched = 0;
  int found = 0;        // pairs that found a parse grounding to their denotation
  int constructed = 0;  // pairs given an assembled form instead
  int no_parse = 0;   // utterances with no parse of the pair's category
  double seconds = 0;
};

// Everything a search thread needs to rebuild its own parser and grounder.
struct SearchWorld {
  const parser::Lexicon* lexicon = nullptr;  // copied per thread
  const parser::Weights* weights = nullptr;
  const parser::SimilarityIndex* similarity = nullptr;  // may be null: no borrowing
  const world::Office* office = nullptr;
  grounding::GroundingOptions grounding;
  grounding::ConceptConfidence concepts;  // must be safe to call from several threads
};

// found[i] is set for pairs[i] when a parse was found; out-of-order errors
// (a lexicon that cannot be copied) are returned as a Status.
Result<std::vector<std::optional<parser::TrainingPair>>> SearchLatentForms(const SearchWorld& world,
                                                                           const std::vector<GroundedPair>& pairs,
                                                                           const LatentSearchOptions& options,
                                                                           LatentSearchStats* stats);

}  // namespace gda::learning

#endif  // GDA_AGENT_LEARNING_LATENT_SEARCH_H_
