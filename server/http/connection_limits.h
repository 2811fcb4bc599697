// ConnectionLimits counts open connections, in all and per peer address, and
// admits a new one only under both caps; an admitted connection holds a
// ConnectionTicket whose destruction gives its place back. MessageBudget is
// the global allowance of bytes that WebSocket sessions may hold for messages
// still arriving. LogThrottle rate-limits a log line. All three are thread-safe.
#ifndef GDA_SERVER_HTTP_CONNECTION_LIMITS_H_
#define GDA_SERVER_HTTP_CONNECTION_LIMITS_H_

#include <atomic>
#include <chrono>
#include <cstddef>
#include <map>
#include <memory>
#include <mutex>
#include <string>

namespace gda::http {

class ConnectionLimits;

class ConnectionTicket {
 public:
  ConnectionTicket(ConnectionLimits* limits, std::string address) : limits_(limits), address_(std::move(address)) {}
  ~ConnectionTicket();
  ConnectionTicket(const ConnectionTicket&) = delete;
  ConnectionTicket& operator=(const ConnectionTicket&) = delete;

 private:
  ConnectionLimits* limits_;
  std::string address_;
};

class ConnectionLimits {
 public:
  enum class Verdict { kAdmitted, kServerFull, kAddressFull };
  // 0 for either cap means no cap.
  ConnectionLimits(size_t max_total, size_t max_per_address) : max_total_(max_total), max_per_address_(max_per_address) {}

  // On kAdmitted, *ticket holds the place until it is destroyed (it must not
  // outlive this object); otherwise *ticket is left empty.
  Verdict Admit(const std::string& address, std::shared_ptr<ConnectionTicket>* ticket);
  size_t open() const;
  size_t max_total() const { return max_total_; }
  size_t max_per_address() const { return max_per_address_; }

 private:
  friend class ConnectionTicket;
  void Release(const std::string& address);

  const size_t max_total_, max_per_address_;
  mutable std::mutex mu_;
  size_t open_ = 0;
  std::map<std::string, size_t> per_address_;
};

class MessageBudget {
 public:
  explicit MessageBudget(size_t max_bytes) : max_bytes_(max_bytes) {}
  // Takes `bytes` from the budget; false (and nothing taken) when it would go over.
  bool Take(size_t bytes);
  void Give(size_t bytes) { held_.fetch_sub(bytes); }
  size_t held() const { return held_.load(); }
  size_t max_bytes() const { return max_bytes_; }

 private:
  const size_t max_bytes_;
  std::atomic<size_t> held_{0};
};

// At most one line per `every`; Allow() reports how many were suppressed since.
class LogThrottle {
 public:
  explicit LogThrottle(std::chrono::steady_clock::duration every) : every_(every) {}
  bool Allow(size_t* suppressed);

 private:
  const std::chrono::steady_clock::duration every_;
  std::mutex mu_;
  std::chrono::steady_clock::time_point last_{};
  size_t suppressed_ = 0;
};

}  // namespace gda::http

#endif  // GDA_SERVER_HTTP_CONNECTION_LIMITS_H_
