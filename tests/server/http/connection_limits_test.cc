// ConnectionLimits, MessageBudget and LogThrottle: the caps hold, a released
// ticket gives its place back, the budget never goes over.
#include "server/http/connection_limits.h"

#include <gtest/gtest.h>

namespace gda::http {
namespace {

TEST(ConnectionLimits, CapsPerAddressAndInAll) {
  ConnectionLimits limits(3, 2);
  std::shared_ptr<ConnectionTicket> a1, a2, a3, b1, c1;
  EXPECT_EQ(limits.Admit("a", &a1), ConnectionLimits::Verdict::kAdmitted);
  EXPECT_EQ(limits.Admit("a", &a2), ConnectionLimits::Verdict::kAdmitted);
  EXPECT_EQ(limits.Admit("a", &a3), ConnectionLimits::Verdict::kAddressFull);
  EXPECT_EQ(a3, nullptr);
  EXPECT_EQ(limits.Admit("b", &b1), ConnectionLimits::Verdict::kAdmitted);
  EXPECT_EQ(limits.Admit("c", &c1), ConnectionLimits::Verdict::kServerFull);
  EXPECT_EQ(limits.open(), 3u);
  a1.reset();
  EXPECT_EQ(limits.open(), 2u);
  EXPECT_EQ(limits.Admit("c", &c1), ConnectionLimits::Verdict::kAdmitted);
  EXPECT_EQ(limits.Admit("a", &a1), ConnectionLimits::Verdict::kServerFull);
}

TEST(ConnectionLimits, ZeroMeansNoCap) {
  ConnectionLimits limits(0, 0);
  std::vector<std::shared_ptr<ConnectionTicket>> held(100);
  for (auto& t : held) EXPECT_EQ(limits.Admit("a", &t), ConnectionLimits::Verdict::kAdmitted);
  EXPECT_EQ(limits.open(), 100u);
}

TEST(MessageBudget, NeverGoesOver) {
  MessageBudget budget(100);
  EXPECT_TRUE(budget.Take(60));
  EXPECT_FALSE(budget.Take(41));
  EXPECT_EQ(budget.held(), 60u);
  EXPECT_TRUE(budget.Take(40));
  budget.Give(100);
  EXPECT_EQ(budget.held(), 0u);
}

TEST(LogThrottle, CountsWhatItSuppressed) {
  LogThrottle throttle(std::chrono::hours(1));
  size_t suppressed = 99;
  EXPECT_TRUE(throttle.Allow(&suppressed));
  EXPECT_EQ(suppressed, 0u);
  EXPECT_FALSE(throttle.Allow(&suppressed));
  EXPECT_FALSE(throttle.Allow(&suppressed));
}

}  // namespace
}  // namespace gda::http
