// The transport-free dialog API that the server, the terminal chat, the
// simulator and the robot bridge all use. An Agent is one loaded snapshot
// (immutable, shared by all threads); a Dialog is one conversation, used by one
// thread at a time, whose whole state saves to JSON and restores exactly.
#ifndef GDA_AGENT_DIALOG_DIALOG_H_
#define GDA_AGENT_DIALOG_DIALOG_H_

#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agent/dialog/dialog_io.h"
#include "agent/util/status.h"

namespace gda::dialog {

class BeliefState;
struct UnderstandingRecord;

// What a dialog is started for.
struct DialogContext {
  std::vector<int> nearby;  // objects shown to the worker for concept questions (e.g. fold0: 10,3,27,7,18,2,20,17)
  uint64_t seed = 0;        // seeds the dialog's random source (part of its saved state)
  // Keys of concept questions asked in earlier dialogs of the same session
  // (a HIT's three tasks): the agent never asks them again.
  std::vector<std::string> asked_before;
  // Keys of concept questions the same worker was asked in their other HITs
  // (a worker may take several): not asked again either, but the framing of
  // concept questions is still said once in this HIT.
  std::vector<std::string> asked_of_worker;
};

// The concept-question keys a saved dialog state has asked itself (for the next
// dialog's context; the keys its own context gave it are not repeated).
std::vector<std::string> ConceptQuestionsAsked(const nlohmann::json& saved_state);

// Whether a saved state is a Dialog::ClosedState() (nothing to restore).
bool IsClosedState(const nlohmann::json& saved_state);

class Dialog {
 public:
  virtual ~Dialog() = default;
  // The agent's first output (e.g. "What should I do?"). Called once.
  virtual DialogOutput Open() = 0;
  // One worker input, one agent output. An input that does not fit what the agent
  // expects (a choice when it asked yes/no) is InvalidArgument and changes nothing.
  virtual Result<DialogOutput> Respond(const DialogInput& input) = 0;
  virtual bool done() const = 0;
  // Everything needed to continue identically (belief, history, learned labels, random state).
  virtual nlohmann::json SaveState() const = 0;
  // What a finished dialog keeps: only what later dialogs read (the concept
  // questions it asked), a tenth of SaveState(). It cannot be restored.
  virtual nlohmann::json ClosedState() const { return SaveState(); }
  // What the last Open()/Respond() recorded for later learning: the utterance, the
  // question it answered, parses and groundings considered, belief after, labels, synonymy.
  virtual nlohmann::json TurnRecord() const = 0;
  // The same record moved out, for a caller that stores it once (the server):
  // TurnRecord() is empty until the next turn.
  virtual nlohmann::json TakeTurnRecord() { return TurnRecord(); }
  // The belief the last Respond() left, which TurnRecord() holds as "belief",
  // and the understanding of the text it read ("understanding"), for a caller
  // that writes them without building their JSON (the server): take them,
  // then TakeTurnRecordBare(). Null when the record has none (or keeps it as JSON).
  virtual const BeliefState* TurnBelief() const { return nullptr; }
  virtual const UnderstandingRecord* TurnUnderstanding() const { return nullptr; }
  // TakeTurnRecord() without the members TurnBelief() and TurnUnderstanding() stand for.
  virtual nlohmann::json TakeTurnRecordBare() { return TakeTurnRecord(); }
};

class Agent {
 public:
  virtual ~Agent() = default;
  virtual std::string snapshot_id() const = 0;
  virtual Result<std::unique_ptr<Dialog>> StartDialog(const DialogContext& context) const = 0;
  // Restores a dialog from SaveState(); its next output is the one the saved dialog would give.
  virtual Result<std::unique_ptr<Dialog>> RestoreDialog(const nlohmann::json& state) const = 0;
};

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_DIALOG_H_
