// Each broken file must give "file:line: what is wrong" and no world at all.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "agent/world/world.h"

namespace gda::world {
namespace {

namespace fs = std::filesystem;

// A private copy of the built-in world that a test may break.
class BrokenWorld : public ::testing::Test {
 protected:
  void SetUp() override {
    root_ = fs::temp_directory_path() / ("gda_broken_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(root_);
    fs::create_directories(root_);
    fs::copy(GDA_TEST_DATA_DIR, root_ / "data", fs::copy_options::recursive);
    fs::copy(GDA_TEST_HITS_DIR, root_ / "hits", fs::copy_options::recursive);
    for (auto& e : fs::recursive_directory_iterator(root_))
      fs::permissions(e.path(), fs::perms::owner_write, fs::perm_options::add);
  }
  void TearDown() override { fs::remove_all(root_); }

  // Replaces line `line_no` (1-based) of `rel` with `text`.
  void ReplaceLine(const std::string& rel, int line_no, const std::string& text) {
    fs::path path = root_ / rel;
    std::ifstream in(path);
    std::stringstream out;
    std::string line;
    for (int n = 1; std::getline(in, line); ++n) out << (n == line_no ? text : line) << "\n";
    in.close();
    std::ofstream(path) << out.str();
  }

  std::string LoadError() {
    auto world = World::Load({(root_ / "data").string(), (root_ / "hits").string()});
    return world.ok() ? "" : world.status().message();
  }

  fs::path root_;
};

TEST_F(BrokenWorld, FactWithUnknownRoom) {
  ReplaceLine("data/office/static_facts.txt", 31, "possesses(b, 9999)");
  EXPECT_NE(LoadError().find("static_facts.txt:31: room '9999' is not declared"), std::string::npos) << LoadError();
}

TEST_F(BrokenWorld, FactThatIsNotAFact) {
  ReplaceLine("data/office/static_facts.txt", 5, "conference 3516");
  EXPECT_NE(LoadError().find("static_facts.txt:5: expected pred(arg, ...)"), std::string::npos) << LoadError();
}

TEST_F(BrokenWorld, FactWithWrongArity) {
  ReplaceLine("data/office/static_facts.txt", 5, "adjacent(3516)");
  EXPECT_NE(LoadError().find("static_facts.txt:5: 'adjacent' takes 2 argument(s)"), std::string::npos) << LoadError();
}

TEST_F(BrokenWorld, PersonRowMissingAField) {
  ReplaceLine("data/office/people.csv", 3, "d,David");
  EXPECT_NE(LoadError().find("people.csv:3: expected 3 fields, found 2"), std::string::npos) << LoadError();
}

TEST_F(BrokenWorld, FeatureValueNotANumber) {
  ReplaceLine("data/ispy32/features/lift-haptics.csv", 4, "0,2,abc" + std::string(59 * 2, ',').substr(0, 59) );
  std::string err = LoadError();
  EXPECT_NE(err.find("lift-haptics.csv:4:"), std::string::npos) << err;
}

TEST_F(BrokenWorld, FeatureRowTooShort) {
  ReplaceLine("data/ispy32/features/look-color.csv", 7, "1,0,0.5");
  EXPECT_NE(LoadError().find("look-color.csv:7: expected 66 fields, found 3"), std::string::npos) << LoadError();
}

TEST_F(BrokenWorld, ObjectMissingTrials) {
  // Drop one trial of object 31 from push-audio: the objects no longer match.
  ReplaceLine("data/ispy32/features/push-audio.csv", 161, "");
  EXPECT_NE(LoadError().find("push-audio.csv: object 31 has 4 trials"), std::string::npos) << LoadError();
}

TEST_F(BrokenWorld, AnnotationWithUnknownPredicate) {
  ReplaceLine("data/ispy32/annotations.csv", 10, "0,sparkly,1");
  EXPECT_NE(LoadError().find("annotations.csv:10: unknown predicate 'sparkly'"), std::string::npos) << LoadError();
}

TEST_F(BrokenWorld, AnnotationWithBadLabel) {
  ReplaceLine("data/ispy32/annotations.csv", 2, "0,text,yes");
  EXPECT_NE(LoadError().find("annotations.csv:2: label must be 0 or 1"), std::string::npos) << LoadError();
}

TEST_F(BrokenWorld, ObjectWithUnknownSplit) {
  ReplaceLine("data/ispy32/objects.csv", 2, "0,diced_tomatoes_can_full,train9,images/oidx_0.jpg");
  EXPECT_NE(LoadError().find("objects.csv:2: split must be"), std::string::npos) << LoadError();
}

TEST_F(BrokenWorld, TaskWithUnknownPerson) {
  std::ofstream(root_ / "hits/tasks/delivery_init.json") << R"([{"action": "bring", "recipient": "z", "patient": "oidx_6"}])";
  EXPECT_NE(LoadError().find("delivery_init.json: task 0: recipient 'z' is not a known person"), std::string::npos)
      << LoadError();
}

TEST_F(BrokenWorld, TaskFileNotJson) {
  std::ofstream(root_ / "hits/tasks/walking_test.json") << "[{\"action\": ";
  EXPECT_NE(LoadError().find("walking_test.json: not valid JSON"), std::string::npos) << LoadError();
}

TEST_F(BrokenWorld, MissingMapIsReported) {
  fs::remove(root_ / "data/office/maps/3402.png");
  EXPECT_NE(LoadError().find("map of room 3402 is missing"), std::string::npos) << LoadError();
}

}  // namespace
}  // namespace gda::world
