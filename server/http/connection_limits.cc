#include "server/http/connection_limits.h"

namespace gda::http {

ConnectionTicket::~ConnectionTicket() { limits_->Release(address_); }

ConnectionLimits::Verdict ConnectionLimits::Admit(const std::string& address,
                                                  std::shared_ptr<ConnectionTicket>* ticket) {
  {
    std::lock_guard<std::mutex> lock(mu_);
    if (max_total_ != 0 && open_ >= max_total_) return Verdict::kServerFull;
    size_t& mine = per_address_[address];
    if (max_per_address_ != 0 && mine >= max_per_address_) return Verdict::kAddressFull;
    ++mine;
    ++open_;
  }
  *ticket = std::make_shared<ConnectionTicket>(this, address);
  return Verdict::kAdmitted;
}

size_t ConnectionLimits::open() const {
  std::lock_guard<std::mutex> lock(mu_);
  return open_;
}

void ConnectionLimits::Release(const std::string& address) {
  std::lock_guard<std::mutex> lock(mu_);
  --open_;
  auto it = per_address_.find(address);
  if (it != per_address_.end() && --it->second == 0) per_address_.erase(it);
}

bool MessageBudget::Take(size_t bytes) {
  size_t held = held_.load();
  do {
    if (held + bytes > max_bytes_) return false;
  } while (!held_.compare_exchange_weak(held, held + bytes));
  return true;
}

bool LogThrottle::Allow(size_t* suppressed) {
  std::lock_guard<std::mutex> lock(mu_);
  auto now = std::chrono::steady_clock::now();
  if (last_ != std::chrono::steady_clock::time_point{} && now - last_ < every_) {
    ++suppressed_;
    return false;
  }
  last_ = now;
  *suppressed = suppressed_;
  suppressed_ = 0;
  return true;
}

}  // namespace gda::http
