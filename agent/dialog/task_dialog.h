// A TaskDialog is one conversation of the agent with a worker about one task:
// it keeps the belief over the task, asks the policy's questions until every
// role is confirmed, runs the new-word and active-learning sub-dialogs, and
// records each turn for later learning. It borrows the AgentModel (which must
// outlive it) and owns a copy of the concept models that it retrains as it
// learns. One thread at a time; parsing takes the model's parse lock.
#ifndef GDA_AGENT_DIALOG_TASK_DIALOG_H_
#define GDA_AGENT_DIALOG_TASK_DIALOG_H_

#include <random>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "agent/dialog/agent_model.h"
#include "agent/dialog/belief_state.h"
#include "agent/dialog/dialog.h"
#include "agent/dialog/new_words.h"
#include "agent/dialog/policy.h"
#include "agent/dialog/question.h"
#include "agent/dialog/understanding.h"

namespace gda::dialog {

class TaskDialog : public Dialog {
 public:
  TaskDialog(const AgentModel* model, DialogContext context);
  // Restores a dialog saved by SaveState() (new words re-learned, labels re-trained).
  static Result<std::unique_ptr<TaskDialog>> Restore(const AgentModel* model, const nlohmann::json& state);

  DialogOutput Open() override;
  Result<DialogOutput> Respond(const DialogInput& input) override;
  bool done() const override { return pending_.kind == QuestionKind::kDone; }
  nlohmann::json SaveState() const override;
  nlohmann::json ClosedState() const override;
  nlohmann::json TurnRecord() const override;
  nlohmann::json TakeTurnRecord() override;
  const BeliefState* TurnBelief() const override { return record_belief_ ? &belief_ : nullptr; }
  const UnderstandingRecord* TurnUnderstanding() const override {
    return record_understanding_ ? &*record_understanding_ : nullptr;
  }
  nlohmann::json TakeTurnRecordBare() override;

  const BeliefState& belief() const { return belief_; }
  const perception::ConceptStore& concepts() const { return concepts_; }

 private:
  std::vector<std::string> OwnKeys() const;  // asked_ without inherited_
  // A change to the belief, kept so the belief can be recomputed when the
  // concept models change (the command is re-grounded with what was learnt).
  struct BeliefEvent {
    enum class Kind { kUtterance, kConfirm, kDeny } kind = Kind::kUtterance;
    Role role = Role::kAction;
    std::string value;
    double rho = 0.5;
    std::optional<Role> asked_role;
    std::vector<Reading> readings;  // forms and weights; groundings are recomputed
  };

  Status CheckInputFits(const DialogInput& input) const;
  // Understands free text (the caller holds no lock).
  // `command`: the text answers a question about the whole task (IsTaskQuestion).
  Understanding UnderstandText(const std::string& text, std::optional<Role> asked_role, bool command = false);
  static bool IsTaskQuestion(QuestionKind k) {
    return k == QuestionKind::kOpenTask || k == QuestionKind::kRephraseTask;
  }
  // Yes or no from buttons or from the parser; `u` receives the text's understanding.
  std::optional<bool> YesNo(const DialogInput& input, Understanding* u);
  void ApplyUtterance(const Understanding& u, std::optional<Role> asked_role, double rho);
  // Whether an utterance before the last denial of (role, value) had this best reading.
  bool ReadSoBeforeDenial(Role role, const std::string& value, const std::vector<Reading>& readings) const;
  void Confirm(Role role, const std::string& value);
  void Deny(Role role, const std::string& value);
  // The free-text answer to a task question: new words first, then the belief.
  void HandleTaskText(const std::string& text);
  void FinishTaskText(const Understanding& u, const Question& answered);
  void HandleConfirmation(const DialogInput& input);
  void ReAsk();
  void ConfirmActionOf(const Question& q);
  void HandleNewWordAnswer(bool yes);
  void HandleConceptAnswer(const DialogInput& input);
  void LearnLabel(const std::string& word, int oidx, bool applies);
  Status AddEntries(const std::vector<std::string>& lines);
  void Reground();  // Replay(false), after the concept models changed
  // Recomputes the belief from events_, grounding each reading again with the
  // current concept models (which also gives every reading its roles); a
  // reading whose grounder's questions get the same answers as last time keeps
  // what it has (Reading::grounded_from). `events_changed` false: the events
  // are those the belief was built from, so when no reading would ground
  // differently the belief is left as it is (the same updates, same order).
  void Replay(bool events_changed = true);
  // Picks and renders the next question (a concept question or the policy's).
  DialogOutput Next();
  // A concept question to ask before `task_question`, when one serves now.
  std::optional<Question> ConceptQuestionFor(const Question& task_question);
  DialogOutput Ask(Question q, const std::string& preface);
  // A grounder on this dialog's concept models; with `record`, every
  // confidence it asks for is appended there (Replay's Reading::grounded_from).
  grounding::Grounder MakeGrounder(Reading::GroundedFrom* record = nullptr) const;

  const AgentModel* model_;
  DialogContext context_;
  std::mt19937_64 rng_;
  RoleCandidates candidates_;
  BeliefState initial_belief_;  // before any event: where Replay() starts
  BeliefState belief_;
  PolicyMemory memory_;
  perception::ConceptStore concepts_;
  std::vector<BeliefEvent> events_;
  std::vector<std::map<Role, std::string>> denied_tasks_;  // whole-task confirmations answered no

  Question pending_;
  std::string last_key_;
  std::set<std::string> asked_;  // keys of every question asked
  // The keys of asked_ that came with the context (earlier dialogs, other HITs):
  // saved apart so that a state lists only its own and the lists do not grow.
  std::set<std::string> inherited_;
  int turns_ = 0;
  bool opening_answered_ = false;
  // Nothing but Open() has happened: SaveState() is then the context alone
  // (Restore opens the dialog again from it), not the whole state.
  bool only_opened_ = false;
  std::string preface_;  // said before the next question ("Thanks. Now, back to business.")

  // New-word sub-dialog.
  std::optional<NewWord> new_word_;
  size_t neighbour_index_ = 0;
  std::string stashed_text_;  // the utterance whose new word is being asked about
  Question stashed_question_;  // the question that utterance answered
  std::set<std::string> words_seen_;
  int new_words_asked_ = 0;
  std::vector<std::string> learned_lines_;  // entries for new words, in the lexicon's notation
  std::vector<std::pair<std::string, std::string>> learned_words_;  // word -> synonym of ("" for a new concept)

  // Active learning.
  bool in_concept_questions_ = false;
  int concept_questions_ = 0;
  std::vector<std::string> on_topic_;
  std::vector<std::tuple<std::string, int, bool>> labels_;  // (word, oidx, applies) gathered
  std::vector<std::tuple<std::string, std::string, bool>> synonymy_;  // (new word, neighbour, answer)

  std::vector<parser::LexicalEntry> extra_entries_;  // learned_lines_ parsed (terms in the model's pool)
  std::optional<DialogOutput> reply_;  // set by a handler that answers itself (a re-ask, a sub-dialog)
  bool concept_framing_said_ = false;
  bool framed_before_ = false;  // an earlier dialog of the session framed the concept questions
  int task_questions_ = 0;      // task (policy) questions asked, the opening one included
  nlohmann::json record_;
  bool record_belief_ = false;  // the record's "belief" is belief_, added when it is read (TurnRecord)
  std::optional<UnderstandingRecord> record_understanding_;  // the record's "understanding", likewise
};

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_TASK_DIALOG_H_
