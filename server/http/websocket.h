// The WebSocket side of HttpServer without Beast: a WebSocketConnection is one
// open socket (its Send and Close are thread-safe and queue onto the socket's
// strand); a WebSocketHandler receives every opened socket, every message that
// passed the transport checks (size, rate, UTF-8), and every close. Handlers
// are called on I/O threads and must not block.
#ifndef GDA_SERVER_HTTP_WEBSOCKET_H_
#define GDA_SERVER_HTTP_WEBSOCKET_H_

#include <cstdint>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "server/http/http_types.h"

namespace gda::http {

struct WebSocketOptions {
  size_t max_message_bytes = 64 * 1024;  // larger messages get an error and are dropped; 4x closes the socket
  double messages_per_second = 10;       // sustained rate per connection (token bucket)
  double burst = 30;                     // bucket size: messages accepted at once
  int idle_timeout_s = 60;               // no traffic for this long closes; a ping goes out at half of it
  size_t max_queued_bytes = 4 << 20;     // outgoing backlog beyond this closes a slow client
  // Browsers send Origin: an upgrade whose Origin is neither the server's own
  // host (Origin's host:port equals the Host header) nor one of these, e.g.
  // "https://www.mturk.com", gets 403. "*" allows any. No Origin (not a
  // browser: the robot bridge, scripts) is allowed.
  std::vector<std::string> allowed_origins = {"https://www.mturk.com", "https://workersandbox.mturk.com"};
};

class WebSocketConnection {
 public:
  virtual ~WebSocketConnection() = default;
  virtual uint64_t id() const = 0;  // unique for the server's lifetime
  // Queues a text frame. Thread-safe; a no-op once closing.
  virtual void Send(std::string text) = 0;
  // Sends what is queued, then a close frame carrying `reason`. Thread-safe.
  virtual void Close(std::string reason) = 0;
  // The upgrade request (path, query, headers) and the peer's address.
  virtual const HttpRequest& request() const = 0;
  virtual const std::string& remote() const = 0;
};

class WebSocketHandler {
 public:
  virtual ~WebSocketHandler() = default;
  virtual void OnOpen(const std::shared_ptr<WebSocketConnection>& conn) = 0;
  virtual void OnMessage(const std::shared_ptr<WebSocketConnection>& conn, std::string text) = 0;
  // Exactly once per opened connection.
  virtual void OnClose(const std::shared_ptr<WebSocketConnection>& conn, const std::string& reason) = 0;
  // A message the transport refused (code: too_large, rate_limited, invalid_utf8), for metrics.
  virtual void OnRejected(const std::string& code) {}
};

// {"type":"error","code":code,"message":message,"fatal":fatal} (message escaped).
std::string ErrorMessage(const std::string& code, const std::string& message, bool fatal = false);
// Whether a WebSocket upgrade with `origin` (empty: none sent) to `host` (the
// Host header) is allowed under options.allowed_origins (see above).
bool OriginAllowed(const std::string& origin, const std::string& host, const WebSocketOptions& options);
// RFC 3629 UTF-8: no overlongs, no surrogates, nothing above U+10FFFF.
bool IsValidUtf8(std::string_view s);

}  // namespace gda::http

#endif  // GDA_SERVER_HTTP_WEBSOCKET_H_
