#include <gtest/gtest.h>

#include "server/http/metrics.h"
#include "server/http/websocket.h"

namespace gda::http {
namespace {

TEST(IsValidUtf8, AcceptsUtf8AndRefusesOverlongsAndSurrogates) {
  EXPECT_TRUE(IsValidUtf8("plain"));
  EXPECT_TRUE(IsValidUtf8("caf\xc3\xa9 \xf0\x9f\xa4\x96"));
  EXPECT_FALSE(IsValidUtf8("\xff"));
  EXPECT_FALSE(IsValidUtf8("\xc0\xaf"));          // overlong '/'
  EXPECT_FALSE(IsValidUtf8("\xed\xa0\x80"));      // a surrogate
  EXPECT_FALSE(IsValidUtf8("\xe2\x82"));          // truncated
}

TEST(ErrorMessage, IsJsonWithEscapedMessage) {
  EXPECT_EQ(ErrorMessage("bad", "a \"quoted\" word"),
            R"({"code":"bad","fatal":false,"message":"a \"quoted\" word","type":"error"})");
}

TEST(Metrics, RendersPrometheusText) {
  Metrics m;
  m.Describe("gda_turns_total", "counter", "turns");
  m.Increment("gda_turns_total");
  m.Observe("gda_turn_latency_seconds", 0.003);
  std::string text = m.Render();
  EXPECT_NE(text.find("# TYPE gda_turns_total counter\ngda_turns_total 1\n"), std::string::npos);
  EXPECT_NE(text.find("gda_turn_latency_seconds_bucket{le=\"0.005\"} 1"), std::string::npos);
  EXPECT_DOUBLE_EQ(m.Quantile("gda_turn_latency_seconds", 0.99), 0.005);
  m.Set("gda_parse_cache_bytes", 16777216);
  EXPECT_NE(m.Render().find("gda_parse_cache_bytes 16777216\n"), std::string::npos);
}

TEST(Metrics, CollectorsSetTheirFiguresAtEachRender) {
  Metrics m;
  int hits = 0;
  m.AddCollector([&hits](Metrics& out) { out.Set("gda_parse_cache_hits_total", hits, "agent=\"seed\""); });
  hits = 3;
  EXPECT_NE(m.Render().find("gda_parse_cache_hits_total{agent=\"seed\"} 3\n"), std::string::npos);
  hits = 5;  // read again, not remembered
  EXPECT_NE(m.Render().find("gda_parse_cache_hits_total{agent=\"seed\"} 5\n"), std::string::npos);
}

}  // namespace
}  // namespace gda::http

namespace gda::http {
namespace {

TEST(OriginAllowed, OwnHostAndTheListOnly) {
  WebSocketOptions o;  // the MTurk sites by default
  EXPECT_TRUE(OriginAllowed("", "gda.example:443", o));  // not a browser
  EXPECT_TRUE(OriginAllowed("https://gda.example", "gda.example", o));
  EXPECT_TRUE(OriginAllowed("http://127.0.0.1:8080", "127.0.0.1:8080", o));
  EXPECT_TRUE(OriginAllowed("https://www.mturk.com", "gda.example", o));
  EXPECT_TRUE(OriginAllowed("https://workersandbox.mturk.com", "gda.example", o));
  EXPECT_FALSE(OriginAllowed("http://127.0.0.1:9", "127.0.0.1:8080", o));
  EXPECT_FALSE(OriginAllowed("https://gda.example.evil", "gda.example", o));
  EXPECT_FALSE(OriginAllowed("https://www.mturk.com.evil", "gda.example", o));
  EXPECT_FALSE(OriginAllowed("null", "gda.example", o));
  EXPECT_FALSE(OriginAllowed("https://gda.example", "", o));
  o.allowed_origins = {"*"};
  EXPECT_TRUE(OriginAllowed("https://anything.example", "gda.example", o));
}

}  // namespace
}  // namespace gda::http
