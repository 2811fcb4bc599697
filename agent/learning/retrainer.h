// Retraining between phases: a new agent from a base agent and finished
// conversations. Concept labels are summed as votes per (predicate, object),
// synonymy answers decided by vote, new words become predicates with lexical
// entries, and the concept models are retrained. Then (unless perception
// only, the paper's Trained*) rounds alternate a latent-parse search over the
// induced utterance / denotation pairs with one perceptron epoch (lexicon
// induction on) over the seed pairs plus the pairs that found a parse; the
// round kept is the one best on a validation slice held out by worker (a
// whole retrained parser also has to win a sign test there). The agent
// returned has the validated parser and concept models learnt from every
// worker, or, with a refit, both learnt from every worker.
#ifndef GDA_AGENT_LEARNING_RETRAINER_H_
#define GDA_AGENT_LEARNING_RETRAINER_H_

#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "agent/dialog/agent_model.h"
#include "agent/learning/conversation.h"
#include "agent/learning/latent_search.h"
#include "agent/learning/pair_induction.h"
#include "agent/learning/validation.h"
#include "agent/learning/word_concepts.h"

namespace gda::learning {

// Round 1's latent-parse search, split over machines (the original ran one
// HTCondor job per pair): shard `shard` of `shards` searches the pairs whose
// index modulo `shards` is `shard`, against the base parser as round 1 sees it.
// `inputs` fingerprints the run (base, pairs, seed, split, search options) so a
// merge refuses partials of another run.
struct PartialSearch {
  int shard = 0, shards = 1;
  int pairs = 0;       // pairs of the whole run
  std::string inputs;  // 64 hex digits
  std::vector<std::pair<int, parser::TrainingPair>> found;  // pair index -> form found (or assembled)
  LatentSearchStats stats;                                  // over this shard's pairs
};

struct RetrainOptions {
  bool parser = true;             // false: concepts only, the parser untouched (Trained*)
  int epochs = 10;                // rounds of search + one perceptron epoch
  double validation_share = 0.2;  // of workers held out for choosing the round and for the gate
  uint64_t seed = 1;              // the validation split and the example order
  // After choosing the round, retrain on every worker for that many rounds.
  // Off by default: a refit is never validated, and one perceptron epoch over
  // other data can end far from the model that was.
  bool refit = false;
  // Without a refit: the returned agent's concept models (votes, synonyms, new
  // words, descriptions) learnt from every worker, the validated parser kept.
  // The concept method has no setting chosen on the validation slice, so those
  // workers' answers are only more evidence: by object group on the ICRA
  // votes, 80 % of the workers gave AUC 0.640 (sd 0.026 over six draws), all
  // of them 0.645. The validation figures stay those of the validated agent.
  // false: the concept models learnt from the training workers only.
  bool concepts_from_every_worker = true;
  // With the concepts learnt from every worker: an induced word whose entries
  // name only properties of items (aspirin :- N : bean) and an unknown word
  // workers used for one object beyond chance ("wipes") become concepts of
  // their own, learnt from the descriptions (word_concepts.h). false: the
  // induced entries as found, unknown words unknown.
  bool word_concepts = true;
  // Phases whose concept votes the base snapshot already holds (its own
  // ancestry): their votes are not counted twice; their dialogs still give
  // parser pairs.
  std::set<std::string> labels_already_learnt;
  // When set, how the concept models turn vote counts into targets (else the
  // base snapshot's own option); see perception::VoteTarget.
  std::optional<perception::VoteTarget> vote_target;
  LatentSearchOptions search;
  // Content constants a lexical entry induced from workers' commands may hold
  // (InductionOptions::max_entry_constants): one word, one meaning.
  int max_entry_constants = 1;
  // When set: every shard's round-1 search (one PartialSearch per shard, all of
  // one run), used instead of searching round 1 here; the result is the same
  // snapshot as the one-machine run. Later rounds search here.
  const std::vector<PartialSearch>* first_round = nullptr;
  // Called as work advances: stage ("concepts", "search", "train", "validate"), done, total.
  std::function<void(const std::string& stage, int done, int total)> progress;
};

struct RoundFigures {
  int round = 0;
  int pairs_found = 0;
  int induced_entries = 0;  // lexicon entries added by that round's epoch
  ValidationFigures validation;
  ValidationFigures new_words_validation;  // the base parser plus only this round's entries for new words
  // Against the parser chosen before this round: held-out items read better
  // and worse, and the one-sided sign test's p (what replacing it needs).
  SignTest against_chosen;
};

struct RetrainReport {
  int dialogs = 0, succeeded = 0, workers = 0, validation_workers = 0;
  int pairs = 0, pairs_found = 0, contradictions = 0;
  int label_votes = 0, labelled_predicates = 0, predicates = 0;
  int descriptions_read = 0, described_objects = 0;  // patients' words in successful dialogs (descriptions.h)
  std::vector<std::string> new_words;                          // new concept predicates
  std::vector<std::pair<std::string, std::string>> synonyms;   // new word -> neighbour
  // Words read as concepts (word_concepts.h): aspirin for bean, chip for chips instead of hollow, wipes.
  std::vector<WordConcept> word_concepts;
  std::vector<std::string> not_property_words;  // the new agent's (AgentConfig::not_property_words)
  int lexical_entries_before = 0, lexical_entries_after = 0;
  std::vector<RoundFigures> rounds;
  int chosen_round = 0;  // 0: the base parser was best (or perception only)
  bool chosen_new_words_only = false;  // the chosen round's entries for new words on the base parser
  ValidationFigures parent, validation;  // on the held-out workers
  bool promotable = false;
  double seconds = 0;
  nlohmann::json ToJson() const;
};

// Builds the retrained agent; `report` receives the figures. `base` is not
// changed. Errors: unreadable seed pairs, a lexicon that cannot be copied.
Result<std::unique_ptr<dialog::AgentModel>> Retrain(const dialog::AgentModel& base,
                                                    std::shared_ptr<const world::World> world,
                                                    const Conversations& conversations, const RetrainOptions& options,
                                                    RetrainReport* report);

// Runs round 1's search for one shard (`shard` < `shards`) of the pairs Retrain
// would induce from the same inputs. Errors: as Retrain, a bad shard number.
Result<PartialSearch> SearchFirstRoundShard(const dialog::AgentModel& base, std::shared_ptr<const world::World> world,
                                            const Conversations& conversations, const RetrainOptions& options,
                                            int shard, int shards);

// The concept half on its own: votes into `concepts`, new words and synonyms
// into `lexicon` (ontology constants and entries). Fills the label and
// vocabulary counts of `report`.
Status LearnConcepts(const Conversations& conversations, const world::Office& office, parser::Lexicon* lexicon,
                     perception::ConceptStore* concepts, RetrainReport* report,
                     const std::set<std::string>& skip_phases = {});

}  // namespace gda::learning

#endif  // GDA_AGENT_LEARNING_RETRAINER_H_
