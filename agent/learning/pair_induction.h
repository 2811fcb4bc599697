// Pair induction: from dialogs whose performed action equals the drawn task,
// utterance / denotation pairs for the latent-parse search: the worker's
// command and rephrasings with the confirmed task (category M), each role
// answer with the confirmed value of that role (NP, or M when the answer is
// itself a command for the confirmed task: see GroundedPair::task). Pairs whose utterance
// also appears with another denotation contradict each other and are dropped.
#ifndef GDA_AGENT_LEARNING_PAIR_INDUCTION_H_
#define GDA_AGENT_LEARNING_PAIR_INDUCTION_H_

#include <string>
#include <vector>

#include "agent/learning/conversation.h"

namespace gda::learning {

struct GroundedPair {
  std::string utterance;   // as the worker typed it
  std::string category;    // "M" for a command, "NP" for a role answer
  dialog::Role role = dialog::Role::kAction;  // kAction for commands
  std::string denotation;  // "bring(oidx_11, p)" for commands, the role's constant ("3422") for answers
  std::string worker;
  // Answers only: the confirmed task. An answer may be a whole command ("go to
  // office B" for where to go); read as that task it needs no words left out.
  std::string task;
};

struct PairInductionStats {
  int dialogs = 0;            // dialogs offered
  int succeeded = 0;          // performed == drawn
  int pairs = 0;              // pairs kept
  int contradictions = 0;     // pairs dropped because their utterance also meant something else
  int confirmations = 0;      // role answers skipped as yes/no
};

// The denotation of a task as the grounder writes it:
// "walk(3422)", "bring(oidx_6, h)", "move(oidx_6, 3414, 3510)". "" when a role the action needs is missing.
std::string TaskDenotation(const dialog::TaskValues& task);
// Tokens joined by single spaces: the key under which utterances are compared.
std::string NormalizedUtterance(const std::string& utterance);

std::vector<GroundedPair> InducePairs(const std::vector<FinishedDialog>& dialogs, PairInductionStats* stats);

}  // namespace gda::learning

#endif  // GDA_AGENT_LEARNING_PAIR_INDUCTION_H_
