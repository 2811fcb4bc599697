// The gathered WAL writes (wal_write_buffer.h): a commit is in the -wal file
// when it returns, so that a reader on another connection of the default VFS
// (another process: export, the nightly retrain) sees it at once; a
// transaction too big for the page cache (its pages spill into the log before
// the commit), a rolled-back one, and a checkpoint lose nothing.
#include <gtest/gtest.h>
#include <sqlite3.h>

#include <filesystem>

#include "server/store/database.h"
#include "server/store/wal_write_buffer.h"

namespace gda::store {
namespace {

namespace fs = std::filesystem;

class WalWriteBufferTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("gda_walbuf_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "gda.sqlite3").string();
    auto db = Database::Open(path_);
    ASSERT_TRUE(db.ok()) << db.status().message();
    db_ = std::move(*db);
    ASSERT_TRUE(db_->Exec("CREATE TABLE t (id INTEGER PRIMARY KEY, body TEXT NOT NULL)").ok());
  }
  void TearDown() override {
    db_.reset();
    fs::remove_all(dir_);
  }
  // Rows and their total length as a plain connection (default VFS) reads them.
  std::pair<int64_t, int64_t> ReadElsewhere() {
    sqlite3* other = nullptr;
    EXPECT_EQ(sqlite3_open_v2(path_.c_str(), &other, SQLITE_OPEN_READONLY, nullptr), SQLITE_OK);
    sqlite3_stmt* st = nullptr;
    EXPECT_EQ(sqlite3_prepare_v2(other, "SELECT COUNT(*), COALESCE(SUM(LENGTH(body)), 0) FROM t", -1, &st, nullptr),
              SQLITE_OK);
    EXPECT_EQ(sqlite3_step(st), SQLITE_ROW);
    std::pair<int64_t, int64_t> out{sqlite3_column_int64(st, 0), sqlite3_column_int64(st, 1)};
    sqlite3_finalize(st);
    sqlite3_close(other);
    return out;
  }
  Status Insert(int rows, int bytes) {
    for (int i = 0; i < rows; ++i) {
      auto st = db_->PrepareCached("INSERT INTO t(body) VALUES (?)");
      if (!st.ok()) return st.status();
      GDA_RETURN_IF_ERROR(st->Bind(1, std::string(bytes, static_cast<char>('a' + i % 26))).Run());
    }
    return Status::Ok();
  }
  fs::path dir_;
  std::string path_;
  std::unique_ptr<Database> db_;
};

// Registered once (Database::Open names it; the tests below run through it).
TEST_F(WalWriteBufferTest, TheVfsIsRegistered) { EXPECT_STREQ(WalWriteBufferVfs(), "gda-wal"); }

TEST_F(WalWriteBufferTest, EachCommitIsInTheLogWhenItReturns) {
  for (int i = 1; i <= 20; ++i) {
    ASSERT_TRUE(db_->Exec("BEGIN IMMEDIATE").ok());
    ASSERT_TRUE(Insert(3, 1500).ok());
    ASSERT_TRUE(db_->Exec("COMMIT").ok());
    EXPECT_EQ(ReadElsewhere(), std::make_pair(int64_t{3} * i, int64_t{4500} * i));
  }
}

TEST_F(WalWriteBufferTest, ATransactionThatSpillsAndOneRolledBackLoseNothing) {
  ASSERT_TRUE(db_->Exec("PRAGMA cache_size=10").ok());  // 40 KB: the pages below spill before the commit
  ASSERT_TRUE(db_->Exec("BEGIN IMMEDIATE").ok());
  Status s = Insert(400, 3000);
  ASSERT_TRUE(s.ok()) << s.message();
  ASSERT_TRUE(db_->Exec("COMMIT").ok());
  EXPECT_EQ(ReadElsewhere(), std::make_pair(int64_t{400}, int64_t{1200000}));
  ASSERT_TRUE(db_->Exec("BEGIN IMMEDIATE").ok());
  ASSERT_TRUE(Insert(400, 3000).ok());
  ASSERT_TRUE(db_->Exec("ROLLBACK").ok());
  ASSERT_TRUE(db_->Exec("BEGIN IMMEDIATE").ok());
  ASSERT_TRUE(Insert(5, 100).ok());
  ASSERT_TRUE(db_->Exec("COMMIT").ok());
  EXPECT_EQ(ReadElsewhere(), std::make_pair(int64_t{405}, int64_t{1200500}));
  ASSERT_TRUE(db_->CheckpointPassive().ok());
  ASSERT_TRUE(db_->Exec("PRAGMA wal_checkpoint(TRUNCATE)").ok());
  EXPECT_EQ(ReadElsewhere(), std::make_pair(int64_t{405}, int64_t{1200500}));
  db_.reset();  // and reopened: the file alone holds it all
  EXPECT_EQ(ReadElsewhere(), std::make_pair(int64_t{405}, int64_t{1200500}));
}

}  // namespace
}  // namespace gda::store
