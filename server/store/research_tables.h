// Reading a study back for the researcher's tools (worker calibration,
// `gda report`, `gda approve`): every dialog of some phases with its turn
// records, the assignments with their completion codes, and the surveys on
// the 1..7 scale the worker saw (the store keeps 0..6, as the original files
// did). Read-only; one call reads everything in a few queries.
#ifndef GDA_SERVER_STORE_RESEARCH_TABLES_H_
#define GDA_SERVER_STORE_RESEARCH_TABLES_H_

#include <array>
#include <optional>
#include <string>
#include <vector>

#include "agent/learning/recorded_dialog.h"
#include "server/store/conversation_tables.h"
#include "server/store/database.h"

namespace gda::store {

struct StoredAssignment {
  int64_t id = 0;
  std::string assignment_id, hit_id, worker, phase, mode, condition, snapshot, stage;
  std::string completion_code;  // "" when none was issued
  std::string imported_from;    // "" for live assignments
};

struct StoredSurvey {
  int64_t assignment = 0;
  std::string worker, phase, condition;
  std::array<std::optional<int>, 7> likert;  // 1..7 as the page showed them, kSurveyItems order; nullopt: not asked
  std::string comment;
};

struct ResearchData {
  std::vector<StoredAssignment> assignments;
  std::vector<learning::RecordedDialog> dialogs;  // every dialog, whatever its status, store order
  std::vector<StoredSurvey> surveys;
};

// Reads the phases in `query` (every phase when it lists none). `with_turns`
// false leaves RecordedDialog::turns empty (approval needs no records).
// Errors: a named phase that does not exist, a stored task that is not a task
// (named by dialog id), SQLite errors.
Result<ResearchData> LoadResearchData(Database& db, const ConversationQuery& query, bool with_turns = true);

// Every phase name in creation order.
Result<std::vector<std::string>> PhaseNames(Database& db);

}  // namespace gda::store

#endif  // GDA_SERVER_STORE_RESEARCH_TABLES_H_
