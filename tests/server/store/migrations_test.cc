#include "server/store/migrations.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

namespace gda::store {
namespace {

namespace fs = std::filesystem;

class MigrationsTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() / ("gda_mig_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_ / "migrations");
  }
  void TearDown() override { fs::remove_all(dir_); }
  void WriteMigration(const std::string& name, const std::string& sql) { std::ofstream(dir_ / "migrations" / name) << sql; }
  std::unique_ptr<Database> OpenDb() {
    auto db = Database::Open((dir_ / "test.sqlite3").string());
    EXPECT_TRUE(db.ok()) << db.status().message();
    return std::move(*db);
  }
  int64_t Count(Database& db, const std::string& table) {
    auto st = db.Prepare("SELECT COUNT(*) FROM " + table);
    EXPECT_TRUE(st.ok());
    st->Step();
    return st->ColumnInt(0);
  }
  fs::path dir_;
};

TEST_F(MigrationsTest, ProjectMigrationsApplyToAFreshDatabaseOnce) {
  auto migrations = ReadMigrations(GDA_TEST_MIGRATIONS_DIR);
  ASSERT_TRUE(migrations.ok()) << migrations.status().message();
  auto db = OpenDb();
  int applied = -1, version = -1;
  ASSERT_TRUE(ApplyMigrations(*db, *migrations, &applied, &version).ok());
  EXPECT_EQ(applied, static_cast<int>(migrations->size()));
  EXPECT_EQ(version, migrations->back().version);
  ASSERT_TRUE(ApplyMigrations(*db, *migrations, &applied, &version).ok());
  EXPECT_EQ(applied, 0);
  EXPECT_EQ(Count(*db, "schema_migrations"), static_cast<int64_t>(migrations->size()));
}

TEST_F(MigrationsTest, DatabaseIsInWalMode) {
  auto db = OpenDb();
  auto st = db->Prepare("PRAGMA journal_mode");
  ASSERT_TRUE(st.ok());
  ASSERT_TRUE(st->Step());
  EXPECT_EQ(st->ColumnText(0), "wal");
}

TEST_F(MigrationsTest, AppliesInVersionOrder) {
  WriteMigration("0002_b.sql", "INSERT INTO t(x) VALUES (2);");
  WriteMigration("0001_a.sql", "CREATE TABLE t(x INTEGER); INSERT INTO t(x) VALUES (1);");
  auto migrations = ReadMigrations((dir_ / "migrations").string());
  ASSERT_TRUE(migrations.ok());
  auto db = OpenDb();
  ASSERT_TRUE(ApplyMigrations(*db, *migrations).ok());
  EXPECT_EQ(Count(*db, "t"), 2);
}

TEST_F(MigrationsTest, FailedMigrationLeavesNoTrace) {
  WriteMigration("0001_a.sql", "CREATE TABLE t(x INTEGER);");
  WriteMigration("0002_bad.sql", "CREATE TABLE u(y INTEGER); INSERT INTO nowhere VALUES (1);");
  auto migrations = ReadMigrations((dir_ / "migrations").string());
  ASSERT_TRUE(migrations.ok());
  auto db = OpenDb();
  Status s = ApplyMigrations(*db, *migrations);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("0002_bad.sql"), std::string::npos) << s.message();
  EXPECT_EQ(Count(*db, "schema_migrations"), 1);
  EXPECT_FALSE(db->Prepare("SELECT * FROM u").ok());  // rolled back
}

TEST_F(MigrationsTest, RefusesADatabaseNewerThanTheBinary) {
  WriteMigration("0001_a.sql", "CREATE TABLE t(x INTEGER);");
  auto migrations = ReadMigrations((dir_ / "migrations").string());
  auto db = OpenDb();
  ASSERT_TRUE(ApplyMigrations(*db, *migrations).ok());
  ASSERT_TRUE(db->Exec("INSERT INTO schema_migrations(version, name) VALUES (7, '0007_future.sql')").ok());
  Status s = ApplyMigrations(*db, *migrations);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.message().find("schema version 7 but this gda knows only up to 1"), std::string::npos) << s.message();
}

TEST_F(MigrationsTest, RejectsBadlyNamedFiles) {
  WriteMigration("init.sql", "SELECT 1;");
  auto migrations = ReadMigrations((dir_ / "migrations").string());
  ASSERT_FALSE(migrations.ok());
  EXPECT_NE(migrations.status().message().find("NNNN_name.sql"), std::string::npos);
}

}  // namespace
}  // namespace gda::store
