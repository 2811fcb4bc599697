// `gda import-study`'s store half on the real sessions of tests/fixtures/study:
// counts, the turn shape the retraining code reads, idempotence, and a broken
// file skipped whole with its line.
#include "server/store/study_import.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "server/store/migrations.h"
#include "server/store/phase_tables.h"

namespace gda::store {
namespace {

namespace fs = std::filesystem;

const std::string kStudy = std::string(GDA_TEST_FIXTURES_DIR) + "/study";

class StudyImportTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("gda_study_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    auto db = Database::Open((dir_ / "gda.sqlite3").string());
    ASSERT_TRUE(db.ok()) << db.status().message();
    db_ = std::move(*db);
    auto migrations = ReadMigrations(GDA_TEST_MIGRATIONS_DIR);
    ASSERT_TRUE(migrations.ok()) << migrations.status().message();
    ASSERT_TRUE(ApplyMigrations(*db_, *migrations).ok());
  }
  void TearDown() override {
    db_.reset();
    fs::remove_all(dir_);
  }
  StudyImportCounts Import(const std::vector<std::string>& folders, const std::string& phase = "study") {
    std::vector<std::string> paths;
    for (const std::string& f : folders) paths.push_back(kStudy + "/" + f);
    StudyImportOptions o;
    o.phase = phase;
    auto counts = ImportStudyFolders(*db_, paths, o);
    EXPECT_TRUE(counts.ok()) << counts.status().message();
    return counts.ok() ? *counts : StudyImportCounts{};
  }
  int64_t Int(const std::string& sql) {
    auto st = db_->Prepare(sql);
    EXPECT_TRUE(st.ok()) << sql;
    if (!st.ok() || !st->Step()) return -1;
    return st->ColumnInt(0);
  }
  std::string Text(const std::string& sql) {
    auto st = db_->Prepare(sql);
    EXPECT_TRUE(st.ok()) << sql;
    if (!st.ok() || !st->Step()) return "<no row>";
    return st->ColumnIsNull(0) ? "<null>" : st->ColumnText(0);
  }
  std::vector<int64_t> TableCounts() {
    std::vector<int64_t> out;
    for (const char* t : {"workers", "assignments", "sessions", "dialogs", "turns", "concept_labels",
                          "synonymy_answers", "surveys", "phases"})
      out.push_back(Int(std::string("SELECT COUNT(*) FROM ") + t));
    return out;
  }
  fs::path dir_;
  std::unique_ptr<Database> db_;
};

TEST_F(StudyImportTest, ImportsRealSessionsWithCounts) {
  StudyImportCounts c = Import({"icra2019/fold0/train", "v2/fold2/train"});
  EXPECT_EQ(c.sessions, 4);   // 5a346f101ed71, 5a347408316cd, 5a34773b68b48; 5c1bfaec9cc69
  EXPECT_EQ(c.dialogs, 3 + 2 + 2 + 1);
  EXPECT_EQ(c.skipped_files, 0);
  EXPECT_EQ(c.already_imported, 0);
  EXPECT_EQ(c.surveys, 3);    // 5a34773b68b48 has none
  EXPECT_EQ(c.synonymy, 2);
  EXPECT_EQ(c.turns, Int("SELECT COUNT(*) FROM turns"));
  EXPECT_EQ(c.labels, Int("SELECT COUNT(*) FROM concept_labels"));
  EXPECT_EQ(c.labels + c.unattached_labels, 24 + 19 + 33 + 3);  // every label of the four <uid>.json
  // The phase is made from the first folder: icra2019 folds are the paper's HIT, fold0's nearby objects.
  auto phase = FindPhase(*db_, "study");
  ASSERT_TRUE(phase.ok() && phase->has_value());
  EXPECT_EQ((*phase)->shape, "paper");
  EXPECT_EQ((*phase)->nearby, (std::vector<int>{10, 3, 27, 7, 18, 2, 20, 17}));
  EXPECT_EQ((*phase)->conditions[0].name, "initial");
  EXPECT_EQ(Text("SELECT mode || ' ' || worker_id || ' ' || imported_from FROM assignments WHERE assignment_id = "
                 "'study:icra2019/fold0/train:5a347408316cd'"),
            "mturk study:5a347408316cd icra2019/fold0/train/5a347408316cd");
}

TEST_F(StudyImportTest, TurnsHaveTheLiveAgentsShape) {
  Import({"icra2019/fold0/train", "v2/fold2/train"});
  const std::string walk =
      "(SELECT d.id FROM dialogs d JOIN assignments a ON a.id = d.assignment WHERE a.assignment_id = "
      "'study:icra2019/fold0/train:5a347408316cd' AND d.position = 0)";
  EXPECT_EQ(Text("SELECT task FROM dialogs WHERE id = " + walk), R"({"action":"walk","goal":"3432"})");
  EXPECT_EQ(Text("SELECT chosen FROM dialogs WHERE id = " + walk), R"({"action":"walk","goal":"3430"})");
  EXPECT_EQ(Text("SELECT status || ' ' || turns FROM dialogs WHERE id = " + walk), "done 14");
  EXPECT_EQ(Text("SELECT COALESCE(input, 'null') || ' ' || json_extract(output, '$.text') FROM turns WHERE turn = 0 "
                 "AND dialog = " + walk),
            "null What should I do?");
  EXPECT_EQ(Text("SELECT input FROM turns WHERE turn = 1 AND dialog = " + walk), R"({"kind":"text","text":"go to the office"})");
  EXPECT_EQ(Text("SELECT json_extract(record, '$.question.kind') || ' ' || json_extract(record, '$.question.role') "
                 "FROM turns WHERE turn = 9 AND dialog = " + walk),
            "open_role goal");
  EXPECT_EQ(Text("SELECT json_extract(record, '$.question.known.goal') FROM turns WHERE turn = 10 AND dialog = " + walk),
            "3402");
  EXPECT_EQ(Int("SELECT json_extract(record, '$.turn') FROM turns WHERE turn = 10 AND dialog = " + walk), 10);
  // Labels point at the turns that asked for them, and the record lists them too.
  EXPECT_EQ(Int("SELECT COUNT(*) FROM concept_labels l JOIN turns t ON t.id = l.turn WHERE t.turn = 2 AND t.dialog = " +
                walk),
            8);
  EXPECT_EQ(Int("SELECT json_array_length(record, '$.labels') FROM turns WHERE turn = 2 AND dialog = " + walk), 8);
  EXPECT_EQ(Int("SELECT COUNT(*) FROM concept_labels l JOIN turns t ON t.id = l.turn JOIN dialogs d ON d.id = "
                "t.dialog JOIN assignments a ON a.id = d.assignment WHERE a.assignment_id LIKE '%5a347408316cd' AND "
                "json_extract(t.record, '$.question.kind') IN ('concept_show', 'concept_yes_no')"),
            19);
  // v2: an enumeration answer is a choice; the survey's items not asked are NULL.
  EXPECT_EQ(Text("SELECT input FROM turns WHERE json_extract(record, '$.question.kind') = 'choose_role'"),
            R"({"choice":"oidx_6","kind":"choice"})");
  EXPECT_EQ(Text("SELECT COALESCE(use_navigation, 'null') || ' ' || use_delivery FROM surveys s JOIN assignments a ON "
                 "a.id = s.assignment WHERE a.assignment_id LIKE '%5c1bfaec9cc69'"),
            "null 0");
  EXPECT_EQ(Text("SELECT new_word || ' ' || neighbor || ' ' || answer || ' ' || json_extract(t.record, "
                 "'$.question.kind') FROM synonymy_answers s JOIN turns t ON t.id = s.turn ORDER BY s.id LIMIT 1"),
            "pills spices 1 new_word_synonym");
}

TEST_F(StudyImportTest, SecondImportAddsNothing) {
  StudyImportCounts first = Import({"icra2019/fold0/train", "v2/fold2/train", "icra2019/init"});
  std::vector<int64_t> before = TableCounts();
  StudyImportCounts again = Import({"icra2019/fold0/train", "v2/fold2/train", "icra2019/init"});
  EXPECT_EQ(TableCounts(), before);
  EXPECT_EQ(again.sessions, 0);
  EXPECT_EQ(again.turns, 0);
  EXPECT_EQ(again.already_imported, first.sessions);
}

TEST_F(StudyImportTest, BrokenFileIsSkippedWholeWithItsLine) {
  StudyImportCounts c = Import({"broken/fold0/train"});
  EXPECT_EQ(c.sessions, 1);
  EXPECT_EQ(c.skipped_files, 1);
  ASSERT_EQ(c.errors.size(), 1u);
  EXPECT_NE(c.errors[0].find("logs/5a347408316cd.log:60: bad action"), std::string::npos) << c.errors[0];
  EXPECT_EQ(Int("SELECT COUNT(*) FROM assignments WHERE assignment_id LIKE '%5a347408316cd'"), 0);
  EXPECT_EQ(Int("SELECT COUNT(*) FROM workers WHERE id = 'study:5a347408316cd'"), 0);
  EXPECT_EQ(Int("SELECT COUNT(*) FROM assignments WHERE assignment_id = 'study:broken/fold0/train:5a346f101ed71'"), 1);
  // Fixed or not, a later import tries the skipped uid again and leaves the imported one.
  StudyImportCounts again = Import({"broken/fold0/train"});
  EXPECT_EQ(again.already_imported, 1);
  EXPECT_EQ(again.skipped_files, 1);
}

TEST_F(StudyImportTest, InitFolderMakesAnInitPhaseWithCommands) {
  StudyImportCounts c = Import({"icra2019/init"}, "init");
  EXPECT_EQ(c.sessions, 1);
  EXPECT_EQ(c.dialogs, 3);
  EXPECT_EQ(Text("SELECT shape || ' ' || split FROM phases WHERE name = 'init'"), "init init");
  EXPECT_EQ(Text("SELECT status || ': ' || command || ' / ' || rephrasing FROM dialogs WHERE position = 0"),
            "answered: Go to the pod. / You should be in the pod room.");
  EXPECT_EQ(Int("SELECT COUNT(*) FROM turns WHERE json_extract(record, '$.question.kind') = 'rephrase_task'"), 3);
}

}  // namespace
}  // namespace gda::store
