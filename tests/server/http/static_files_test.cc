#include "server/http/static_files.h"

#include <gtest/gtest.h>

namespace gda::http {
namespace {

TEST(StaticFiles, ServesIndexForTheRoot) {
  StaticFiles web("/", GDA_TEST_WEB_DIR);
  auto r = web.Serve("/", "");
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->content_type, "text/html; charset=utf-8");
  EXPECT_NE(r->body.find("<html"), std::string::npos);
}

TEST(StaticFiles, ServesMapsAsPngWithAnEtag) {
  StaticFiles maps("/maps/", std::string(GDA_TEST_DATA_DIR) + "/office/maps");
  auto r = maps.Serve("/maps/3414a.png", "");
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->status, 200);
  EXPECT_EQ(r->content_type, "image/png");
  EXPECT_EQ(r->body.substr(1, 3), "PNG");
  ASSERT_TRUE(r->headers.count("ETag"));
  auto again = maps.Serve("/maps/3414a.png", r->headers["ETag"]);
  EXPECT_EQ(again->status, 304);
  EXPECT_TRUE(again->body.empty());
}

TEST(StaticFiles, NothingOutsideTheRootCanBeReached) {
  StaticFiles maps("/maps/", std::string(GDA_TEST_DATA_DIR) + "/office/maps");
  for (const char* path : {"/maps/../people.csv", "/maps/%2e%2e/people.csv", "/maps/..%2fpeople.csv",
                           "/maps/%2fetc%2fpasswd", "/maps/.hidden", "/maps/nothere.png", "/maps/%zz"}) {
    auto r = maps.Serve(path, "");
    ASSERT_TRUE(r.has_value()) << path;
    EXPECT_EQ(r->status, 404) << path;
  }
  EXPECT_FALSE(maps.Serve("/people/B.png", "").has_value());  // another prefix
}

}  // namespace
}  // namespace gda::http
