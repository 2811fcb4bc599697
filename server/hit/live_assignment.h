// Private to server/hit: one assignment held in memory while a worker is on
// it. Every field is guarded by `mu`; `busy` marks a dialog turn in flight so
// that the agent's Dialog is used by one thread at a time without holding the
// lock through the agent's work.
#ifndef GDA_SERVER_HIT_LIVE_ASSIGNMENT_H_
#define GDA_SERVER_HIT_LIVE_ASSIGNMENT_H_

#include <map>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "agent/dialog/dialog.h"
#include "server/hit/hit_service.h"
#include "server/http/websocket.h"
#include "server/store/hit_tables.h"
#include "server/store/phase_tables.h"

namespace gda::hit {

// What the service reads of a dialog's stored state besides restoring from it,
// kept for the state text it was read from (parsing the state to ask was 2 %
// of a served turn's instructions).
struct StateFacts {
  std::string text;  // the state these facts are of
  bool closed = false;
  std::vector<std::string> concept_questions;  // dialog::ConceptQuestionsAsked
};

// One turn of the current task as the page is shown it, kept as the JSON text
// the agent's reply carried (a tree per turn for every live session was memory
// the allocator walked and, destroyed with each task, 2 % of a served turn).
struct TranscriptTurn {
  int turn = 0;
  std::string input;   // JSON text; "null" for the opening
  std::string output;  // JSON text
};

// The transcript as the state message carries it, [{turn, input, output}], appended to `out` as JSON text.
void WriteTranscript(const std::vector<TranscriptTurn>& turns, std::string* out);

// What a turn hands to FinishTurn besides what it stores.
struct TurnNotes {
  std::optional<StateFacts> facts;      // of the state the turn stores, when it stores one
  std::optional<bool> text_understood;  // of the text it read, when the record does not hold its understanding
};

struct HitService::Live {
  std::mutex mu;
  bool loaded = false;   // row, phase and dialogs read from the store
  bool evicted = false;  // dropped from the service's map; look it up again
  store::AssignmentRow row;
  store::PhaseRow phase;
  std::vector<store::DialogRow> dialogs;
  // Concept-question keys this worker was asked in their other HITs (never asked again).
  std::vector<std::string> asked_of_worker;
  const dialog::Agent* agent = nullptr;    // null: agent not ready
  std::unique_ptr<dialog::Dialog> dialog;  // the current task's, once started or restored
  std::vector<TranscriptTurn> transcript;  // current task's turns
  nlohmann::json last_output;  // transcript.back()'s output, for the work check's tally of the next turn
  bool busy = false;
  std::shared_ptr<http::WebSocketConnection> conn;  // the live connection, if any
  int64_t session_id = 0;
  nlohmann::json work;  // once submitted: the WorkReport that decided the code (work_check.h)
  // Per dialog (as `dialogs`), the work check's tally of its stored turns, kept
  // as they commit; empty where this process has not seen every one of them
  // (a dialog left in an earlier visit): the survey then reads the turns back.
  std::vector<std::optional<DialogTally>> tallies;
  std::map<int64_t, StateFacts> state_facts;  // by dialog id

  store::DialogRow* current() {
    return row.stage == "tasks" && row.task_index < static_cast<int>(dialogs.size()) ? &dialogs[row.task_index]
                                                                                     : nullptr;
  }
  // The tally of dialog `id`, or null.
  std::optional<DialogTally>* tally_of(int64_t id) {
    for (size_t i = 0; i < dialogs.size() && i < tallies.size(); ++i)
      if (dialogs[i].id == id) return &tallies[i];
    return nullptr;
  }
  int user_turns() {
    store::DialogRow* d = current();
    return d && d->turns > 0 ? d->turns - 1 : 0;
  }
};

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_LIVE_ASSIGNMENT_H_
