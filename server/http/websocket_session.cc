// The second (and last) Beast translation unit: one WebSocket connection.
// Every completion handler runs on the connection's strand; Send and Close
// from other threads post onto it. Errors are error_codes, never exceptions.
#include <utility>  // before Boost, for -std=c++20 builds
#include "server/http/websocket_session.h"

#include <spdlog/spdlog.h>

#include <atomic>
#include <boost/asio/post.hpp>
#include <boost/beast/websocket.hpp>
#include <chrono>
#include <deque>

namespace gda::http {

namespace asio = boost::asio;
namespace beast = boost::beast;
namespace websocket = beast::websocket;

namespace {

std::atomic<uint64_t> next_id{1};

class WebSocketSession : public WebSocketConnection, public std::enable_shared_from_this<WebSocketSession> {
 public:
  WebSocketSession(beast::tcp_stream stream, beast::http::request<beast::http::string_body> upgrade, HttpRequest plain,
                   std::shared_ptr<WebSocketHandler> handler, const WebSocketOptions& options,
                   std::shared_ptr<ConnectionTicket> ticket, MessageBudget* budget)
      : ws_(std::move(stream)),
        ticket_(std::move(ticket)),
        budget_(budget),
        upgrade_(std::move(upgrade)),
        request_(std::move(plain)),
        handler_(std::move(handler)),
        options_(options),
        id_(next_id++),
        tokens_(options.burst),
        last_refill_(std::chrono::steady_clock::now()) {
    beast::error_code ec;
    auto ep = beast::get_lowest_layer(ws_).socket().remote_endpoint(ec);
    if (!ec) remote_ = ep.address().to_string() + ":" + std::to_string(ep.port());
  }
  ~WebSocketSession() override { budget_->Give(accounted_); }

  void Start() {
    beast::get_lowest_layer(ws_).expires_never();  // the websocket timeout takes over
    websocket::stream_base::timeout timeout{std::chrono::seconds(30), std::chrono::seconds(options_.idle_timeout_s),
                                            /*keep_alive_pings=*/true};
    ws_.set_option(timeout);
    ws_.set_option(websocket::stream_base::decorator(
        [](websocket::response_type& res) { res.set(beast::http::field::server, "gda"); }));
    // Messages up to 4x the limit are read and answered with an error; beyond
    // that Beast closes with 1009 (too big) so that nobody can make us buffer much.
    ws_.read_message_max(options_.max_message_bytes * 4);
    ws_.async_accept(upgrade_, beast::bind_front_handler(&WebSocketSession::OnAccept, shared_from_this()));
  }

  uint64_t id() const override { return id_; }
  const HttpRequest& request() const override { return request_; }
  const std::string& remote() const override { return remote_; }

  void Send(std::string text) override {
    asio::post(ws_.get_executor(), [self = shared_from_this(), text = std::move(text)]() mutable {
      self->Enqueue(std::move(text));
    });
  }

  void Close(std::string reason) override {
    asio::post(ws_.get_executor(), [self = shared_from_this(), reason = std::move(reason)]() mutable {
      if (self->closing_) return;
      self->closing_ = true;
      self->close_reason_ = reason.substr(0, 120);  // a close frame's reason holds at most 123 bytes
      if (self->queue_.empty()) self->DoClose();
    });
  }

 private:
  void OnAccept(beast::error_code ec) {
    if (ec) return;  // not a WebSocket after all, or the peer went away: nothing was opened
    opened_ = true;
    handler_->OnOpen(shared_from_this());
    DoRead();
  }

  // A message is read in pieces of at most kReadPiece so that what a session
  // holds of a message still arriving is counted against the global budget
  // as it grows (2,000 peers each stalling in a 250 KB frame would otherwise
  // hold 500 MB); a session that would go over it is closed with 1013.
  static constexpr size_t kReadPiece = 16 * 1024;

  void DoRead() {
    ws_.async_read_some(buffer_, kReadPiece, beast::bind_front_handler(&WebSocketSession::OnRead, shared_from_this()));
  }

