// Typed reads and writes of the phases and agent_snapshots tables, and the
// progress of a phase (assignments started and finished, dialogs per task type).
// Plain functions on a Database; not thread-safe.
#ifndef GDA_SERVER_STORE_PHASE_TABLES_H_
#define GDA_SERVER_STORE_PHASE_TABLES_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agent/util/status.h"
#include "server/store/database.h"

namespace gda::store {

struct AgentCondition {
  std::string name;      // e.g. initial, trained_perception, trained_parsing_perception
  std::string snapshot;  // the agent snapshot id it serves
};

struct PhaseRow {
  std::string name;
  std::string status = "created";  // created, open, closed
  std::string shape = "paper";     // paper (walk, deliver, relocate), random (one task), init (command + rephrasing)
  std::string split = "train";     // init, train, test: which hits/tasks/*_<split>.json to draw from
  std::vector<int> nearby;         // objects shown for concept questions
  std::vector<AgentCondition> conditions;  // at least one
  bool turn_away_repeat = true;
  int max_turns = 30;
  std::string created_at, opened_at, closed_at;
  nlohmann::json ToJson() const;
};

// Reads {"name", "shape", "split", "nearby", "conditions": [{"name", "snapshot"}],
// "turn_away_repeat"?, "max_turns"?} (the admin API's body); checks it too.
Result<PhaseRow> PhaseFromJson(const nlohmann::json& j);
// Checks names and values; InvalidArgument says which field is wrong.
Status ValidatePhase(const PhaseRow& phase);
// Inserts the phase and its snapshots (if new). AlreadyExists-like InvalidArgument on a taken name.
Status InsertPhase(Database& db, const PhaseRow& phase);
Result<std::optional<PhaseRow>> FindPhase(Database& db, const std::string& name);
Result<std::vector<PhaseRow>> ListPhases(Database& db);
// Moves a phase created -> open -> closed (closed may reopen); NotFound for an unknown name.
Status SetPhaseStatus(Database& db, const std::string& name, const std::string& status);
// {"assignments", "submitted", "by_condition": {...}, "dialogs": {task_type: {"started", "finished"}},
//  "pilot_assignments"}: pilot-mode rows are left out of everything but their own count.
Result<nlohmann::json> PhaseProgress(Database& db, const std::string& name);

}  // namespace gda::store

#endif  // GDA_SERVER_STORE_PHASE_TABLES_H_
