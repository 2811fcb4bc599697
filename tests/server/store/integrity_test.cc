// Integrity at start: CheckDatabaseFile refuses a 0-byte or damaged file and
// names the newest backup beside it; sessions a crash left open are closed;
// completion codes are counted (the secret may be made only when there are none).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "server/store/database.h"
#include "server/store/hit_tables.h"
#include "server/store/migrations.h"
#include "server/store/phase_tables.h"

namespace gda::store {
namespace {

namespace fs = std::filesystem;

class IntegrityTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("gda_integrity_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "gda.sqlite3").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  std::unique_ptr<Database> Migrated() {
    auto db = Database::Open(path_);
    EXPECT_TRUE(db.ok());
    auto m = ReadMigrations(GDA_TEST_MIGRATIONS_DIR);
    EXPECT_TRUE(m.ok());
    EXPECT_TRUE(ApplyMigrations(**db, *m).ok());
    return std::move(*db);
  }
  fs::path dir_;
  std::string path_;
};

TEST_F(IntegrityTest, MissingFileIsAFreshStart) { EXPECT_TRUE(CheckDatabaseFile(path_).ok()); }

TEST_F(IntegrityTest, HealthyDatabasePasses) {
  Migrated().reset();
  EXPECT_TRUE(CheckDatabaseFile(path_).ok()) << CheckDatabaseFile(path_).message();
}

TEST_F(IntegrityTest, ZeroByteFileIsRefusedWithItsPath) {
  std::ofstream(path_).close();
  Status s = CheckDatabaseFile(path_);
  ASSERT_FALSE(s.ok());
  EXPECT_EQ(s.code(), StatusCode::kCorruption);
  EXPECT_NE(s.message().find(path_), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("0 bytes"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find("no backup"), std::string::npos) << s.message();
}

TEST_F(IntegrityTest, RefusalNamesTheNewestBackup) {
  std::ofstream(path_).close();
  std::ofstream(path_ + ".bak.1") << "old";
  std::ofstream(path_ + "-shm") << "not a backup";
  fs::last_write_time(path_ + ".bak.1", fs::file_time_type::clock::now() - std::chrono::hours(2));
  std::ofstream(path_ + ".2026-12-14.bak") << "newer";
  Status s = CheckDatabaseFile(path_);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find(path_ + ".2026-12-14.bak"), std::string::npos) << s.message();
}

TEST_F(IntegrityTest, GarbageFileIsRefused) {
  std::ofstream(path_) << std::string(8192, 'x');
  Status s = CheckDatabaseFile(path_);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("damaged"), std::string::npos) << s.message();
}

TEST_F(IntegrityTest, DamagedPagesFailQuickCheck) {
  {
    auto db = Migrated();
    ASSERT_TRUE(db->Exec("PRAGMA wal_checkpoint(TRUNCATE); PRAGMA journal_mode=DELETE;").ok());
    ASSERT_TRUE(db->Exec("CREATE TABLE filler(x TEXT); WITH RECURSIVE n(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM n "
                         "WHERE i < 2000) INSERT INTO filler SELECT printf('%0200d', i) FROM n;").ok());
  }
  const auto size = fs::file_size(path_);
  ASSERT_GT(size, 40000u);
  {
    std::fstream f(path_, std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(size / 2) & ~4095);  // a whole page in the middle: b-tree garbage
    f << std::string(4096, '\x5a');
  }
  Status s = CheckDatabaseFile(path_);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("damaged"), std::string::npos) << s.message();
  EXPECT_NE(s.message().find(path_), std::string::npos);
}

TEST_F(IntegrityTest, SessionsLeftOpenAreClosedAndCodesCounted) {
  auto db = Migrated();
  PhaseRow p;
  p.name = "p";
  p.conditions = {{"initial", "s0"}};
  ASSERT_TRUE(InsertPhase(*db, p).ok());
  AssignmentRow a;
  a.assignment_id = "A";
  a.worker_id = "W";
  a.phase = "p";
  a.mode = "mturk";
  a.condition = "initial";
  a.snapshot_id = "s0";
  std::vector<DialogRow> dialogs;
  ASSERT_TRUE(InsertAssignment(*db, a, dialogs).ok());
  auto s1 = InsertSession(*db, a.id, "r", "ua");
  auto s2 = InsertSession(*db, a.id, "r", "ua");
  ASSERT_TRUE(s1.ok() && s2.ok());
  ASSERT_TRUE(EndSession(*db, *s1, "closed by peer").ok());
  auto closed = CloseSessionsLeftOpen(*db);
  ASSERT_TRUE(closed.ok());
  EXPECT_EQ(*closed, 1);
  auto st = db->Prepare("SELECT end_reason, ended_at IS NOT NULL FROM sessions ORDER BY id");
  ASSERT_TRUE(st.ok());
  ASSERT_TRUE(st->Step());
  EXPECT_EQ(st->ColumnText(0), "closed by peer");
  ASSERT_TRUE(st->Step());
  EXPECT_EQ(st->ColumnText(0), "server restart");
  EXPECT_EQ(st->ColumnInt(1), 1);
  EXPECT_EQ(*CloseSessionsLeftOpen(*db), 0);

  EXPECT_EQ(*CountCompletionCodes(*db), 0);
  ASSERT_TRUE(db->Exec("UPDATE assignments SET completion_code = 'GDA-0123'").ok());
  EXPECT_EQ(*CountCompletionCodes(*db), 1);
}

}  // namespace
}  // namespace gda::store
