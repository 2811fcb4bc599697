// The completion-code secret: made atomically (no temp file left, mode 0600)
// only while no code was issued; a missing or empty file is an error that says
// what to do once codes exist, and an existing secret is never replaced.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>

#include "server/hit/completion_code.h"

namespace gda::hit {
namespace {

namespace fs = std::filesystem;

class SecretTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(::testing::TempDir()) /
           ("gda_secret_" + std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    path_ = (dir_ / "secret").string();
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  std::string path_;
};

TEST_F(SecretTest, MadeOnceAtomicallyAndKept) {
  auto made = LoadOrCreateSecret(path_, 0);
  ASSERT_TRUE(made.ok()) << made.status().message();
  EXPECT_EQ(made->size(), 64u);
  struct stat st{};
  ASSERT_EQ(stat(path_.c_str(), &st), 0);
  EXPECT_EQ(st.st_mode & 0777, 0600u);
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir_)) files += e.is_regular_file() ? 1 : 0;
  EXPECT_EQ(files, 1) << "a temp file was left behind";
  auto again = LoadOrCreateSecret(path_, 5);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(*again, *made);
}

TEST_F(SecretTest, MissingWithCodesIssuedIsNeverReplaced) {
  auto s = LoadOrCreateSecret(path_, 3);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("3 completion code(s)"), std::string::npos) << s.status().message();
  EXPECT_NE(s.status().message().find("restore"), std::string::npos);
  EXPECT_FALSE(fs::exists(path_));
}

TEST_F(SecretTest, EmptyFileSaysWhatToDo) {
  std::ofstream(path_) << "\n";
  auto fresh = LoadOrCreateSecret(path_, 0);
  ASSERT_FALSE(fresh.ok());
  EXPECT_NE(fresh.status().message().find("delete it"), std::string::npos) << fresh.status().message();
  auto used = LoadOrCreateSecret(path_, 2);
  ASSERT_FALSE(used.ok());
  EXPECT_NE(used.status().message().find("restore"), std::string::npos) << used.status().message();
  std::ifstream in(path_);
  std::string content((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(content, "\n") << "the empty file was changed";
}

}  // namespace
}  // namespace gda::hit
