#include "server/hit/address_rate_limiter.h"

#include <algorithm>

namespace gda::hit {

AddressRateLimiter::AddressRateLimiter(double per_second, double burst, Clock clock)
    : per_second_(per_second), burst_(std::max(1.0, burst)), clock_(std::move(clock)) {}

void AddressRateLimiter::Refill(Bucket& b, std::chrono::steady_clock::time_point now) const {
  const double dt = std::chrono::duration<double>(now - b.last).count();
  b.tokens = std::min(burst_, b.tokens + dt * per_second_);
  b.last = now;
}

bool AddressRateLimiter::Blocked(const std::string& address) {
  const auto now = clock_();
  std::lock_guard<std::mutex> lock(mu_);
  auto it = buckets_.find(address);
  if (it == buckets_.end()) return false;
  Refill(it->second, now);
  return it->second.tokens < 1;
}

bool AddressRateLimiter::Allow(const std::string& address) {
  const auto now = clock_();
  std::lock_guard<std::mutex> lock(mu_);
  if (++calls_ % 1024 == 0) {
    for (auto it = buckets_.begin(); it != buckets_.end();) {
      Refill(it->second, now);
      it = it->second.tokens >= burst_ ? buckets_.erase(it) : std::next(it);
    }
  }
  auto [it, fresh] = buckets_.try_emplace(address, Bucket{burst_, now});
  if (!fresh) Refill(it->second, now);
  if (it->second.tokens < 1) return false;
  it->second.tokens -= 1;
  return true;
}

}  // namespace gda::hit
