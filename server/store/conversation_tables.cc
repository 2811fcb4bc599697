#include "server/store/conversation_tables.h"

#include <unordered_map>

#include "server/store/turn_record.h"

namespace gda::store {
std::string QueryWhere(const ConversationQuery& q) {
  std::string w = " WHERE 1";
  if (!q.phases.empty()) {
    w += " AND a.phase IN (";
    for (size_t i = 0; i < q.phases.size(); ++i) w += i ? ", ?" : "?";
    w += ")";
  }
  if (!q.include_pilot) w += " AND a.mode <> 'pilot'";
  return w;
}

void BindQueryPhases(Statement& st, const ConversationQuery& q) {
  for (size_t i = 0; i < q.phases.size(); ++i) st.Bind(static_cast<int>(i + 1), q.phases[i]);
}

Status CheckPhasesExist(Database& db, const ConversationQuery& q) {
  for (const std::string& p : q.phases) {
    auto st = db.Prepare("SELECT 1 FROM phases WHERE name = ?");
    if (!st.ok()) return st.status();
    st->Bind(1, p);
    if (!st->Step()) return st->status().ok() ? Status::NotFound("no phase '" + p + "'") : st->status();
  }
  return Status::Ok();
}

Status ReadDialogTasks(const Statement& st, int task_col, int64_t dialog, dialog::TaskValues* drawn,
                       std::optional<dialog::TaskValues>* performed) {
  auto task = learning::TaskFromJson(nlohmann::json::parse(st.ColumnText(task_col), nullptr, false));
  if (!task.ok()) return Status::Corruption("dialog " + std::to_string(dialog) + ": task: " + task.status().message());
  *drawn = std::move(*task);
  if (!st.ColumnIsNull(task_col + 1)) {
    auto chosen = learning::TaskFromJson(nlohmann::json::parse(st.ColumnText(task_col + 1), nullptr, false));
    if (chosen.ok()) *performed = std::move(*chosen);
  }
  return Status::Ok();
}

Result<learning::Conversations> LoadConversations(Database& db, const ConversationQuery& query) {
  if (query.phases.empty()) return Status::InvalidArgument("no phases given");
  GDA_RETURN_IF_ERROR(CheckPhasesExist(db, query));
  learning::Conversations out;
  std::unordered_map<int64_t, size_t> index;  // dialog id -> position in out.dialogs
  {
    auto st = db.Prepare(
        "SELECT d.id, a.worker_id, a.phase, d.task, d.chosen FROM dialogs d JOIN assignments a ON a.id = d.assignment" +
        QueryWhere(query) + " AND d.status IN ('done', 'exited') ORDER BY d.id");
    if (!st.ok()) return st.status();
    BindQueryPhases(*st, query);
    while (st->Step()) {
      learning::FinishedDialog d;
      d.id = st->ColumnInt(0);
      d.worker = st->ColumnText(1);
      d.phase = st->ColumnText(2);
      GDA_RETURN_IF_ERROR(ReadDialogTasks(*st, 3, d.id, &d.drawn, &d.performed));
      index[d.id] = out.dialogs.size();
      out.dialogs.push_back(std::move(d));
    }
    if (!st->status().ok()) return st->status();
  }
  {
    auto st = db.Prepare(
        "SELECT t.dialog, t.record, COALESCE(t.input, ''), t.output FROM turns t JOIN dialogs d ON d.id = t.dialog "
        "JOIN assignments a ON a.id = d.assignment" +
        QueryWhere(query) + " AND t.turn > 0 ORDER BY t.dialog, t.turn");
    if (!st.ok()) return st.status();
    BindQueryPhases(*st, query);
    while (st->Step()) {
      auto it = index.find(st->ColumnInt(0));
      if (it == index.end()) continue;  // a dialog still open
      learning::AddTurn(ReadStoredRecord(st->ColumnText(1), st->ColumnText(2), st->ColumnText(3)),
                        &out.dialogs[it->second]);
    }
    if (!st->status().ok()) return st->status();
  }
  const std::string from =
      " JOIN turns t ON t.id = x.turn JOIN dialogs d ON d.id = t.dialog JOIN assignments a ON a.id = d.assignment";
  {
    auto st = db.Prepare("SELECT x.predicate, x.oidx, x.label, a.worker_id, a.phase FROM concept_labels x" + from +
                         QueryWhere(query) + " ORDER BY x.id");
    if (!st.ok()) return st.status();
    BindQueryPhases(*st, query);
    while (st->Step())
      out.labels.push_back({st->ColumnText(0), static_cast<int>(st->ColumnInt(1)), st->ColumnInt(2) != 0,
                            st->ColumnText(3), st->ColumnText(4)});
    if (!st->status().ok()) return st->status();
  }
  {
    auto st = db.Prepare("SELECT x.new_word, x.neighbor, x.answer, a.worker_id, a.phase FROM synonymy_answers x" + from +
                         QueryWhere(query) + " ORDER BY x.id");
    if (!st.ok()) return st.status();
    BindQueryPhases(*st, query);
    while (st->Step())
      out.synonymy.push_back(
          {st->ColumnText(0), st->ColumnText(1), st->ColumnInt(2) != 0, st->ColumnText(3), st->ColumnText(4)});
    if (!st->status().ok()) return st->status();
  }
  return out;
}

}  // namespace gda::store
