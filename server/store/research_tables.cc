#include "server/store/research_tables.h"

#include <unordered_map>

#include "server/store/turn_record.h"

namespace gda::store {
namespace {

std::string Text(const Statement& st, int col) { return st.ColumnIsNull(col) ? std::string() : st.ColumnText(col); }

}  // namespace

Result<std::vector<std::string>> PhaseNames(Database& db) {
  auto st = db.Prepare("SELECT name FROM phases ORDER BY created_at, rowid");
  if (!st.ok()) return st.status();
  std::vector<std::string> out;
  while (st->Step()) out.push_back(st->ColumnText(0));
  if (!st->status().ok()) return st->status();
  return out;
}

Result<ResearchData> LoadResearchData(Database& db, const ConversationQuery& query, bool with_turns) {
  GDA_RETURN_IF_ERROR(CheckPhasesExist(db, query));
  ResearchData out;
  {
    auto st = db.Prepare(
        "SELECT a.id, a.assignment_id, a.hit_id, a.worker_id, a.phase, a.mode, a.condition, a.snapshot_id, a.stage, "
        "a.completion_code, a.imported_from FROM assignments a" +
        QueryWhere(query) + " ORDER BY a.id");
    if (!st.ok()) return st.status();
    BindQueryPhases(*st, query);
    while (st->Step())
      out.assignments.push_back({st->ColumnInt(0), Text(*st, 1), Text(*st, 2), Text(*st, 3), Text(*st, 4),
                                 Text(*st, 5), Text(*st, 6), Text(*st, 7), Text(*st, 8), Text(*st, 9), Text(*st, 10)});
    if (!st->status().ok()) return st->status();
  }
  std::unordered_map<int64_t, size_t> index;
  {
    auto st = db.Prepare(
        "SELECT d.id, a.id, a.assignment_id, a.worker_id, a.phase, a.condition, d.position, d.task_type, d.status, "
        "d.task, d.chosen FROM dialogs d JOIN assignments a ON a.id = d.assignment" +
        QueryWhere(query) + " ORDER BY d.id");
    if (!st.ok()) return st.status();
    BindQueryPhases(*st, query);
    while (st->Step()) {
      learning::RecordedDialog d;
      d.id = st->ColumnInt(0);
      d.assignment = st->ColumnInt(1);
      d.assignment_id = Text(*st, 2);
      d.worker = Text(*st, 3);
      d.phase = Text(*st, 4);
      d.condition = Text(*st, 5);
      d.position = static_cast<int>(st->ColumnInt(6));
      d.task_type = Text(*st, 7);
      d.status = Text(*st, 8);
      GDA_RETURN_IF_ERROR(ReadDialogTasks(*st, 9, d.id, &d.drawn, &d.performed));
      index[d.id] = out.dialogs.size();
      out.dialogs.push_back(std::move(d));
    }
    if (!st->status().ok()) return st->status();
  }
  if (with_turns) {
    auto st = db.Prepare(
        "SELECT t.dialog, t.record, COALESCE(t.input, ''), t.output FROM turns t JOIN dialogs d ON d.id = t.dialog "
        "JOIN assignments a ON a.id = "
        "d.assignment" +
        QueryWhere(query) + " AND t.turn > 0 ORDER BY t.dialog, t.turn");
    if (!st.ok()) return st.status();
    BindQueryPhases(*st, query);
    while (st->Step()) {
      auto it = index.find(st->ColumnInt(0));
      if (it == index.end()) continue;
      out.dialogs[it->second].turns.push_back(ReadStoredRecord(st->ColumnText(1), st->ColumnText(2), st->ColumnText(3)));
    }
    if (!st->status().ok()) return st->status();
  }
  {
    auto st = db.Prepare(
        "SELECT a.id, a.worker_id, a.phase, a.condition, s.tasks_easy, s.understood, s.frustrated, s.object_qs, "
        "s.use_navigation, s.use_delivery, s.use_relocation, s.comment FROM surveys s JOIN assignments a ON a.id = "
        "s.assignment" +
        QueryWhere(query) + " ORDER BY a.id");
    if (!st.ok()) return st.status();
    BindQueryPhases(*st, query);
    while (st->Step()) {
      StoredSurvey s{st->ColumnInt(0), Text(*st, 1), Text(*st, 2), Text(*st, 3), {}, Text(*st, 11)};
      for (int i = 0; i < 7; ++i)
        if (!st->ColumnIsNull(4 + i)) s.likert[i] = static_cast<int>(st->ColumnInt(4 + i)) + 1;  // stored 0..6
      out.surveys.push_back(std::move(s));
    }
    if (!st->status().ok()) return st->status();
  }
  return out;
}

}  // namespace gda::store
