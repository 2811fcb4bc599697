// Typed reads and writes of the HIT tables (migrations/0002_hit.sql): workers,
// assignments, sessions, dialogs, turns with their labels and synonymy answers,
// surveys. Plain functions on a Database, so that the single writer can run
// several of them inside one transaction. Not thread-safe (neither is Database).
#ifndef GDA_SERVER_STORE_HIT_TABLES_H_
#define GDA_SERVER_STORE_HIT_TABLES_H_

#include <array>
#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agent/util/status.h"
#include "server/store/database.h"

namespace gda::store {

// The current UTC time as ISO-8601 with milliseconds, e.g. 2026-01-02T03:04:05.678Z.
std::string NowIso();

struct AssignmentRow {
  int64_t id = 0;
  std::string assignment_id, hit_id, worker_id, phase, mode, condition, snapshot_id, turk_submit_to;
  int64_t seed = 0;
  std::string stage = "instructions";
  int task_index = 0;
  std::string completion_code;  // empty until submitted
};

struct DialogRow {
  int64_t id = 0;
  int position = 0;
  std::string task_type;  // walking, delivery, relocation
  nlohmann::json task;    // {"action": ..., role: constant}
  std::string status = "pending";
  int turns = 0;          // turns stored (the opening is turn 0), counted in the turns table
  nlohmann::json state;   // a snapshot of SaveState(), null until the first turn is stored
  // The same snapshot as JSON text, where a holder keeps it so (the service
  // does: a tenth of the tree's memory); then `state` is null.
  std::string state_text;
  // The turn after which `state` was saved: later turns are replayed from
  // their stored inputs to restore the dialog (databases from before
  // 0004_turn_deltas.sql saved it after every turn: turns - 1).
  int state_turn = -1;
};

struct TurnRow {
  int turn = 0;
  nlohmann::json input;   // null for the opening
  nlohmann::json output;
  nlohmann::json record;  // the agent's TurnRecord(), input and output included (turn_record.h)
  std::string received_at, replied_at;
};

// One stored turn: what it adds (input, output, the agent's record in its
// stored form, turn_record.h), and, when `state` is not null, a snapshot of the
// dialog's state after it. Labels and synonymy answers are read from `record`
// ("labels": [{predicate, oidx, label}], "synonymy": [{new_word, neighbor,
// answer}]) and stored in their own tables. The dialog's row is updated only
// when the turn changes it (its status, a snapshot, the action performed, the
// opening): its `turns` column can lag inside a dialog; LoadDialogs counts the
// stored turns, and a dialog's end sets the column right.
struct TurnWrite {
  int64_t dialog = 0;
  int turn = 0;
  int64_t session = 0;
  nlohmann::json input;  // null for the opening
  std::string input_text;  // `input` as JSON text when the caller has it already (stored instead)
  nlohmann::json output, record;
  // The record's "belief" as stored text (WriteStoredBelief), when the caller
  // wrote it from the belief itself; `record` then lacks it.
  std::string stored_belief;
  // Its "understanding" likewise (WriteStoredUnderstanding).
  std::string stored_understanding;
  // `output` as JSON text when the caller has it already; stored only when `output` is null
  // (the store writes the shortened form of `output`, turn_record.h).
  std::string output_text;
  nlohmann::json state;     // null: no snapshot with this turn (unless state_text holds one)
  std::string state_text;   // the snapshot as JSON text, when the caller dumped it already
  std::string received_at;
  double agent_ms = 0;
  std::string dialog_status = "open";  // open or done
  // The dialog row's status before this turn, when the caller knows it: a
  // status left as it was is not set again, since setting it runs the column's
  // CHECK (status IN (...)), which SQLite evaluates with a temporary b-tree of
  // the five values built and freed on every run. Empty: set it.
  std::string row_status;
  nlohmann::json chosen;               // the action, when done
};

// Likert answers 0..6 in the order of kSurveyItems.
struct SurveyRow {
  std::array<int, 7> answers{};
  std::string comment;
};
extern const std::array<const char*, 7> kSurveyItems;

Result<std::optional<AssignmentRow>> FindAssignment(Database& db, const std::string& assignment_id);
// True when `worker_id` holds an assignment other than `assignment_id`.
Result<bool> WorkerHasOtherAssignment(Database& db, const std::string& worker_id, const std::string& assignment_id);
// Inserts the worker (if new), the assignment and its dialogs; fills the ids.
// The saved dialog states (SaveState()) of `worker_id`'s assignments other than
// `assignment_id`, oldest first: what the worker was asked in other HITs.
Result<std::vector<nlohmann::json>> DialogStatesOfWorker(Database& db, const std::string& worker_id,
                                                         const std::string& assignment_id);
Status InsertAssignment(Database& db, AssignmentRow& row, std::vector<DialogRow>& dialogs);
Status SetStage(Database& db, int64_t assignment, const std::string& stage, int task_index);

Result<std::vector<DialogRow>> LoadDialogs(Database& db, int64_t assignment);
Result<std::vector<TurnRow>> LoadTurns(Database& db, int64_t dialog);
// The same with each record as stored (turn_record.h: shortened, without input
// and output), for readers of what the stored form keeps (the work check):
// no second parse of the input and output, no defaults put back.
Result<std::vector<TurnRow>> LoadTurnsWithStoredRecords(Database& db, int64_t dialog);
Status SetDialogStatus(Database& db, int64_t dialog, const std::string& status);
Status InsertTurn(Database& db, const TurnWrite& turn);
// Stores `state` as the dialog's snapshot after turn `state_turn` (already stored).
Status SaveDialogState(Database& db, int64_t dialog, const nlohmann::json& state, int state_turn);
// The same with the state as JSON text (dumped once by a caller that keeps the text).
Status SaveDialogStateText(Database& db, int64_t dialog, const std::string& state, int state_turn);
Status SaveInitAnswer(Database& db, int64_t dialog, const std::string& command, const std::string& rephrasing);

Result<int64_t> InsertSession(Database& db, int64_t assignment, const std::string& remote, const std::string& user_agent);
Status EndSession(Database& db, int64_t session, const std::string& reason);
// At start, before any connection: ends every session a crash left open
// (ended_at NULL) now, with end_reason 'server restart'. Returns how many.
Result<int64_t> CloseSessionsLeftOpen(Database& db);
// Assignments holding a completion code (each made with the current secret).
Result<int64_t> CountCompletionCodes(Database& db);

// Stores the survey, the completion code and moves the assignment to 'submitted'.
Status SaveSurvey(Database& db, int64_t assignment, const SurveyRow& survey, const std::string& completion_code);

}  // namespace gda::store

#endif  // GDA_SERVER_STORE_HIT_TABLES_H_
