// A Question is one thing the agent can say and wait on: the paper's Table I
// task questions (open, role, confirmation of a role or of the whole task,
// a choice list), the new-word questions, and the active-learning questions
// about nearby objects. Render() turns it into a DialogOutput with role spans.
#ifndef GDA_AGENT_DIALOG_QUESTION_H_
#define GDA_AGENT_DIALOG_QUESTION_H_

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agent/dialog/dialog_io.h"
#include "agent/dialog/roles.h"
#include "agent/util/status.h"

namespace gda::dialog {

enum class QuestionKind {
  kOpenTask,             // What should I do?
  kRephraseTask,         // Sorry, I didn't understand that. Could you say it another way?
  kOpenRole,             // What should I deliver to <r>this person</r>?
  kConfirmRole,          // You want me to deliver something to <r>this person</r>?
  kConfirmTask,          // You want me to move <p>this</p> from <s>here</s> to <g>there</g>?
  kChooseRole,           // Which of these should I deliver? (a list, ranked by belief)
  kNewWordIsPerceptual,  // Can 'X' describe an object, the way 'can', 'yellow' or 'heavy' do?
  kNewWordSynonym,       // Does 'X' mean the same thing as 'Y'?
  kConceptShow,          // Among these nearby objects, could you show me one you would use the word 'W' ...?
  kConceptYesNo,         // Would you use the word 'W' when describing <p>this</p> object?
  kDone,                 // the task statement at the end
};

struct Question {
  explicit Question(QuestionKind k = QuestionKind::kOpenTask) : kind(k) {}

  QuestionKind kind;
  Role role = Role::kAction;
  std::string value;                     // kConfirmRole: the value asked about
  std::map<Role, std::string> known;     // roles shown for context (and the whole task for kConfirmTask/kDone)
  std::vector<std::string> options;      // kChooseRole
  std::string word;                      // new word, or the concept word W
  std::string neighbour;                 // kNewWordSynonym
  int oidx = -1;                         // kConceptYesNo
  std::vector<int> objects;              // objects shown (nearby objects for concept questions)
  int variant = 0;                       // a re-asked question is phrased differently
  bool ambiguous = false;                // kOpenRole re-asked: the last answer fit several values, not none

  // What makes two questions "the same question" (never asked twice in a row,
  // concept questions never twice in a session).
  std::string Key() const;
  nlohmann::json ToJson() const;
  static Result<Question> FromJson(const nlohmann::json& j);
};

const char* ToString(QuestionKind kind);

// Renders `q` with an optional `preface` ("I'm still learning...") before it.
DialogOutput Render(const Question& q, const std::string& preface = "");

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_QUESTION_H_
