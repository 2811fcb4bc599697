// HttpServer is gda's Boost.Beast listener: asynchronous, one io_context run
// by a few threads. Exact-path routes are tried first, then static folders.
// Routes and folders are registered before Start(); afterwards the server is
// used only through Stop()/Wait(), which are thread-safe. Beast stays inside
// http_server.cc so that the rest of the tree compiles quickly.
#ifndef GDA_SERVER_HTTP_HTTP_SERVER_H_
#define GDA_SERVER_HTTP_HTTP_SERVER_H_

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
  size_t max_body_bytes = 1 << 20;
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
  // Stops accepting and closes the io_context; Wait() then returns.
  void Stop();
  void Wait();

 private:
  std::unique_ptr<HttpServerImpl> impl_;
};

}  // namespace gda::http

#endif  // GDA_SERVER_HTTP_HTTP_SERVER_H_
