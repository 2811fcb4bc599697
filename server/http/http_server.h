// HttpServer is gda's Boost.Beast listener: asynchronous, a few threads, each
// running its own io_context with its share of the connections. Exact-path routes are tried first, then static folders.
// Routes and folders are registered before Start(); afterwards the server is
// used only through Stop()/Wait(), which are thread-safe. Beast stays inside
// http_server.cc so that the rest of the tree compiles quickly.
#ifndef GDA_SERVER_HTTP_HTTP_SERVER_H_
#define GDA_SERVER_HTTP_HTTP_SERVER_H_

#include <map>
#include <memory>
#include <string>

#include "agent/util/status.h"
#include "server/http/http_types.h"
#include "server/http/static_files.h"
#include "server/http/websocket.h"

namespace gda::http {

struct HttpServerImpl;

struct HttpServerOptions {
  std::string host = "127.0.0.1";  // loopback by default; a reverse proxy faces the world
  int port = 8080;                 // 0 picks a free port (see HttpServer::port())
  int threads = 2;                 // I/O threads
  size_t max_body_bytes = 1 << 20;   // a larger body gets 413
  // Open connections (HTTP and WebSocket) in all; 0: the descriptor limit
  // (RLIMIT_NOFILE) less 64 kept for the database, files and logs.
  size_t max_connections = 0;
  // Open connections from one peer address; 0: no cap. Behind a reverse proxy
  // every connection comes from the proxy: raise it there and cap at the proxy.
  size_t max_connections_per_address = 256;
  size_t max_target_bytes = 8 * 1024;    // a longer request target gets 414
  size_t max_header_bytes = 16 * 1024;   // a longer request line + headers get 431
  int header_timeout_s = 10;             // a request's headers must arrive within this, else 408
  int body_timeout_s = 30;               // and its body within this after them, else 408
  // Bytes all WebSocket sessions together may hold for messages still arriving,
  // and HTTP requests for bodies still arriving; a session that would go over
  // is closed with 1013 (try again later), a request gets 503.
  size_t max_pending_message_bytes = 64 << 20;
  // Added to every response whose handler did not set the same header, e.g. a
  // Content-Security-Policy.
  std::map<std::string, std::string> response_headers;
};

class HttpServer {
 public:
  explicit HttpServer(HttpServerOptions options);
  ~HttpServer();

  // Exact match on method and path, e.g. ("GET", "/healthz").
  void Route(const std::string& method, const std::string& path, HttpHandler handler);
  // Any path starting with `prefix`, e.g. ("GET", "/objects/"); tried after exact routes.
  void RoutePrefix(const std::string& method, const std::string& prefix, HttpHandler handler);
  void ServeFolder(const std::string& prefix, const std::string& root);
  // WebSocket upgrades of GET `path` go to `handler` (shared by all connections).
  void WebSocket(const std::string& path, std::shared_ptr<WebSocketHandler> handler, WebSocketOptions options);

  // Binds and starts the I/O threads. Returns an error if the port is taken.
  Status Start();
  int port() const;
  // The connection cap in force (max_connections, or what 0 resolved to).
  size_t max_connections() const;
  // Stops accepting and closes the io_context; Wait() then returns.
  void Stop();
  void Wait();

 private:
  std::unique_ptr<HttpServerImpl> impl_;
};

}  // namespace gda::http

#endif  // GDA_SERVER_HTTP_HTTP_SERVER_H_
