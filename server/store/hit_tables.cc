#include "server/store/hit_tables.h"

#include <algorithm>
#include <chrono>
#include <ctime>
#include <vector>

#include "server/store/turn_record.h"

namespace gda::store {

const std::array<const char*, 7> kSurveyItems = {"tasks_easy",     "understood",   "frustrated",    "object_qs",
                                                 "use_navigation", "use_delivery", "use_relocation"};

std::string NowIso() {
  auto now = std::chrono::system_clock::now();
  auto ms = std::chrono::duration_cast<std::chrono::milliseconds>(now.time_since_epoch()).count() % 1000;
  std::time_t t = std::chrono::system_clock::to_time_t(now);
  // The seconds' text changes once a second: formatted then (strftime and
  // snprintf were 1 % of a served turn), the milliseconds every call.
  thread_local std::time_t formatted_second = -1;
  thread_local char seconds[32];
  if (t != formatted_second) {
    std::tm tm{};
    gmtime_r(&t, &tm);
    std::strftime(seconds, sizeof seconds, "%Y-%m-%dT%H:%M:%S", &tm);
    formatted_second = t;
  }
  std::string out = seconds;
  const int m = static_cast<int>(ms);
  out += '.';
  out += static_cast<char>('0' + m / 100);
  out += static_cast<char>('0' + m / 10 % 10);
  out += static_cast<char>('0' + m % 10);
  out += 'Z';
  return out;
}

namespace {

nlohmann::json ParseOrNull(const std::string& text) {
  if (text.empty()) return nullptr;
  return nlohmann::json::parse(text, nullptr, /*allow_exceptions=*/false);
}

// Binds text, or NULL for a null JSON value.
void BindJson(Statement& st, int i, const nlohmann::json& j) {
  if (j.is_null()) st.BindNull(i);
  else st.Bind(i, j.dump());
}

}  // namespace

Result<std::optional<AssignmentRow>> FindAssignment(Database& db, const std::string& assignment_id) {
  auto st = db.PrepareCached(
      "SELECT id, assignment_id, hit_id, worker_id, phase, mode, condition, snapshot_id, turk_submit_to, seed, stage, "
      "task_index, COALESCE(completion_code, '') FROM assignments WHERE assignment_id = ?");
  if (!st.ok()) return st.status();
  st->Bind(1, assignment_id);
  if (!st->Step()) {
    if (!st->status().ok()) return st->status();
    return std::optional<AssignmentRow>();
  }
  AssignmentRow r;
  r.id = st->ColumnInt(0);
  r.assignment_id = st->ColumnText(1);
  r.hit_id = st->ColumnText(2);
  r.worker_id = st->ColumnText(3);
  r.phase = st->ColumnText(4);
  r.mode = st->ColumnText(5);
  r.condition = st->ColumnText(6);
  r.snapshot_id = st->ColumnText(7);
  r.turk_submit_to = st->ColumnText(8);
  r.seed = st->ColumnInt(9);
  r.stage = st->ColumnText(10);
  r.task_index = static_cast<int>(st->ColumnInt(11));
  r.completion_code = st->ColumnText(12);
  return std::optional<AssignmentRow>(std::move(r));
}

Result<bool> WorkerHasOtherAssignment(Database& db, const std::string& worker_id, const std::string& assignment_id) {
  auto st = db.PrepareCached("SELECT COUNT(*) FROM assignments WHERE worker_id = ? AND assignment_id <> ?");
  if (!st.ok()) return st.status();
  st->Bind(1, worker_id).Bind(2, assignment_id);
  if (!st->Step()) return st->status().ok() ? Status::IoError("count returned no row") : st->status();
  return st->ColumnInt(0) > 0;
}

Result<std::vector<nlohmann::json>> DialogStatesOfWorker(Database& db, const std::string& worker_id,
                                                         const std::string& assignment_id) {
  auto st = db.PrepareCached(
      "SELECT d.state FROM dialogs d JOIN assignments a ON d.assignment = a.id "
      "WHERE a.worker_id = ? AND a.assignment_id <> ? AND d.state IS NOT NULL ORDER BY a.id, d.position");
  if (!st.ok()) return st.status();
  st->Bind(1, worker_id).Bind(2, assignment_id);
  std::vector<nlohmann::json> out;
  while (st->Step()) {
    nlohmann::json state = ParseOrNull(st->ColumnText(0));
    if (!state.is_null()) out.push_back(std::move(state));
  }
  if (!st->status().ok()) return st->status();
  return out;
}

Status InsertAssignment(Database& db, AssignmentRow& row, std::vector<DialogRow>& dialogs) {
  auto w = db.PrepareCached("INSERT OR IGNORE INTO workers(id) VALUES (?)");
  if (!w.ok()) return w.status();
  GDA_RETURN_IF_ERROR(w->Bind(1, row.worker_id).Run());
  auto a = db.PrepareCached(
      "INSERT INTO assignments(assignment_id, hit_id, worker_id, phase, mode, condition, snapshot_id, turk_submit_to, "
      "seed, stage, task_index) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!a.ok()) return a.status();
  a->Bind(1, row.assignment_id).Bind(2, row.hit_id).Bind(3, row.worker_id).Bind(4, row.phase).Bind(5, row.mode);
  a->Bind(6, row.condition).Bind(7, row.snapshot_id).Bind(8, row.turk_submit_to).Bind(9, row.seed);
  a->Bind(10, row.stage).Bind(11, static_cast<int64_t>(row.task_index));
  GDA_RETURN_IF_ERROR(a->Run());
  row.id = db.LastInsertId();
  for (DialogRow& d : dialogs) {
    auto st = db.PrepareCached("INSERT INTO dialogs(assignment, position, task_type, task, status) VALUES (?, ?, ?, ?, ?)");
    if (!st.ok()) return st.status();
    st->Bind(1, row.id).Bind(2, static_cast<int64_t>(d.position)).Bind(3, d.task_type).Bind(4, d.task.dump());
    GDA_RETURN_IF_ERROR(st->Bind(5, d.status).Run());
    d.id = db.LastInsertId();
  }
  return Status::Ok();
}

Status SetStage(Database& db, int64_t assignment, const std::string& stage, int task_index) {
  auto st = db.PrepareCached("UPDATE assignments SET stage = ?, task_index = ? WHERE id = ?");
  if (!st.ok()) return st.status();
  return st->Bind(1, stage).Bind(2, static_cast<int64_t>(task_index)).Bind(3, assignment).Run();
}

namespace {
// A dialog's turns as stored: its row's count is only brought up to date when
// the row changes for another reason (InsertTurn), so the turns table decides.
constexpr const char* kTurnsStored =
    "MAX(dialogs.turns, (SELECT COALESCE(MAX(t.turn) + 1, 0) FROM turns t WHERE t.dialog = dialogs.id))";
}  // namespace

Result<std::vector<DialogRow>> LoadDialogs(Database& db, int64_t assignment) {
  auto st = db.PrepareCached(
      "SELECT id, position, task_type, task, status, " + std::string(kTurnsStored) +
      ", COALESCE(state, ''), COALESCE(state_turn, turns - 1) FROM dialogs WHERE assignment = ? ORDER BY position");
  if (!st.ok()) return st.status();
  st->Bind(1, assignment);
  std::vector<DialogRow> out;
  while (st->Step()) {
    DialogRow d;
    d.id = st->ColumnInt(0);
    d.position = static_cast<int>(st->ColumnInt(1));
    d.task_type = st->ColumnText(2);
    d.task = ParseOrNull(st->ColumnText(3));
    d.status = st->ColumnText(4);
    d.turns = static_cast<int>(st->ColumnInt(5));
    d.state = ParseOrNull(st->ColumnText(6));
    d.state_turn = d.state.is_null() ? -1 : static_cast<int>(st->ColumnInt(7));
    out.push_back(std::move(d));
  }
  if (!st->status().ok()) return st->status();
  return out;
}

namespace {

Result<std::vector<TurnRow>> ReadTurns(Database& db, int64_t dialog, bool whole_records) {
  auto st = db.PrepareCached(
      "SELECT turn, COALESCE(input, ''), output, received_at, replied_at, record FROM turns WHERE dialog = ? "
      "ORDER BY turn");
  if (!st.ok()) return st.status();
  st->Bind(1, dialog);
  std::vector<TurnRow> out;
  while (st->Step()) {
    TurnRow t;
    t.turn = static_cast<int>(st->ColumnInt(0));
    const std::string input = st->ColumnText(1), output = st->ColumnText(2);
    t.input = ParseOrNull(input);
    t.output = ReadStoredOutput(output);
    t.received_at = st->ColumnText(3);
    t.replied_at = st->ColumnText(4);
    t.record = whole_records ? ReadStoredRecord(st->ColumnText(5), input, output)
                             : nlohmann::json::parse(st->ColumnText(5), nullptr, /*allow_exceptions=*/false);
    out.push_back(std::move(t));
  }
  if (!st->status().ok()) return st->status();
  return out;
}

}  // namespace

Result<std::vector<TurnRow>> LoadTurns(Database& db, int64_t dialog) { return ReadTurns(db, dialog, true); }

Result<std::vector<TurnRow>> LoadTurnsWithStoredRecords(Database& db, int64_t dialog) {
  return ReadTurns(db, dialog, false);
}

Status SetDialogStatus(Database& db, int64_t dialog, const std::string& status) {
  auto st = db.PrepareCached(
      "UPDATE dialogs SET status = ?, turns = " + std::string(kTurnsStored) +
      ", started_at = COALESCE(started_at, strftime('%Y-%m-%dT%H:%M:%fZ','now')), "
      "ended_at = CASE WHEN ? THEN strftime('%Y-%m-%dT%H:%M:%fZ','now') END WHERE id = ?");
  if (!st.ok()) return st.status();
  // Decided here: an IN list in the statement would be a temporary b-tree on every run.
  const bool ended = status == "done" || status == "exited" || status == "answered";
  return st->Bind(1, status).Bind(2, static_cast<int64_t>(ended)).Bind(3, dialog).Run();
}

namespace {
// At most this many labels share one INSERT (InsertRows' cached_rows).
constexpr size_t kLabelsPerStatement = 16;

// The turn's labels and synonymy answers (its record's), into their tables.
Status InsertTurnRows(Database& db, const TurnWrite& t, int64_t turn_id) {
  if (!t.record.is_object()) return Status::Ok();
  if (auto labels = t.record.find("labels"); labels != t.record.end() && labels->is_array()) {
    // One statement for the turn's labels (a shake of the head labels all 8
    // nearby objects): each statement run costs SQLite more than a row does.
    std::vector<SqlValue> rows;
    for (const auto& l : *labels) {
      if (!l.is_object() || !l.value("predicate", nlohmann::json()).is_string()) continue;
      rows.insert(rows.end(), {turn_id, l["predicate"].get<std::string>(), l.value("oidx", int64_t{-1}),
                               int64_t{l.value("label", false) ? 1 : 0}});
    }
    GDA_RETURN_IF_ERROR(InsertRows(db, "INSERT INTO concept_labels(turn, predicate, oidx, label) VALUES ", 4, rows,
                                   kLabelsPerStatement));
  }
  if (auto syn = t.record.find("synonymy"); syn != t.record.end() && syn->is_array()) {
    for (const auto& s : *syn) {
      if (!s.is_object()) continue;
      auto ins = db.PrepareCached("INSERT INTO synonymy_answers(turn, new_word, neighbor, answer) VALUES (?, ?, ?, ?)");
      if (!ins.ok()) return ins.status();
      ins->Bind(1, turn_id).Bind(2, s.value("new_word", std::string())).Bind(3, s.value("neighbor", std::string()));
      GDA_RETURN_IF_ERROR(ins->Bind(4, static_cast<int64_t>(s.value("answer", false) ? 1 : 0)).Run());
    }
  }
  return Status::Ok();
}

}  // namespace

Status InsertTurn(Database& db, const TurnWrite& t) {
  auto st = db.PrepareCached(
      "INSERT INTO turns(dialog, turn, session, input, output, record, received_at, agent_ms) "
      "VALUES (?, ?, ?, ?, ?, ?, ?, ?)");
  if (!st.ok()) return st.status();
  st->Bind(1, t.dialog).Bind(2, static_cast<int64_t>(t.turn));
  if (t.session > 0) st->Bind(3, t.session);
  else st->BindNull(3);
  if (!t.input_text.empty() && t.input_text != "null") st->Bind(4, t.input_text);
  else BindJson(*st, 4, t.input);
  thread_local std::string record, output;  // the writer thread's buffers, reused turn after turn
  WriteStoredRecord(t.record, t.stored_belief, t.stored_understanding, &record);
  if (!t.output.is_null()) WriteStoredOutput(t.output, &output);
  else output = t.output_text;
  st->Bind(5, output).Bind(6, record).Bind(7, t.received_at).Bind(8, t.agent_ms);
  GDA_RETURN_IF_ERROR(st->Run());
  const int64_t turn_id = db.LastInsertId();
  // The state only with a snapshot; otherwise the dialog row keeps the last one.
  const bool snapshot = !t.state.is_null() || !t.state_text.empty();
  const bool set_status = t.row_status != t.dialog_status;
  // A turn in the middle of a dialog would change nothing of the dialog's row
  // but its count of turns, which readers take from the turns table
  // (kTurnsStored): the row is left as it is, one page less to write a turn.
  if (t.turn > 0 && !set_status && !snapshot && t.chosen.is_null()) return InsertTurnRows(db, t, turn_id);
  auto d = db.PrepareCached(std::string("UPDATE dialogs SET turns = ?, chosen = ?, ") +
                      (set_status ? "status = ?, " : "") + (snapshot ? "state = ?, state_turn = ?, " : "") +
                      "started_at = COALESCE(started_at, strftime('%Y-%m-%dT%H:%M:%fZ','now')), "
                      "ended_at = CASE WHEN ? = 'done' THEN strftime('%Y-%m-%dT%H:%M:%fZ','now') END WHERE id = ?");
  if (!d.ok()) return d.status();
  d->Bind(1, static_cast<int64_t>(t.turn + 1));
  BindJson(*d, 2, t.chosen);
  int next = 3;
  if (set_status) d->Bind(next++, t.dialog_status);
  if (snapshot) {
    d->Bind(next, t.state_text.empty() ? t.state.dump() : t.state_text).Bind(next + 1, static_cast<int64_t>(t.turn));
    next += 2;
  }
  GDA_RETURN_IF_ERROR(d->Bind(next, t.dialog_status).Bind(next + 1, t.dialog).Run());
  return InsertTurnRows(db, t, turn_id);
}

Status SaveDialogState(Database& db, int64_t dialog, const nlohmann::json& state, int state_turn) {
  return SaveDialogStateText(db, dialog, state.dump(), state_turn);
}

Status SaveDialogStateText(Database& db, int64_t dialog, const std::string& state, int state_turn) {
  auto st = db.PrepareCached("UPDATE dialogs SET state = ?, state_turn = ? WHERE id = ? AND " +
                             std::string(kTurnsStored) + " = ?");
  if (!st.ok()) return st.status();
  return st->Bind(1, state).Bind(2, static_cast<int64_t>(state_turn)).Bind(3, dialog)
      .Bind(4, static_cast<int64_t>(state_turn + 1)).Run();
}

Status SaveInitAnswer(Database& db, int64_t dialog, const std::string& command, const std::string& rephrasing) {
  auto st = db.PrepareCached(
      "UPDATE dialogs SET command = ?, rephrasing = ?, status = 'answered', "
      "started_at = COALESCE(started_at, strftime('%Y-%m-%dT%H:%M:%fZ','now')), "
      "ended_at = strftime('%Y-%m-%dT%H:%M:%fZ','now') WHERE id = ?");
  if (!st.ok()) return st.status();
  return st->Bind(1, command).Bind(2, rephrasing).Bind(3, dialog).Run();
}

Result<int64_t> InsertSession(Database& db, int64_t assignment, const std::string& remote, const std::string& user_agent) {
  auto st = db.PrepareCached("INSERT INTO sessions(assignment, remote, user_agent) VALUES (?, ?, ?)");
  if (!st.ok()) return st.status();
  Status s = st->Bind(1, assignment).Bind(2, remote).Bind(3, user_agent).Run();
  if (!s.ok()) return s;
  return db.LastInsertId();
}

Status EndSession(Database& db, int64_t session, const std::string& reason) {
  auto st = db.PrepareCached(
      "UPDATE sessions SET ended_at = strftime('%Y-%m-%dT%H:%M:%fZ','now'), end_reason = ? WHERE id = ? AND "
      "ended_at IS NULL");
  if (!st.ok()) return st.status();
  return st->Bind(1, reason).Bind(2, session).Run();
}

Result<int64_t> CloseSessionsLeftOpen(Database& db) {
  GDA_RETURN_IF_ERROR(db.Exec(
      "UPDATE sessions SET ended_at = strftime('%Y-%m-%dT%H:%M:%fZ','now'), end_reason = 'server restart' "
      "WHERE ended_at IS NULL"));
  return db.Changes();
}

Result<int64_t> CountCompletionCodes(Database& db) {
  auto st = db.PrepareCached("SELECT COUNT(*) FROM assignments WHERE completion_code IS NOT NULL AND completion_code != ''");
  if (!st.ok()) return st.status();
  if (!st->Step()) return st->status().ok() ? Status::IoError("sqlite: no row from COUNT(*)") : st->status();
  return st->ColumnInt(0);
}

Status SaveSurvey(Database& db, int64_t assignment, const SurveyRow& s, const std::string& code) {
  auto st = db.PrepareCached(
      "INSERT INTO surveys(assignment, tasks_easy, understood, frustrated, object_qs, use_navigation, use_delivery, "
      "use_relocation, comment) VALUES (?, ?, ?, ?, ?, ?, ?, ?, ?)");
  if (!st.ok()) return st.status();
  st->Bind(1, assignment);
  for (int i = 0; i < 7; ++i) st->Bind(2 + i, static_cast<int64_t>(s.answers[i]));
  GDA_RETURN_IF_ERROR(st->Bind(9, s.comment).Run());
  auto a = db.PrepareCached(
      "UPDATE assignments SET stage = 'submitted', completion_code = ?, "
      "submitted_at = strftime('%Y-%m-%dT%H:%M:%fZ','now') WHERE id = ?");
  if (!a.ok()) return a.status();
  return a->Bind(1, code).Bind(2, assignment).Run();
}

}  // namespace gda::store
