// The only translation unit that includes Beast (each costs ~25 s to compile).
#include <utility>  // before Boost, for -std=c++20 builds
#include "server/http/http_server.h"

#include <spdlog/spdlog.h>

#include <boost/asio/executor_work_guard.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/asio/signal_set.hpp>
#include <boost/asio/steady_timer.hpp>
#include <boost/asio/strand.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <sys/resource.h>

#include <cerrno>
#include <thread>
#include <vector>

#include "agent/util/strings.h"
#include "server/http/connection_limits.h"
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
  explicit HttpServerImpl(HttpServerOptions o) : options(std::move(o)) {}
  HttpServerOptions options;
  // Declared before ioc so that they outlive every session it destroys.
  std::unique_ptr<ConnectionLimits> limits;
  std::unique_ptr<MessageBudget> message_budget;
  LogThrottle accept_log{std::chrono::seconds(10)};
  LogThrottle refuse_log{std::chrono::seconds(10)};
  std::vector<Route> routes;
  std::vector<Route> prefix_routes;
  std::vector<WebSocketRoute> websockets;
  std::vector<StaticFiles> folders;
  // One io_context per I/O thread, each connection on one of them (round
  // robin): a handler that posts to its own connection (a reply, Beast's own
  // steps) stays on the thread's private queue instead of waking another I/O
  // thread through the shared one. The first also runs the acceptor.
  std::vector<std::unique_ptr<asio::io_context>> iocs = [this] {
    std::vector<std::unique_ptr<asio::io_context>> v;
    for (int i = 0; i < std::max(1, options.threads); ++i) v.push_back(std::make_unique<asio::io_context>(1));
    return v;
  }();
  // Each keeps running while it has no connection yet (run() returns when out of work).
  std::vector<asio::executor_work_guard<asio::io_context::executor_type>> keep_running = [this] {
    std::vector<asio::executor_work_guard<asio::io_context::executor_type>> v;
    for (auto& ioc : iocs) v.push_back(asio::make_work_guard(*ioc));
    return v;
  }();
  size_t next_ioc = 0;
  tcp::acceptor acceptor{*iocs[0]};
  asio::steady_timer accept_timer{*iocs[0]};
  int accept_backoff_ms = 0;
  std::vector<std::thread> threads;
  int bound_port = 0;

  HttpResponse Dispatch(const HttpRequest& req) const;
  const WebSocketRoute* FindWebSocket(const HttpRequest& req) const;
  void DoAccept();
  void OnAcceptError(const beast::error_code& ec);
  void Admit(tcp::socket socket);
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
// A request's headers must arrive within header_timeout_s and its body within
// body_timeout_s; our own timer (not tcp_stream's, which closes the socket)
// cancels the read so that a 408 can still be sent.
class HttpSession : public std::enable_shared_from_this<HttpSession> {
 public:
  HttpSession(tcp::socket socket, HttpServerImpl& server, std::shared_ptr<ConnectionTicket> ticket)
      : stream_(std::move(socket)), timer_(stream_.get_executor()), server_(server), ticket_(std::move(ticket)) {}
  ~HttpSession() { ReleaseBody(); }
  void Start() { DoReadHeader(); }

 private:
  void Arm(int seconds) {
    const uint64_t generation = ++timer_generation_;
    timer_.expires_after(std::chrono::seconds(seconds));
    timer_.async_wait([self = shared_from_this(), generation](beast::error_code ec) {
      if (ec || generation != self->timer_generation_) return;  // the read finished first
      self->timed_out_ = true;
      beast::error_code ignored;
      self->stream_.socket().cancel(ignored);
    });
  }
  void Disarm() {
    ++timer_generation_;
    timer_.cancel();
  }

  void DoReadHeader() {
    parser_.emplace();
    parser_->header_limit(static_cast<std::uint32_t>(server_.options.max_header_bytes));
    parser_->body_limit(server_.options.max_body_bytes);
    timed_out_ = false;
    stream_.expires_never();
    Arm(server_.options.header_timeout_s);
    bhttp::async_read_header(stream_, buffer_, *parser_,
                             beast::bind_front_handler(&HttpSession::OnReadHeader, shared_from_this()));
  }

