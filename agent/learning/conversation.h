// What the retraining job learns from: finished dialogs reduced to the task the
// worker was shown, what the agent did, and what the worker said in answer to
// which question, plus every concept label and synonymy vote. Built from the
// turn records the HIT service stores (and study imports write the same shape),
// so live and imported conversations are read by one function. Plain values.
#ifndef GDA_AGENT_LEARNING_CONVERSATION_H_
#define GDA_AGENT_LEARNING_CONVERSATION_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agent/dialog/command_eval.h"
#include "agent/util/status.h"

namespace gda::learning {

struct FinishedDialog {
  int64_t id = 0;      // dialogs.id in the store
  std::string worker;  // who typed it: the unit that validation holds out
  std::string phase;
  dialog::TaskValues drawn;                      // the task the worker was shown
  std::optional<dialog::TaskValues> performed;   // the action the agent performed, if it acted
  std::vector<std::string> commands;             // answers to "What should I do?" and rephrasings, in order
  std::vector<dialog::RoleAnswer> role_answers;  // text answers to open questions about one role
  // "Can 'X' describe an object?" (the study's "Does it refer to properties of
  // things?") answered yes or no: word -> yes.
  std::vector<std::pair<std::string, bool>> word_kinds;
  // The agent did what the worker was asked to get done.
  bool Succeeded() const { return performed && *performed == drawn; }
};

struct ConceptVote {
  std::string predicate;
  int oidx = -1;
  bool applies = false;
  std::string worker;
  std::string phase;
};

struct SynonymyVote {
  std::string new_word;
  std::string neighbour;
  bool same = false;
  std::string worker;
  std::string phase;
};

struct Conversations {
  std::vector<FinishedDialog> dialogs;
  std::vector<ConceptVote> labels;
  std::vector<SynonymyVote> synonymy;
};

// A task as stored ({"action": "bring", "patient": "oidx_6", "recipient": "h"});
// null roles are left out. Errors name the bad key.
Result<dialog::TaskValues> TaskFromJson(const nlohmann::json& j);

// A yes or no said in one word ("yeah", "nope", "wrong"); nullopt for any other word.
std::optional<bool> YesOrNoWord(const std::string& word);

// Adds what one stored turn says to `d`: a text answer to an open_task or
// rephrase_task question becomes a command, to an open_role question a role
// answer; a yes or no to a new-word question a word kind. Other turns
// (confirmations, concept questions) add nothing. Records
// without a question (the opening turn) are ignored.
void AddTurn(const nlohmann::json& record, FinishedDialog* d);

}  // namespace gda::learning

#endif  // GDA_AGENT_LEARNING_CONVERSATION_H_
