// Reading finished conversations back for the retraining job: the dialogs of
// some phases with the drawn task, the performed action and what the worker
// said to which question (from the stored turn records), and every concept
// label and synonymy answer, each with the worker who gave it. Read-only.
#ifndef GDA_SERVER_STORE_CONVERSATION_TABLES_H_
#define GDA_SERVER_STORE_CONVERSATION_TABLES_H_

#include <optional>
#include <string>
#include <vector>

#include "agent/learning/conversation.h"
#include "server/store/database.h"

namespace gda::store {

struct ConversationQuery {
  std::vector<std::string> phases;
  bool include_pilot = false;  // pilot (standalone) assignments are anyone's: left out unless asked
};

// What the conversation readers (this one and research_tables.h) share: the
// " WHERE ..." over the query's phases (every phase when none is named) and the
// pilot filter, its binds (from 1), a check that each named phase exists, and
// a dialog row's drawn task (column `task_col`) and performed one (the next
// column, NULL when the agent did not act).
std::string QueryWhere(const ConversationQuery& q);
void BindQueryPhases(Statement& st, const ConversationQuery& q);
Status CheckPhasesExist(Database& db, const ConversationQuery& q);
Status ReadDialogTasks(const Statement& st, int task_col, int64_t dialog, dialog::TaskValues* drawn,
                       std::optional<dialog::TaskValues>* performed);

// Dialogs that ended (the agent acted, or the worker exited) in the phases, in
// store order. Errors: a phase that does not exist, a stored task that is not
// a task (named by dialog id), SQLite errors.
Result<learning::Conversations> LoadConversations(Database& db, const ConversationQuery& query);

}  // namespace gda::store

#endif  // GDA_SERVER_STORE_CONVERSATION_TABLES_H_
