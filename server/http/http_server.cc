// The only translation unit that includes Beast (each costs ~25 s to compile).
#include <utility>  // before Boost, for -std=c++20 builds
#include "server/http/http_server.h"

#include <spdlog/spdlog.h>

#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <thread>
#include <vector>

#include "agent/util/strings.h"
#include "server/http/websocket_session.h"

namespace gda::http {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace bhttp = beast::http;
using tcp = asio::ip::tcp;

struct Route {
  std::string method, path;
  HttpHandler handler;
};

struct WebSocketRoute {
  std::string path;
  std::shared_ptr<WebSocketHandler> handler;
  WebSocketOptions options;
};

struct HttpServerImpl {
  HttpServerOptions options;
  std::vector<Route> routes;
  std::vector<Route> prefix_routes;
  std::vector<WebSocketRoute> websockets;
  std::vector<StaticFiles> folders;
  asio::io_context ioc;
  tcp::acceptor acceptor{ioc};
  std::vector<std::thread> threads;
  int bound_port = 0;

  HttpResponse Dispatch(const HttpRequest& req) const;
  const WebSocketRoute* FindWebSocket(const HttpRequest& req) const;
  void DoAccept();
};

namespace {

std::map<std::string, std::string> ParseQuery(const std::string& q) {
  std::map<std::string, std::string> out;
  for (const std::string& pair : Split(q, '&')) {
    if (pair.empty()) continue;
    size_t eq = pair.find('=');
    std::string key = pair.substr(0, eq), value = eq == std::string::npos ? "" : pair.substr(eq + 1);
    for (char& c : value)
      if (c == '+') c = ' ';
    auto k = DecodePathSegment(key);
    // Values may hold '/', e.g. turkSubmitTo=https://...: decode without the path rules.
    std::string v;
    for (size_t i = 0; i < value.size(); ++i) {
      if (value[i] == '%' && i + 2 < value.size() && std::isxdigit(static_cast<unsigned char>(value[i + 1])) &&
          std::isxdigit(static_cast<unsigned char>(value[i + 2]))) {
        v += static_cast<char>(std::stoi(value.substr(i + 1, 2), nullptr, 16));
        i += 2;
      } else {
        v += value[i];
      }
    }
    if (k) out[*k] = v;
  }
  return out;
}

// One HTTP connection: reads requests, answers each, until the peer closes.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, const HttpServerImpl& server) : stream_(std::move(socket)), server_(server) {}
  void Start() { DoRead(); }

 private:
  void DoRead() {
    parser_.emplace();
    parser_->body_limit(server_.options.max_body_bytes);
    stream_.expires_after(std::chrono::seconds(30));
    bhttp::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&HttpSession::OnRead, shared_from_this()));
  }

  void OnRead(beast::error_code ec, std::size_t) {
    if (ec == bhttp::error::end_of_stream || ec == beast::error::timeout) return Close();
    if (ec) {
      if (ec == bhttp::error::body_limit) return Reply(HttpResponse::Text("request body too large\n", 413), false);
      return Close();
    }
    const auto& msg = parser_->get();
    HttpRequest req;
    req.method = std::string(msg.method_string());
    std::string target(msg.target());
    size_t q = target.find('?');
    req.path = target.substr(0, q);
    if (q != std::string::npos) req.query = ParseQuery(target.substr(q + 1));
    for (const auto& field : msg) req.headers[ToLower(std::string(field.name_string()))] = std::string(field.value());
    req.body = msg.body();
    if (const WebSocketRoute* ws = server_.FindWebSocket(req)) {
      beast::error_code ec2;
      auto ep = stream_.socket().remote_endpoint(ec2);
      if (!ec2) req.headers["x-gda-remote"] = ep.address().to_string();
      return StartWebSocketSession(std::move(stream_), parser_->release(), std::move(req), ws->handler, ws->options);
    }
    HttpResponse res;
    try {
      res = server_.Dispatch(req);
    } catch (const std::exception& e) {
      // One place maps unexpected handler failures to a logged 500.
      spdlog::error("http {} {}: {}", req.method, req.path, e.what());
      res = HttpResponse::Text("internal error\n", 500);
    }
    Reply(std::move(res), msg.keep_alive());
  }

  void Reply(HttpResponse res, bool keep_alive) {
    auto out = std::make_shared<bhttp::response<bhttp::string_body>>(static_cast<bhttp::status>(res.status), 11);
    out->set(bhttp::field::server, "gda");
    if (!res.content_type.empty()) out->set(bhttp::field::content_type, res.content_type);
    out->set("X-Content-Type-Options", "nosniff");
    for (const auto& [k, v] : res.headers) out->set(k, v);
    out->keep_alive(keep_alive);
    out->body() = std::move(res.body);
    out->prepare_payload();
    bhttp::async_write(stream_, *out, [self = shared_from_this(), out](beast::error_code ec, std::size_t) {
      if (ec || !out->keep_alive()) return self->Close();
      self->DoRead();
    });
  }

  void Close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  }

  beast::tcp_stream stream_;
  beast::flat_buffer buffer_;
  std::optional<bhttp::request_parser<bhttp::string_body>> parser_;
  const HttpServerImpl& server_;
};

}  // namespace

