// Validation of a retrained agent on conversations it did not learn from: the
// first command of each held-out worker's finished dialog, parsed and grounded
// as the first turn is, scored against the task the worker was shown (full
// task, action, whether anything grounded); and the concept models' ranking of
// objects against the held-out workers' majority labels. Workers, not dialogs,
// are held out, so a worker's habits never help score that worker.
#ifndef GDA_AGENT_LEARNING_VALIDATION_H_
#define GDA_AGENT_LEARNING_VALIDATION_H_

#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <string>
#include <vector>

#include "agent/dialog/agent_model.h"
#include "agent/learning/conversation.h"
#include "agent/parser/similarity_index.h"
#include "agent/perception/concept_store.h"

namespace gda::learning {

struct ValidationFigures {
  int commands = 0;
  double full_task = 0;  // share of first commands whose top grounded action is exactly the task
  double action = 0;     // ... whose action is right
  double parsed = 0;     // ... with any grounded reading
  double role_f1 = 0;    // F1 of the roles (patient, recipient, source, goal) the top actions name
  std::map<std::string, double> full_task_by_action;  // walk, bring, move
  // The held-out workers' answers to open role questions ("Where should I
  // go?" "bob 's office"): the share whose top answer is the task's value.
  // Half the pairs the rounds learn from are such answers, and each one
  // misread is a question asked again; first commands alone never see them.
  int answers = 0;
  double answer_accuracy = 0;
  // Each first command's and each answer's own score, in the order scored (a
  // command: full task + action + its roles' F1; an answer: 1 when read
  // right): what a paired test of two parsers on the same slice compares.
  std::vector<double> items;
  int concept_predicates = 0;  // predicates scored (both classes among the held-out labels)
  double concept_auc = 0.5;    // mean ROC-AUC over them; 0.5 when none
  // What the rounds are chosen by: the mean of full task, action and role F1
  // and, where there are answers, answer accuracy. Full task alone moves by one
  // or two commands of ~120 between rounds (and is mostly walk: patients need
  // the concept models), so it picks by noise; every right slot of the first
  // turn, and every answer read right, is a question the dialog need not ask.
  double Score() const {
    return answers > 0 ? (full_task + action + role_f1 + answer_accuracy) / 4 : (full_task + action + role_f1) / 3;
  }
  nlohmann::json ToJson() const;
  // True when `other` is better or equal on every figure measured in both.
  bool NoWorseThan(const ValidationFigures& other) const;
};

// One-sided sign test of `a` against `b` on the same items: how many read
// better and worse in `a` (ties left out), and p, the chance of at least that
// many better were better and worse equally likely. p is 1 when no item
// differs or the two were not scored on the same items.
struct SignTest {
  int better = 0, worse = 0;
  double p = 1;
};
SignTest PairedSignTest(const ValidationFigures& a, const ValidationFigures& b);

// P(X >= k) for X ~ Binomial(n, p): 1 for k <= 0, 0 for k > n.
double BinomialUpperTail(int k, int n, double p);

// The workers held out: a stable hash of the worker id (not the order of the
// data) puts about `share` of them in the validation slice.
bool IsValidationWorker(const std::string& worker, double share, uint64_t seed);
void SplitByWorker(const Conversations& all, double share, uint64_t seed, Conversations* train,
                   Conversations* validation);

// Scores parser + grounding (with `concepts` for perceptual words) on the first
// command of each dialog in `dialogs` that the agent acted on. The parser's
// lexicon is used, not copied: the caller must not parse with it concurrently.
void ScoreCommands(const parser::Lexicon& lexicon, const parser::Weights& weights,
                   const parser::SimilarityIndex* similarity, const world::Office& office,
                   const std::vector<int>& items, const perception::ConceptStore& concepts,
                   const std::vector<FinishedDialog>& dialogs, ValidationFigures* out);
// Mean ROC-AUC of `concepts` on the majority labels of `votes` (ties left out),
// over predicates with both classes; sets concept_predicates and concept_auc.
void ScoreConcepts(const perception::ConceptStore& concepts, const std::vector<ConceptVote>& votes,
                   ValidationFigures* out);
// Both, for a whole agent.
ValidationFigures Validate(const dialog::AgentModel& model, const Conversations& validation);

}  // namespace gda::learning

#endif  // GDA_AGENT_LEARNING_VALIDATION_H_
