#include "agent/perception/label_set.h"

#include <gtest/gtest.h>

#include "tests/agent/perception/test_world.h"

namespace gda::perception {
namespace {

TEST(LabelSet, ReadsAnnotations) {
  const LabelSet& labels = testing::Annotations();
  EXPECT_EQ(labels.votes.size(), 81u);
  EXPECT_EQ(labels.Objects().size(), 24u);
  EXPECT_EQ(labels.CountClass("yellow", 1), 5);
  EXPECT_EQ(labels.CountClass("yellow", -1), 19);
}

TEST(LabelSet, MalformedFileNamesFileAndLine) {
  auto labels = LoadLabelFile(testing::kFixtures + "/malformed_labels.csv", testing::Objects());
  ASSERT_FALSE(labels.ok());
  EXPECT_NE(labels.status().message().find("malformed_labels.csv:3: label must be 0 or 1"), std::string::npos)
      << labels.status().message();
}

TEST(LabelSet, RepeatedRowsAreVotes) {
  LabelSet s;
  s.Add("red", 1, true);
  s.Add("red", 1, false);
  s.Add("red", 1, true);
  EXPECT_EQ(s.votes["red"][1].positive, 2);
  EXPECT_EQ(s.votes["red"][1].Majority(), 1);
  s.Add("red", 1, false);
  EXPECT_EQ(s.votes["red"][1].Majority(), 0);
  EXPECT_EQ(s.Restrict({2}).votes.count("red"), 0u);
}

}  // namespace
}  // namespace gda::perception
