// The transport alone: gda's HttpServer (Beast, the same I/O threads, limits
// and WebSocket path as `gda serve`) answering every message with a fixed
// agent-sized reply, with no JSON parse, no agent and no store. What
// `scripts/loadtest --echo 1` measures against it is the floor under any
// HIT service built on this transport, on this machine, with the load client
// on the same cores.
//
//   gda_ws_echo_serve [--threads N] [--reply-bytes B]
//
// Prints "gda_ws_echo_serve: listening on http://127.0.0.1:PORT/" and serves
// until SIGINT or SIGTERM.
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <memory>
#include <string>

#include "server/http/http_server.h"

namespace {

class Echo : public gda::http::WebSocketHandler {
 public:
  explicit Echo(size_t reply_bytes) {
    // {"type":"agent","output":{"text":"xxx..."}}: the size of an agent's reply.
    const std::string head = R"({"type":"agent","output":{"text":")", tail = R"("}})";
    reply_ = head + std::string(reply_bytes > head.size() + tail.size() ? reply_bytes - head.size() - tail.size() : 1, 'x') +
             tail;
  }
  void OnOpen(const std::shared_ptr<gda::http::WebSocketConnection>&) override {}
  void OnMessage(const std::shared_ptr<gda::http::WebSocketConnection>& conn, std::string) override { conn->Send(reply_); }
  void OnClose(const std::shared_ptr<gda::http::WebSocketConnection>&, const std::string&) override {}

 private:
  std::string reply_;
};

}  // namespace

int main(int argc, char** argv) {
  int threads = 2;
  size_t reply_bytes = 330;  // a served turn's reply, on average, in the real-agent load test
  for (int i = 1; i < argc; i += 2) {
    const std::string flag = argv[i];
    const long value = i + 1 < argc ? std::atol(argv[i + 1]) : 0;
    if (flag == "--threads" && value >= 1) threads = static_cast<int>(value);
    else if (flag == "--reply-bytes" && value >= 1) reply_bytes = static_cast<size_t>(value);
    else {
      std::cerr << "usage: gda_ws_echo_serve [--threads N] [--reply-bytes B] (N, B positive integers)\n";
      return 2;
    }
  }
  // Blocked before the I/O threads start, so that only sigwait below takes them.
  sigset_t set;
  sigemptyset(&set);
  sigaddset(&set, SIGINT);
  sigaddset(&set, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &set, nullptr);
  gda::http::HttpServerOptions options;
  options.port = 0;
  options.threads = threads;
  options.max_connections_per_address = 0;
  gda::http::HttpServer server(options);
  gda::http::WebSocketOptions ws;
  ws.idle_timeout_s = 120;
  server.WebSocket("/ws", std::make_shared<Echo>(reply_bytes), ws);
  if (auto s = server.Start(); !s.ok()) {
    std::cerr << "gda_ws_echo_serve: " << s.message() << "\n";
    return 1;
  }
  std::cout << "gda_ws_echo_serve: listening on http://127.0.0.1:" << server.port() << "/" << std::endl;
  int sig = 0;
  sigwait(&set, &sig);
  server.Stop();
  server.Wait();
  return 0;
}
