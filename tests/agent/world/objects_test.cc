#include "agent/world/objects.h"

#include <gtest/gtest.h>

#include <map>

namespace gda::world {
namespace {

const std::string kIspyDir = std::string(GDA_TEST_DATA_DIR) + "/ispy32";

TEST(Objects, LoadsAllObjectsAndContexts) {
  auto set = ObjectSet::Load(kIspyDir);
  ASSERT_TRUE(set.ok()) << set.status().message();
  EXPECT_EQ(set->objects().size(), 32u);
  EXPECT_EQ(set->InSplit("test"), (std::vector<int>{6, 11, 12, 13, 22, 25, 26, 28}));
  EXPECT_EQ(set->InSplit("train1").size(), 8u);
  ASSERT_EQ(set->contexts().size(), 17u);
  std::map<std::string, int> dims;
  for (const FeatureContext& c : set->contexts()) {
    dims[c.name] = c.dim;
    EXPECT_EQ(c.features.rows(), 160) << c.name;
    EXPECT_EQ(c.RowsOf(6).size(), 5u) << c.name;
  }
  EXPECT_EQ(dims["drop-audio"], 100);
  EXPECT_EQ(dims["push-haptics"], 60);
  EXPECT_EQ(dims["look-color"], 64);
  EXPECT_EQ(dims["look-fpfh"], 308);
  EXPECT_EQ(dims["look-fc7"], 4096);
}

TEST(Objects, KeepsEveryTrialValue) {
  auto set = ObjectSet::Load(kIspyDir);
  ASSERT_TRUE(set.ok());
  const FeatureContext* fc7 = nullptr;
  for (const FeatureContext& c : set->contexts())
    if (c.name == "look-fc7") fc7 = &c;
  ASSERT_NE(fc7, nullptr);
  // First row of look-fc7.csv: object 0, trial 0, f2 = 1.719127.
  EXPECT_EQ(fc7->row_oidx[0], 0);
  EXPECT_EQ(fc7->row_trial[0], 0);
  EXPECT_NEAR(fc7->features(0, 2), 1.719127f, 1e-6);
  EXPECT_EQ(set->Find(3)->name, "long_paper_roll_tube");
  EXPECT_EQ(set->Find(3)->Constant(), "oidx_3");
}

}  // namespace
}  // namespace gda::world
