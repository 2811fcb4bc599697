#include "server/store/store_writer.h"

#include <gtest/gtest.h>

#include <atomic>
#include <filesystem>
#include <future>
#include <thread>

#include "server/store/hit_tables.h"
#include "server/store/migrations.h"
#include "server/store/phase_tables.h"

namespace gda::store {
namespace {

std::unique_ptr<Database> FreshDb(const std::string& name) {
  std::string path = ::testing::TempDir() + "/" + name + ".sqlite3";
  std::filesystem::remove(path);
  auto db = Database::Open(path);
  EXPECT_TRUE(db.ok());
  auto m = ReadMigrations(GDA_TEST_MIGRATIONS_DIR);
  EXPECT_TRUE(m.ok());
  EXPECT_TRUE(ApplyMigrations(**db, *m).ok());
  return std::move(*db);
}

TEST(StoreWriter, CallbacksRunAfterCommitAndFailuresStayAlone) {
  StoreWriter w(FreshDb("writer"));
  PhaseRow p;
  p.name = "p";
  p.conditions = {{"initial", "s0"}};
  ASSERT_TRUE(w.Run([&](Database& db) { return InsertPhase(db, p); }).ok());
  std::atomic<int> ok{0}, failed{0};
  for (int i = 0; i < 100; ++i)
    w.Submit([i](Database& db) { return i % 10 == 0 ? Status::IoError("boom") : db.Exec("INSERT INTO workers(id) VALUES ('w" + std::to_string(i) + "')"); },
             [&](const Status& s) { (s.ok() ? ok : failed)++; });
  int count = 0;
  ASSERT_TRUE(w.Run([&](Database& db) {
    auto st = db.Prepare("SELECT COUNT(*) FROM workers");
    st->Step();
    count = static_cast<int>(st->ColumnInt(0));
    return Status::Ok();
  }).ok());
  EXPECT_EQ(ok, 90);
  EXPECT_EQ(failed, 10);
  EXPECT_EQ(count, 90);  // the failing jobs' savepoints rolled back alone
  EXPECT_LT(w.transactions(), 102u);  // grouped
}

TEST(StoreWriter, SubmitHereCommitsOnTheCallersThreadWhenIdleAndQueuesWhenBusy) {
  StoreWriter w(FreshDb("here"));
  // Idle: the job commits and its callback runs before SubmitHere returns, on this thread.
  std::thread::id ran_on;
  bool committed_first = false;
  w.SubmitHere([](Database& db) { return db.Exec("INSERT INTO workers(id) VALUES ('here')"); },
               [&](const Status& s) {
                 ran_on = std::this_thread::get_id();
                 committed_first = s.ok() && w.committed() == 1;
               });
  EXPECT_EQ(ran_on, std::this_thread::get_id());
  EXPECT_TRUE(committed_first);
  // Busy (the writer thread holds a batch): the job waits its turn there and is not lost.
  std::promise<void> hold, inside;
  std::atomic<bool> second{false};
  w.Submit([&](Database&) {
    inside.set_value();
    hold.get_future().wait();
    return Status::Ok();
  }, nullptr);
  inside.get_future().wait();
  w.SubmitHere([](Database& db) { return db.Exec("INSERT INTO workers(id) VALUES ('queued')"); },
               [&](const Status& s) { second = s.ok(); });
  EXPECT_FALSE(second);
  hold.set_value();
  ASSERT_TRUE(w.Run([](Database&) { return Status::Ok(); }).ok());
  EXPECT_TRUE(second);
  EXPECT_EQ(w.committed(), 4u);
}

// Phase "p" and worker W's assignment "A" in it, with one walking dialog.
void InsertOneDialog(Database& db, AssignmentRow* a, std::vector<DialogRow>* dialogs) {
  PhaseRow p;
  p.name = "p";
  p.conditions = {{"initial", "s0"}};
  ASSERT_TRUE(InsertPhase(db, p).ok());
  a->assignment_id = "A";
  a->worker_id = "W";
  a->phase = "p";
  a->mode = "mturk";
  a->condition = "initial";
  a->snapshot_id = "s0";
  dialogs->assign(1, DialogRow());
  (*dialogs)[0].task_type = "walking";
  (*dialogs)[0].task = {{"action", "walk"}, {"goal", "3512"}};
  ASSERT_TRUE(InsertAssignment(db, *a, *dialogs).ok());
}

TEST(HitTables, TurnStoresStateLabelsAndResumes) {
  auto db = FreshDb("tables");
  AssignmentRow a;
  std::vector<DialogRow> dialogs;
  ASSERT_NO_FATAL_FAILURE(InsertOneDialog(*db, &a, &dialogs));
  TurnWrite t;
  t.dialog = dialogs[0].id;
  t.turn = 0;
  t.output = {{"text", "What should I do?"}};
  t.record = {{"labels", {{{"predicate", "red"}, {"oidx", 3}, {"label", true}}}}};
  t.state = {{"step", 1}};
  t.received_at = NowIso();
  ASSERT_TRUE(InsertTurn(*db, t).ok());
  EXPECT_FALSE(InsertTurn(*db, t).ok());  // one row per (dialog, turn)
  auto loaded = LoadDialogs(*db, a.id);
  ASSERT_TRUE(loaded.ok());
  EXPECT_EQ((*loaded)[0].turns, 1);
  EXPECT_EQ((*loaded)[0].state["step"], 1);
  auto turns = LoadTurns(*db, dialogs[0].id);
  EXPECT_EQ((*turns)[0].output["text"], "What should I do?");
  auto st = db->Prepare("SELECT predicate, oidx, label FROM concept_labels");
  ASSERT_TRUE(st->Step());
  EXPECT_EQ(st->ColumnText(0), "red");
  auto other = WorkerHasOtherAssignment(*db, "W", "B");
  EXPECT_TRUE(*other);
  // What the worker was asked in their other HITs: assignment A's states seen from B, not from A.
  auto from_b = DialogStatesOfWorker(*db, "W", "B");
  ASSERT_TRUE(from_b.ok()) << from_b.status().message();
  ASSERT_EQ(from_b->size(), 1u);
  EXPECT_EQ((*from_b)[0]["step"], 1);
  EXPECT_TRUE(DialogStatesOfWorker(*db, "W", "A")->empty());
  EXPECT_TRUE(DialogStatesOfWorker(*db, "V", "B")->empty());
}

TEST(HitTables, EveryLabelOfATurnIsStoredInOrder) {
  // A shake of the head labels all 8 nearby objects; a turn may carry more
  // labels than one statement takes (they are inserted 16 to a statement).
  auto db = FreshDb("labels");
  AssignmentRow a;
  std::vector<DialogRow> dialogs;
  ASSERT_NO_FATAL_FAILURE(InsertOneDialog(*db, &a, &dialogs));
  const std::vector<int> counts = {8, 1, 37, 0};
  for (size_t turn = 0; turn < counts.size(); ++turn) {
    TurnWrite t;
    t.dialog = dialogs[0].id;
    t.turn = static_cast<int>(turn);
    t.output = {{"text", "Thanks."}};
    t.record = {{"labels", nlohmann::json::array()}};
    for (int k = 0; k < counts[turn]; ++k)
      t.record["labels"].push_back({{"predicate", "w" + std::to_string(turn)}, {"oidx", k}, {"label", k % 3 == 0}});
    t.record["labels"].push_back({{"oidx", 1}});  // no predicate: not a label
    t.received_at = NowIso();
    ASSERT_TRUE(InsertTurn(*db, t).ok());
  }
  auto st = db->Prepare(
      "SELECT t.turn, l.predicate, l.oidx, l.label FROM concept_labels l JOIN turns t ON t.id = l.turn ORDER BY l.id");
  ASSERT_TRUE(st.ok());
  for (size_t turn = 0; turn < counts.size(); ++turn) {
    for (int k = 0; k < counts[turn]; ++k) {
      ASSERT_TRUE(st->Step()) << "turn " << turn << " label " << k;
      EXPECT_EQ(st->ColumnInt(0), static_cast<int64_t>(turn));
      EXPECT_EQ(st->ColumnText(1), "w" + std::to_string(turn));
      EXPECT_EQ(st->ColumnInt(2), k);
      EXPECT_EQ(st->ColumnInt(3), k % 3 == 0 ? 1 : 0);
    }
  }
  EXPECT_FALSE(st->Step());
}

}  // namespace
}  // namespace gda::store
