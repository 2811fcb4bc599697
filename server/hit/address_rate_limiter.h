// AddressRateLimiter allows each peer address `burst` events at once and
// `per_second` sustained (one token bucket per address), e.g. new pilot
// assignments or admin-token attempts. Thread-safe. Buckets that have filled
// up again are dropped now and then, so the map holds only recent addresses.
#ifndef GDA_SERVER_HIT_ADDRESS_RATE_LIMITER_H_
#define GDA_SERVER_HIT_ADDRESS_RATE_LIMITER_H_

#include <chrono>
#include <functional>
#include <map>
#include <mutex>
#include <string>

namespace gda::hit {

class AddressRateLimiter {
 public:
  using Clock = std::function<std::chrono::steady_clock::time_point()>;
  AddressRateLimiter(double per_second, double burst, Clock clock = [] { return std::chrono::steady_clock::now(); });

  // True (and one token taken) when `address` may have one more event now.
  bool Allow(const std::string& address);
  // True when `address` has no token left now; takes nothing.
  bool Blocked(const std::string& address);

 private:
  struct Bucket {
    double tokens;
    std::chrono::steady_clock::time_point last;
  };
  void Refill(Bucket& b, std::chrono::steady_clock::time_point now) const;
  const double per_second_, burst_;
  const Clock clock_;
  std::mutex mu_;
  std::map<std::string, Bucket> buckets_;
  size_t calls_ = 0;
};

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_ADDRESS_RATE_LIMITER_H_