  void OnReadHeader(beast::error_code ec, std::size_t) {
    if (ec) return OnReadError(ec);
    if (parser_->get().target().size() > server_.options.max_target_bytes)
      return Refuse(414, "request target too long\n");
    if (parser_->is_done()) {
      Disarm();
      return Handle();
    }
    // The body will be held until it is whole: take it (or, chunked, the body
    // limit) from the same global budget as WebSocket messages arriving.
    const auto length = parser_->content_length();
    const size_t reserve = length ? static_cast<size_t>(*length) : server_.options.max_body_bytes;
    if (reserve > server_.options.max_body_bytes) return Refuse(413, "request body too large\n");
    if (!server_.message_budget->Take(reserve)) return Refuse(503, "server busy: too many request bodies arriving\n");
    body_reserved_ = reserve;
    Arm(server_.options.body_timeout_s);
    bhttp::async_read(stream_, buffer_, *parser_, beast::bind_front_handler(&HttpSession::OnReadBody, shared_from_this()));
  }

  void OnReadBody(beast::error_code ec, std::size_t) {
    if (ec) return OnReadError(ec);
    Disarm();
    Handle();
  }

  void ReleaseBody() {
    server_.message_budget->Give(body_reserved_);
    body_reserved_ = 0;
  }

  void OnReadError(beast::error_code ec) {
    Disarm();
    ReleaseBody();
    if (timed_out_) {
      // An idle keep-alive connection (nothing of a next request) closes quietly.
      if (parser_->got_some() || buffer_.size() > 0) return Refuse(408, "request timeout\n");
      return Close();
    }
    if (ec == bhttp::error::end_of_stream) return Close();
    if (ec == bhttp::error::body_limit) return Refuse(413, "request body too large\n");
    if (ec == bhttp::error::header_limit) {
      // Beast consumes the request line before the fields: no target yet
      // means the request line alone went over the limit.
      const auto target = parser_->get().target();
      if (target.empty() || target.size() > server_.options.max_target_bytes)
        return Refuse(414, "request target too long\n");
      return Refuse(431, "request header fields too large\n");
    }
    if (ec.category() == beast::error_code(bhttp::error::bad_target).category()) return Refuse(400, "bad request\n");
    return Close();
  }

  void Handle() {
    const auto& msg = parser_->get();
    HttpRequest req;
    req.method = std::string(msg.method_string());
    std::string target(msg.target());
    size_t q = target.find('?');
    req.path = target.substr(0, q);
    if (q != std::string::npos) req.query = ParseQuery(target.substr(q + 1));
    for (const auto& field : msg) req.headers[ToLower(std::string(field.name_string()))] = std::string(field.value());
    req.body = msg.body();
    ReleaseBody();  // copied out; the parser's copy goes with the next request
    req.headers.erase("x-gda-remote");  // ours only, never the client's
    beast::error_code ec;
    auto ep = stream_.socket().remote_endpoint(ec);
    if (!ec) req.headers["x-gda-remote"] = ep.address().to_string();
    if (const WebSocketRoute* ws = server_.FindWebSocket(req)) {
      auto origin = req.headers.find("origin");
      auto host = req.headers.find("host");
      if (!OriginAllowed(origin == req.headers.end() ? "" : origin->second,
                         host == req.headers.end() ? "" : host->second, ws->options))
        return Refuse(403, "WebSocket origin not allowed\n");
      return StartWebSocketSession(std::move(stream_), parser_->release(), std::move(req), ws->handler, ws->options,
                                   std::move(ticket_), server_.message_budget.get());
    }
    HttpResponse res;
    try {
      res = server_.Dispatch(req);
    } catch (const std::exception& e) {
      // One place maps unexpected handler failures to a logged 500.
      spdlog::error("http {} {}: {}", req.method, req.path, e.what());
      res = HttpResponse::Text("internal error\n", 500);
    }
    Reply(std::move(res), msg.keep_alive(), msg.method() == bhttp::verb::head);
  }

