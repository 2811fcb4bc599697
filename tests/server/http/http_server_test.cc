// Starts the real Beast server on a loopback port and talks HTTP to it over a
// plain POSIX socket.
#include "server/http/http_server.h"

#include <arpa/inet.h>
#include <gtest/gtest.h>
#include <sys/socket.h>
#include <unistd.h>

namespace gda::http {
namespace {

// Sends `request` and reads until the server closes the connection.
std::string RoundTrip(int port, const std::string& request) {
  int fd = socket(AF_INET, SOCK_STREAM, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_port = htons(static_cast<uint16_t>(port));
  inet_pton(AF_INET, "127.0.0.1", &addr.sin_addr);
  if (connect(fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0) {
    close(fd);
    return "";
  }
  send(fd, request.data(), request.size(), 0);
  std::string out;
  char buf[4096];
  for (ssize_t n; (n = recv(fd, buf, sizeof buf, 0)) > 0;) out.append(buf, static_cast<size_t>(n));
  close(fd);
  return out;
}

class HttpServerTest : public ::testing::Test {
 protected:
  void SetUp() override {
    server_ = std::make_unique<HttpServer>(HttpServerOptions{"127.0.0.1", 0, 2});
    server_->Route("GET", "/healthz", [](const HttpRequest&) { return HttpResponse::Json("{\"status\":\"ok\"}"); });
    server_->Route("GET", "/echo", [](const HttpRequest& r) {
      return HttpResponse::Text(r.query.count("q") ? r.query.at("q") : "none");
    });
    server_->Route("GET", "/boom", [](const HttpRequest&) -> HttpResponse { throw std::runtime_error("boom"); });
    server_->ServeFolder("/", GDA_TEST_WEB_DIR);
    ASSERT_TRUE(server_->Start().ok());
  }
  std::string Get(const std::string& target) {
    return RoundTrip(server_->port(), "GET " + target + " HTTP/1.1\r\nHost: localhost\r\nConnection: close\r\n\r\n");
  }
  std::unique_ptr<HttpServer> server_;
};

TEST_F(HttpServerTest, AnswersHealthz) {
  std::string r = Get("/healthz");
  EXPECT_EQ(r.substr(0, 15), "HTTP/1.1 200 OK");
  EXPECT_NE(r.find("Content-Type: application/json"), std::string::npos);
  EXPECT_NE(r.find("{\"status\":\"ok\"}"), std::string::npos);
}

TEST_F(HttpServerTest, DecodesQueryParameters) {
  EXPECT_NE(Get("/echo?q=https%3A%2F%2Fworkersandbox.example%2Fx+y").find("https://workersandbox.example/x y"),
            std::string::npos);
}

TEST_F(HttpServerTest, ServesThePageAndRefusesTraversal) {
  EXPECT_NE(Get("/").find("<html"), std::string::npos);
  EXPECT_EQ(Get("/../CMakeLists.txt").substr(0, 12), "HTTP/1.1 404");
}

TEST_F(HttpServerTest, AHandlerThatThrowsGivesA500AndTheServerGoesOn) {
  EXPECT_EQ(Get("/boom").substr(0, 12), "HTTP/1.1 500");
  EXPECT_EQ(Get("/healthz").substr(0, 12), "HTTP/1.1 200");
}

TEST_F(HttpServerTest, WrongMethodIs405) {
  std::string r = RoundTrip(server_->port(), "POST /healthz HTTP/1.1\r\nHost: x\r\nContent-Length: 0\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(r.substr(0, 12), "HTTP/1.1 405");
}

TEST_F(HttpServerTest, GarbageRequestDoesNotKillTheServer) {
  RoundTrip(server_->port(), "\x01\x02 not http at all\r\n\r\n");
  EXPECT_EQ(Get("/healthz").substr(0, 12), "HTTP/1.1 200");
}

}  // namespace
}  // namespace gda::http