  void OnRead(beast::error_code ec, std::size_t) {
    if (ec == websocket::error::closed) return Finish("closed by peer");
    if (ec == beast::error::timeout) return Finish("idle timeout");
    if (ec == websocket::error::message_too_big) return Finish("message too big");
    if (ec == websocket::error::bad_frame_payload) return Finish("invalid UTF-8 in a text frame");
    if (ec) return Finish("read: " + ec.message());
    if (!AccountBuffer()) {
      buffer_ = beast::flat_buffer();
      AccountBuffer();
      return CloseWith(websocket::close_code::try_again_later, "server busy: too many messages arriving at once");
    }
    if (!ws_.is_message_done()) return DoRead();
    std::string text = beast::buffers_to_string(buffer_.data());
    buffer_.consume(buffer_.size());
    if (buffer_.capacity() > 2 * kReadPiece) buffer_ = beast::flat_buffer();  // give a big message's memory back
    AccountBuffer();
    const bool binary = ws_.got_binary();
    if (!TakeToken()) {
      Reject("rate_limited", "too many messages: at most " + std::to_string(options_.messages_per_second) +
                                 " per second; this one was dropped");
    } else if (text.size() > options_.max_message_bytes) {
      Reject("too_large", "message of " + std::to_string(text.size()) + " bytes is over the limit of " +
                              std::to_string(options_.max_message_bytes) + "; it was dropped");
    } else if (binary && !IsValidUtf8(text)) {
      // Text frames are checked by Beast (RFC 6455 closes with 1007); binary
      // frames carrying JSON are checked here so the session can go on.
      Reject("invalid_utf8", "message is not valid UTF-8; it was dropped");
    } else {
      handler_->OnMessage(shared_from_this(), std::move(text));
    }
    if (!finished_) DoRead();
  }

  // Brings the budget in line with what buffer_ costs (its capacity). False,
  // with nothing taken, when the growth does not fit.
  bool AccountBuffer() {
    const size_t now = buffer_.capacity();
    if (now > accounted_ && !budget_->Take(now - accounted_)) return false;
    if (now < accounted_) budget_->Give(accounted_ - now);
    accounted_ = now;
    return true;
  }

  void CloseWith(websocket::close_code code, std::string reason) {
    if (closing_) return;
    closing_ = true;
    close_code_ = code;
    close_reason_ = std::move(reason);
    if (!writing_) DoClose();
  }

  bool TakeToken() {
    auto now = std::chrono::steady_clock::now();
    double dt = std::chrono::duration<double>(now - last_refill_).count();
    last_refill_ = now;
    tokens_ = std::min(options_.burst, tokens_ + dt * options_.messages_per_second);
    if (tokens_ < 1) return false;
    tokens_ -= 1;
    return true;
  }

  void Reject(const std::string& code, const std::string& message) {
    handler_->OnRejected(code);
    Enqueue(ErrorMessage(code, message));
  }

  void Enqueue(std::string text) {
    if (closing_ || finished_) return;
    queued_bytes_ += text.size();
    queue_.push_back(std::move(text));
    if (queued_bytes_ > options_.max_queued_bytes) {
      queue_.clear();
      queued_bytes_ = 0;
      closing_ = true;
      close_reason_ = "client too slow";
      if (!writing_) DoClose();
      return;
    }
    if (!writing_) DoWrite();
  }

  void DoWrite() {
    writing_ = true;
    ws_.text(true);
    ws_.async_write(asio::buffer(queue_.front()), beast::bind_front_handler(&WebSocketSession::OnWrite, shared_from_this()));
  }

  void OnWrite(beast::error_code ec, std::size_t) {
    writing_ = false;
    if (ec) return Finish("write: " + ec.message());
    if (!queue_.empty()) {
      queued_bytes_ -= queue_.front().size();
      queue_.pop_front();
    }
    if (!queue_.empty()) return DoWrite();
    if (closing_) DoClose();
  }

  void DoClose() {
    if (close_sent_ || finished_) return;
    close_sent_ = true;
    ws_.async_close(websocket::close_reason(close_code_, close_reason_),
                    [self = shared_from_this()](beast::error_code) { self->Finish(self->close_reason_); });
  }

  void Finish(const std::string& reason) {
    if (finished_) return;
    finished_ = true;
    if (opened_) handler_->OnClose(shared_from_this(), reason);
  }

  websocket::stream<beast::tcp_stream> ws_;
  std::shared_ptr<ConnectionTicket> ticket_;
  MessageBudget* budget_;
  size_t accounted_ = 0;  // bytes of budget_ that buffer_ holds
  websocket::close_code close_code_ = websocket::close_code::normal;
  beast::http::request<beast::http::string_body> upgrade_;
  HttpRequest request_;
  std::shared_ptr<WebSocketHandler> handler_;
  WebSocketOptions options_;
  uint64_t id_;
  std::string remote_;
  beast::flat_buffer buffer_;
  std::deque<std::string> queue_;
  size_t queued_bytes_ = 0;
  double tokens_;
  std::chrono::steady_clock::time_point last_refill_;
  bool opened_ = false, writing_ = false, closing_ = false, close_sent_ = false, finished_ = false;
  std::string close_reason_;
};

}  // namespace

void StartWebSocketSession(beast::tcp_stream stream, beast::http::request<beast::http::string_body> upgrade,
                           HttpRequest plain, std::shared_ptr<WebSocketHandler> handler, const WebSocketOptions& options,
                           std::shared_ptr<ConnectionTicket> ticket, MessageBudget* budget) {
  std::make_shared<WebSocketSession>(std::move(stream), std::move(upgrade), std::move(plain), std::move(handler), options,
                                     std::move(ticket), budget)
      ->Start();
}

}  // namespace gda::http