  // Answers a request that cannot be read on; the connection closes after it.
  void Refuse(int status, const std::string& text) {
    Disarm();
    const bool head = parser_ && parser_->get().method() == bhttp::verb::head;
    Reply(HttpResponse::Text(text, status), false, head);
  }

  void Reply(HttpResponse res, bool keep_alive, bool head) {
    auto out = std::make_shared<bhttp::response<bhttp::string_body>>(static_cast<bhttp::status>(res.status), 11);
    out->set(bhttp::field::server, "gda");
    if (!res.content_type.empty()) out->set(bhttp::field::content_type, res.content_type);
    out->set("X-Content-Type-Options", "nosniff");
    for (const auto& [k, v] : res.headers) out->set(k, v);
    for (const auto& [k, v] : server_.options.response_headers)
      if (out->find(k) == out->end()) out->set(k, v);
    out->keep_alive(keep_alive);
    out->body() = std::move(res.body);
    out->prepare_payload();
    if (!head) return Write(std::move(out));
    // HEAD: the headers GET would send, Content-Length included, and no body
    // (a body here would be read as the start of the next response).
    bhttp::response_header<> header = out->base();
    Write(std::make_shared<bhttp::response<bhttp::empty_body>>(std::move(header)));
  }

  template <class Message>
  void Write(std::shared_ptr<Message> out) {
    stream_.expires_after(std::chrono::seconds(30));  // a reader that never reads
    bhttp::async_write(stream_, *out, [self = shared_from_this(), out](beast::error_code ec, std::size_t) {
      if (ec || !out->keep_alive()) return self->Close();
      self->DoReadHeader();
    });
  }

  void Close() {
    beast::error_code ec;
    stream_.socket().shutdown(tcp::socket::shutdown_send, ec);
  }

  beast::tcp_stream stream_;
  asio::steady_timer timer_;
  uint64_t timer_generation_ = 0;
  bool timed_out_ = false;
  beast::flat_buffer buffer_;
  std::optional<bhttp::request_parser<bhttp::string_body>> parser_;
  HttpServerImpl& server_;
  std::shared_ptr<ConnectionTicket> ticket_;
  size_t body_reserved_ = 0;  // bytes of server_.message_budget held for a body arriving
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
    if (r.path == req.path && (r.method == req.method || (r.method == "GET" && req.method == "HEAD")))
      return r.handler(req);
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
  asio::io_context& ioc = *iocs[next_ioc++ % iocs.size()];
  acceptor.async_accept(asio::make_strand(ioc), [this](beast::error_code ec, tcp::socket socket) {
    if (ec == asio::error::operation_aborted) return;
    if (ec) return OnAcceptError(ec);
    accept_backoff_ms = 0;
    Admit(std::move(socket));
    DoAccept();
  });
}

// Out of descriptors (EMFILE, ENFILE) or kernel memory, the connection stays
// queued and accept fails again at once: wait, 10 ms doubling to 1 s, rather
// than spin; one log line per 10 s says how many were not logged.
void HttpServerImpl::OnAcceptError(const beast::error_code& ec) {
  const int e = ec.value();
  const bool resources = ec.category() == asio::error::get_system_category() &&
                         (e == EMFILE || e == ENFILE || e == ENOBUFS || e == ENOMEM);
  accept_backoff_ms = resources ? std::min(1000, accept_backoff_ms == 0 ? 10 : accept_backoff_ms * 2) : 0;
  size_t suppressed = 0;
  if (accept_log.Allow(&suppressed))
    spdlog::warn("accept: {} ({} connections open; retrying in {} ms; {} more accept errors since the last line)",
                 ec.message(), limits->open(), accept_backoff_ms, suppressed);
  if (accept_backoff_ms == 0) return DoAccept();
  accept_timer.expires_after(std::chrono::milliseconds(accept_backoff_ms));
  accept_timer.async_wait([this](beast::error_code wait_ec) {
    if (!wait_ec) DoAccept();
  });
}

