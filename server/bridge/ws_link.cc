#include "server/bridge/ws_link.h"

#include <boost/asio/connect.hpp>
#include <boost/asio/io_context.hpp>
#include <boost/asio/ip/tcp.hpp>
#include <boost/beast/core.hpp>
#include <boost/beast/http.hpp>
#include <boost/beast/websocket.hpp>
#include <deque>
#include <optional>

namespace gda::bridge {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace http = beast::http;
namespace websocket = beast::websocket;
using tcp = asio::ip::tcp;

constexpr auto kConnectTimeout = std::chrono::seconds(5);
constexpr auto kSendTimeout = std::chrono::seconds(10);

Status SplitHostPort(const std::string& server, std::string* host, std::string* port) {
  const size_t colon = server.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == server.size() ||
      server.find_first_not_of("0123456789", colon + 1) != std::string::npos)
    return Status::InvalidArgument("--server must be HOST:PORT, got '" + server + "'");
  *host = server.substr(0, colon);
  *port = server.substr(colon + 1);
  return Status::Ok();
}

struct WsLink::Impl {
  std::string host, port;
  std::unique_ptr<asio::io_context> ioc;
  std::unique_ptr<websocket::stream<beast::tcp_stream>> ws;
  beast::flat_buffer buffer;
  std::deque<std::string> inbox;
  std::optional<beast::error_code> failed;  // set once the connection is gone

  void StartRead() {
    ws->async_read(buffer, [this](beast::error_code ec, size_t) {
      if (ec) {
        failed = ec;
        return;
      }
      inbox.push_back(beast::buffers_to_string(buffer.data()));
      buffer.consume(buffer.size());
      StartRead();
    });
  }

  // Runs handlers until `done` or the deadline; false on timeout.
  template <typename Done>
  bool RunUntil(Done done, std::chrono::steady_clock::time_point deadline) {
    while (!done()) {
      if (ioc->stopped()) ioc->restart();
      const auto left = deadline - std::chrono::steady_clock::now();
      if (left <= std::chrono::steady_clock::duration::zero()) return false;
      ioc->run_one_for(left);
    }
    return true;
  }
};

WsLink::WsLink(std::string server) : impl_(std::make_unique<Impl>()) {
  if (!SplitHostPort(server, &impl_->host, &impl_->port).ok()) impl_->host = server;  // Connect reports it
}

WsLink::~WsLink() = default;

Status WsLink::Connect() {
  Impl& m = *impl_;
  m.ws.reset();
  m.ioc = std::make_unique<asio::io_context>();
  m.inbox.clear();
  m.buffer.consume(m.buffer.size());
  m.failed.reset();
  beast::error_code ec;
  tcp::resolver resolver(*m.ioc);
  auto endpoints = resolver.resolve(m.host, m.port, ec);
  if (ec) return Status::IoError("resolve " + m.host + ":" + m.port + ": " + ec.message());
  m.ws = std::make_unique<websocket::stream<beast::tcp_stream>>(*m.ioc);
  beast::tcp_stream& tcp_layer = beast::get_lowest_layer(*m.ws);
  tcp_layer.expires_after(kConnectTimeout);
  tcp_layer.connect(endpoints, ec);
  if (ec) return Status::IoError("connect " + m.host + ":" + m.port + ": " + ec.message());
  m.ws->set_option(websocket::stream_base::decorator(
      [](websocket::request_type& req) { req.set(http::field::user_agent, "gda-robot-bridge"); }));
  m.ws->read_message_max(1 << 20);
  m.ws->handshake(m.host + ":" + m.port, "/ws", ec);
  if (ec) return Status::IoError("WebSocket handshake: " + ec.message());
  tcp_layer.expires_never();
  m.ws->set_option(websocket::stream_base::timeout::suggested(beast::role_type::client));
  m.StartRead();
  return Status::Ok();
}

Status WsLink::Send(const std::string& text) {
  Impl& m = *impl_;
  if (!m.ws || m.failed) return Status::IoError("not connected");
  bool done = false;
  beast::error_code result;
  m.ws->text(true);
  m.ws->async_write(asio::buffer(text), [&](beast::error_code ec, size_t) {
    result = ec;
    done = true;
  });
  if (!m.RunUntil([&] { return done; }, std::chrono::steady_clock::now() + kSendTimeout)) {
    m.failed = beast::error_code(asio::error::timed_out);
    return Status::IoError("send timed out");
  }
  if (result) return Status::IoError("send: " + result.message());
  return Status::Ok();
}

Result<std::string> WsLink::Receive(Millis timeout) {
  Impl& m = *impl_;
  if (!m.ws) return Status::IoError("not connected");
  m.RunUntil([&] { return !m.inbox.empty() || m.failed.has_value(); }, std::chrono::steady_clock::now() + timeout);
  if (!m.inbox.empty()) {
    std::string text = std::move(m.inbox.front());
    m.inbox.pop_front();
    return text;
  }
  if (m.failed) return Status::IoError("connection lost: " + m.failed->message());
  return Status::NotFound("no message in time");
}

Result<std::string> WsLink::FetchWorld() {
  Impl& m = *impl_;
  asio::io_context ioc;
  beast::error_code ec;
  tcp::resolver resolver(ioc);
  auto endpoints = resolver.resolve(m.host, m.port, ec);
  if (ec) return Status::IoError("resolve " + m.host + ":" + m.port + ": " + ec.message());
  beast::tcp_stream stream(ioc);
  stream.expires_after(kConnectTimeout);
  stream.connect(endpoints, ec);
  if (ec) return Status::IoError("connect " + m.host + ":" + m.port + ": " + ec.message());
  http::request<http::empty_body> req{http::verb::get, "/api/world", 11};
  req.set(http::field::host, m.host);
  req.set(http::field::user_agent, "gda-robot-bridge");
  http::write(stream, req, ec);
  beast::flat_buffer buffer;
  http::response<http::string_body> res;
  if (!ec) http::read(stream, buffer, res, ec);
  if (ec) return Status::IoError("GET /api/world: " + ec.message());
  stream.socket().shutdown(tcp::socket::shutdown_both, ec);
  if (res.result() != http::status::ok)
    return Status::IoError("GET /api/world: HTTP " + std::to_string(res.result_int()));
  return res.body();
}

}  // namespace gda::bridge