const WebSocketRoute* HttpServerImpl::FindWebSocket(const HttpRequest& req) const {
  if (req.method != "GET") return nullptr;
  auto upgrade = req.headers.find("upgrade");
  if (upgrade == req.headers.end() || ToLower(upgrade->second) != "websocket") return nullptr;
  for (const WebSocketRoute& w : websockets)
    if (w.path == req.path) return &w;
  return nullptr;
}

HttpResponse HttpServerImpl::Dispatch(const HttpRequest& req) const {
  for (const Route& r : routes)
    if (r.path == req.path && r.method == req.method) return r.handler(req);
  for (const Route& r : routes)
    if (r.path == req.path) return HttpResponse::Text("method not allowed\n", 405);
  for (const Route& r : prefix_routes)
    if (req.path.compare(0, r.path.size(), r.path) == 0 && (r.method == req.method || req.method == "HEAD"))
      return r.handler(req);
  if (req.method == "GET" || req.method == "HEAD") {
    auto inm = req.headers.find("if-none-match");
    for (const StaticFiles& folder : folders)
      if (auto res = folder.Serve(req.path, inm == req.headers.end() ? "" : inm->second)) return *res;
  }
  return HttpResponse::Text("not found\n", 404);
}

void HttpServerImpl::DoAccept() {
  acceptor.async_accept(asio::make_strand(ioc), [this](beast::error_code ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted) return;
    if (!ec) std::make_shared<HttpSession>(std::move(socket), *this)->Start();
    else spdlog::warn("accept: {}", ec.message());
    DoAccept();
  });
}

HttpServer::HttpServer(HttpServerOptions options) : impl_(std::make_unique<HttpServerImpl>()) { impl_->options = std::move(options); }
HttpServer::~HttpServer() {
  Stop();
  Wait();
}

void HttpServer::Route(const std::string& method, const std::string& path, HttpHandler handler) {
  impl_->routes.push_back({method, path, std::move(handler)});
}
void HttpServer::RoutePrefix(const std::string& method, const std::string& prefix, HttpHandler handler) {
  impl_->prefix_routes.push_back({method, prefix, std::move(handler)});
}
void HttpServer::WebSocket(const std::string& path, std::shared_ptr<WebSocketHandler> handler, WebSocketOptions options) {
  impl_->websockets.push_back({path, std::move(handler), options});
}
void HttpServer::ServeFolder(const std::string& prefix, const std::string& root) { impl_->folders.emplace_back(prefix, root); }

Status HttpServer::Start() {
  beast::error_code ec;
  auto address = asio::ip::make_address(impl_->options.host, ec);
  if (ec) return Status::InvalidArgument("bad --host '" + impl_->options.host + "': " + ec.message());
  tcp::endpoint endpoint(address, static_cast<unsigned short>(impl_->options.port));
  auto& acc = impl_->acceptor;
  acc.open(endpoint.protocol(), ec);
  if (!ec) acc.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acc.bind(endpoint, ec);
  if (!ec) acc.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) return Status::IoError("cannot listen on " + impl_->options.host + ":" + std::to_string(impl_->options.port) + ": " + ec.message());
  impl_->bound_port = acc.local_endpoint().port();
  impl_->DoAccept();
  for (int i = 0; i < std::max(1, impl_->options.threads); ++i) impl_->threads.emplace_back([this] { impl_->ioc.run(); });
  return Status::Ok();
}

int HttpServer::port() const { return impl_->bound_port; }

void HttpServer::Stop() {
  asio::post(impl_->ioc, [this] {
    beast::error_code ec;
    impl_->acceptor.close(ec);
  });
  impl_->ioc.stop();
}

void HttpServer::Wait() {
  for (std::thread& t : impl_->threads)
    if (t.joinable()) t.join();
  impl_->threads.clear();
}

}  // namespace gda::http