// Over a cap, the peer gets a short 503 (server full) or 429 (its address
// full) written without waiting, and the socket closes.
void HttpServerImpl::Admit(tcp::socket socket) {
  beast::error_code ec;
  auto ep = socket.remote_endpoint(ec);
  if (ec) return;  // gone already
  const std::string address = ep.address().to_string();
  std::shared_ptr<ConnectionTicket> ticket;
  const ConnectionLimits::Verdict verdict = limits->Admit(address, &ticket);
  if (verdict == ConnectionLimits::Verdict::kAdmitted)
    return std::make_shared<HttpSession>(std::move(socket), *this, std::move(ticket))->Start();
  const bool full = verdict == ConnectionLimits::Verdict::kServerFull;
  const std::string text = full ? "server busy: too many connections\n" : "too many connections from your address\n";
  const std::string reply = std::string(full ? "HTTP/1.1 503 Service Unavailable" : "HTTP/1.1 429 Too Many Requests") +
                            "\r\nServer: gda\r\nContent-Type: text/plain; charset=utf-8\r\nRetry-After: 5\r\n"
                            "Connection: close\r\nContent-Length: " + std::to_string(text.size()) + "\r\n\r\n" + text;
  socket.non_blocking(true, ec);
  char drain[4096];  // what the peer sent already, so that closing does not reset before our reply
  socket.read_some(asio::buffer(drain), ec);
  asio::write(socket, asio::buffer(reply), ec);
  socket.shutdown(tcp::socket::shutdown_send, ec);
  socket.close(ec);
  size_t suppressed = 0;
  if (refuse_log.Allow(&suppressed))
    spdlog::warn("refused a connection from {}: {} ({} open, caps {} in all and {} per address; {} more refused since)",
                 address, full ? "server full" : "address full", limits->open(), limits->max_total(),
                 limits->max_per_address(), suppressed);
}

HttpServer::HttpServer(HttpServerOptions options) : impl_(std::make_unique<HttpServerImpl>(std::move(options))) {
  impl_->message_budget = std::make_unique<MessageBudget>(impl_->options.max_pending_message_bytes);
}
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
  size_t max_total = impl_->options.max_connections;
  if (max_total == 0) {
    rlimit nofile{};
    getrlimit(RLIMIT_NOFILE, &nofile);
    max_total = nofile.rlim_cur > 80 ? static_cast<size_t>(nofile.rlim_cur) - 64 : 16;
  }
  impl_->limits = std::make_unique<ConnectionLimits>(max_total, impl_->options.max_connections_per_address);

  tcp::endpoint endpoint(address, static_cast<unsigned short>(impl_->options.port));
  auto& acc = impl_->acceptor;
  acc.open(endpoint.protocol(), ec);
  if (!ec) acc.set_option(asio::socket_base::reuse_address(true), ec);
  if (!ec) acc.bind(endpoint, ec);
  if (!ec) acc.listen(asio::socket_base::max_listen_connections, ec);
  if (ec) return Status::IoError("cannot listen on " + impl_->options.host + ":" + std::to_string(impl_->options.port) + ": " + ec.message());
  impl_->bound_port = acc.local_endpoint().port();
  impl_->DoAccept();
  for (auto& ioc : impl_->iocs) impl_->threads.emplace_back([ioc = ioc.get()] { ioc->run(); });
  return Status::Ok();
}

int HttpServer::port() const { return impl_->bound_port; }
size_t HttpServer::max_connections() const { return impl_->limits ? impl_->limits->max_total() : 0; }

void HttpServer::Stop() {
  asio::post(*impl_->iocs[0], [this] {
    beast::error_code ec;
    impl_->acceptor.close(ec);
  });
  for (auto& ioc : impl_->iocs) ioc->stop();
}

void HttpServer::Wait() {
  for (std::thread& t : impl_->threads)
    if (t.joinable()) t.join();
  impl_->threads.clear();
}

}  // namespace gda::http
