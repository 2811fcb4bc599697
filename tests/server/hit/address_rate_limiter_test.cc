// AddressRateLimiter on a fake clock: a burst, then the sustained rate, each
// address on its own.
#include "server/hit/address_rate_limiter.h"

#include <gtest/gtest.h>

namespace gda::hit {
namespace {

TEST(AddressRateLimiter, BurstThenSustainedRatePerAddress) {
  auto now = std::chrono::steady_clock::time_point{} + std::chrono::hours(1);
  AddressRateLimiter limiter(/*per_second=*/0.5, /*burst=*/3, [&] { return now; });
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(limiter.Allow("a")) << i;
  EXPECT_FALSE(limiter.Allow("a"));
  EXPECT_TRUE(limiter.Allow("b"));
  now += std::chrono::seconds(1);
  EXPECT_FALSE(limiter.Allow("a"));  // half a token
  now += std::chrono::seconds(1);
  EXPECT_TRUE(limiter.Allow("a"));
  EXPECT_FALSE(limiter.Allow("a"));
  now += std::chrono::hours(1);
  for (int i = 0; i < 3; ++i) EXPECT_TRUE(limiter.Allow("a")) << "refilled only up to the burst";
  EXPECT_FALSE(limiter.Allow("a"));
}

}  // namespace
}  // namespace gda::hit
