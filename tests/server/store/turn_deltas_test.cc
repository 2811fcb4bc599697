// Turns stored as what they add (migrations/0004_turn_deltas.sql): a turn
// without a snapshot keeps the dialog's last one and its turn, a turn with one
// replaces both, and a database written before 0004 (a state after every turn)
// reads as saved after its last turn once the migration has run.
#include <gtest/gtest.h>

#include <filesystem>

#include "server/store/hit_tables.h"
#include "server/store/migrations.h"
#include "server/store/phase_tables.h"

namespace gda::store {
namespace {

std::unique_ptr<Database> DbAtVersion(const std::string& name, int max_version) {
  std::string path = ::testing::TempDir() + "/" + name + ".sqlite3";
  std::filesystem::remove(path);
  auto db = Database::Open(path);
  EXPECT_TRUE(db.ok());
  auto m = ReadMigrations(GDA_TEST_MIGRATIONS_DIR);
  EXPECT_TRUE(m.ok());
  std::vector<Migration> upto;
  for (const Migration& x : *m)
    if (x.version <= max_version) upto.push_back(x);
  EXPECT_TRUE(ApplyMigrations(**db, upto).ok());
  return std::move(*db);
}

int64_t OneDialog(Database& db) {
  PhaseRow p;
  p.name = "p";
  p.conditions = {{"initial", "s0"}};
  EXPECT_TRUE(InsertPhase(db, p).ok());
  AssignmentRow a;
  a.assignment_id = "A";
  a.worker_id = "W";
  a.phase = "p";
  a.mode = "mturk";
  a.condition = "initial";
  a.snapshot_id = "s0";
  std::vector<DialogRow> dialogs(1);
  dialogs[0].task_type = "walking";
  dialogs[0].task = {{"action", "walk"}, {"goal", "3512"}};
  EXPECT_TRUE(InsertAssignment(db, a, dialogs).ok());
  return a.id;
}

// The dialog's row as the SQL expressions `columns` read it, on its one row.
Statement DialogColumns(Database& db, int64_t dialog, const std::string& columns) {
  auto st = db.Prepare("SELECT " + columns + " FROM dialogs WHERE id = ?");
  EXPECT_TRUE(st.ok()) << st.status().message();
  st->Bind(1, dialog);
  EXPECT_TRUE(st->Step());
  return std::move(*st);
}

TurnWrite Turn(int64_t dialog, int turn) {
  TurnWrite t;
  t.dialog = dialog;
  t.turn = turn;
  if (turn > 0) t.input = {{"kind", "no"}};
  t.output = {{"text", "turn " + std::to_string(turn)}};
  t.record = {{"turn", turn}};
  t.received_at = NowIso();
  return t;
}

TEST(TurnDeltas, ATurnWithoutASnapshotKeepsTheLastOne) {
  auto db = DbAtVersion("deltas", 1 << 30);
  const int64_t assignment = OneDialog(*db);
  const int64_t dialog = (*LoadDialogs(*db, assignment))[0].id;
  TurnWrite t0 = Turn(dialog, 0);
  t0.state = {{"step", 0}};
  ASSERT_TRUE(InsertTurn(*db, t0).ok());
  ASSERT_TRUE(InsertTurn(*db, Turn(dialog, 1)).ok());
  DialogRow d = (*LoadDialogs(*db, assignment))[0];
  EXPECT_EQ(d.turns, 2);
  EXPECT_EQ(d.state["step"], 0);
  EXPECT_EQ(d.state_turn, 0);
  TurnWrite t2 = Turn(dialog, 2);
  t2.state_text = R"({"step":2})";
  ASSERT_TRUE(InsertTurn(*db, t2).ok());
  d = (*LoadDialogs(*db, assignment))[0];
  EXPECT_EQ(d.state["step"], 2);
  EXPECT_EQ(d.state_turn, 2);
  // The stored record leaves input and output to their columns; reading puts them back.
  auto turns = LoadTurns(*db, dialog);
  ASSERT_TRUE(turns.ok());
  EXPECT_EQ((*turns)[1].record["input"]["kind"], "no");
  EXPECT_EQ((*turns)[1].record["output"]["text"], "turn 1");
  // A state saved later is taken only for the dialog's last turn.
  ASSERT_TRUE(InsertTurn(*db, Turn(dialog, 3)).ok());
  ASSERT_TRUE(SaveDialogState(*db, dialog, {{"step", 9}}, 2).ok());  // turn 3 is stored: stale, no change
  EXPECT_EQ((*LoadDialogs(*db, assignment))[0].state_turn, 2);
  ASSERT_TRUE(SaveDialogState(*db, dialog, {{"step", 3}}, 3).ok());
  d = (*LoadDialogs(*db, assignment))[0];
  EXPECT_EQ(d.state["step"], 3);
  EXPECT_EQ(d.state_turn, 3);
}

// A turn that leaves the dialog's status as the row has it does not set it
// again (no CHECK run); one that ends the dialog, or whose caller does not know
// the row's status, sets it, and the row's ended_at with it.
TEST(TurnDeltas, AStatusIsSetOnlyWhenTheTurnChangesIt) {
  auto db = DbAtVersion("status", 1 << 30);
  const int64_t assignment = OneDialog(*db);
  const int64_t dialog = (*LoadDialogs(*db, assignment))[0].id;
  ASSERT_TRUE(InsertTurn(*db, Turn(dialog, 0)).ok());  // row_status unknown: set to open
  DialogRow d = (*LoadDialogs(*db, assignment))[0];
  EXPECT_EQ(d.status, "open");
  EXPECT_EQ(d.turns, 1);
  TurnWrite t1 = Turn(dialog, 1);
  t1.row_status = "open";
  ASSERT_TRUE(InsertTurn(*db, t1).ok());
  d = (*LoadDialogs(*db, assignment))[0];
  EXPECT_EQ(d.status, "open");
  EXPECT_EQ(d.turns, 2);
  TurnWrite t2 = Turn(dialog, 2);
  t2.row_status = "open";
  t2.dialog_status = "done";
  t2.chosen = {{"action", "walk"}, {"goal", "3512"}};
  ASSERT_TRUE(InsertTurn(*db, t2).ok());
  d = (*LoadDialogs(*db, assignment))[0];
  EXPECT_EQ(d.status, "done");
  EXPECT_EQ(d.turns, 3);
  Statement ended = DialogColumns(*db, dialog, "ended_at IS NOT NULL, json_extract(chosen, '$.goal')");
  EXPECT_EQ(ended.ColumnInt(0), 1);
  EXPECT_EQ(ended.ColumnText(1), "3512");
  // The CHECK still guards a status that is set.
  TurnWrite bad = Turn(dialog, 3);
  bad.dialog_status = "finished";
  EXPECT_FALSE(InsertTurn(*db, bad).ok());
}

// Turns in the middle of a dialog leave its row alone; its turns are counted
// in the turns table, and the row's own count is right again when the dialog
// ends, however it ends (here the worker leaves after 30 turns: exited).
TEST(TurnDeltas, ADialogsTurnsAreTheStoredTurnsEvenWhenItsRowWasLeftAlone) {
  auto db = DbAtVersion("row_left", 1 << 30);
  const int64_t assignment = OneDialog(*db);
  const int64_t dialog = (*LoadDialogs(*db, assignment))[0].id;
  ASSERT_TRUE(InsertTurn(*db, Turn(dialog, 0)).ok());
  for (int turn = 1; turn <= 4; ++turn) {
    TurnWrite t = Turn(dialog, turn);
    t.row_status = "open";
    ASSERT_TRUE(InsertTurn(*db, t).ok());
  }
  EXPECT_EQ((*LoadDialogs(*db, assignment))[0].turns, 5);
  // A state saved late is still taken for the dialog's last turn only.
  ASSERT_TRUE(SaveDialogState(*db, dialog, {{"step", 3}}, 3).ok());
  EXPECT_EQ((*LoadDialogs(*db, assignment))[0].state_turn, -1);
  ASSERT_TRUE(SaveDialogState(*db, dialog, {{"step", 4}}, 4).ok());
  EXPECT_EQ((*LoadDialogs(*db, assignment))[0].state_turn, 4);
  ASSERT_TRUE(SetDialogStatus(*db, dialog, "exited").ok());
  Statement row = DialogColumns(*db, dialog, "turns, status, ended_at IS NOT NULL");
  EXPECT_EQ(row.ColumnInt(0), 5);
  EXPECT_EQ(row.ColumnText(1), "exited");
  EXPECT_EQ(row.ColumnInt(2), 1);
}

TEST(TurnDeltas, ADatabaseFromBeforeReadsAsSavedAfterItsLastTurn) {
  auto db = DbAtVersion("before_deltas", 3);
  const int64_t assignment = OneDialog(*db);
  ASSERT_TRUE(db->Exec("UPDATE dialogs SET turns = 3, status = 'open', state = '{\"step\": 2}'").ok());
  auto m = ReadMigrations(GDA_TEST_MIGRATIONS_DIR);
  ASSERT_TRUE(m.ok());
  int applied = 0, version = 0;
  ASSERT_TRUE(ApplyMigrations(*db, *m, &applied, &version).ok());
  EXPECT_GE(applied, 1);
  DialogRow d = (*LoadDialogs(*db, assignment))[0];
  EXPECT_EQ(d.state["step"], 2);
  EXPECT_EQ(d.state_turn, 2);  // turns - 1: nothing to replay
}

}  // namespace
}  // namespace gda::store
