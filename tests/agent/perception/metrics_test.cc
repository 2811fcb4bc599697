#include "agent/perception/metrics.h"

#include <gtest/gtest.h>

namespace gda::perception {
namespace {

TEST(Metrics, RocAucCountsTiesAsHalf) {
  EXPECT_DOUBLE_EQ(RocAuc({0.9, 0.8, 0.1, 0.2}, {true, true, false, false}), 1.0);
  EXPECT_DOUBLE_EQ(RocAuc({0.1, 0.2, 0.9, 0.8}, {true, true, false, false}), 0.0);
  EXPECT_DOUBLE_EQ(RocAuc({0.5, 0.5}, {true, false}), 0.5);
  EXPECT_DOUBLE_EQ(RocAuc({0.9, 0.4, 0.5}, {true, true, false}), 0.5);
  EXPECT_DOUBLE_EQ(RocAuc({0.9}, {true}), 0.5);  // one class: undefined, reported as chance
}

TEST(Metrics, F1AndKappa) {
  std::vector<bool> truth = {true, true, false, false};
  EXPECT_DOUBLE_EQ(F1({true, true, false, false}, truth), 1.0);
  EXPECT_DOUBLE_EQ(F1({true, false, true, false}, truth), 0.5);
  EXPECT_DOUBLE_EQ(F1({false, false, false, false}, truth), 0.0);
  EXPECT_DOUBLE_EQ(CohenKappa({true, true, false, false}, truth), 1.0);
  EXPECT_DOUBLE_EQ(CohenKappa({true, false, true, false}, truth), 0.0);
  EXPECT_DOUBLE_EQ(CohenKappa({false, false, true, true}, truth), -1.0);
  EXPECT_DOUBLE_EQ(CohenKappa({true, true, true, true}, truth), 0.0);
}

}  // namespace
}  // namespace gda::perception
