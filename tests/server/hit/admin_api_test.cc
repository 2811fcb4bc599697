// The admin API without a socket: its routes called with plain requests over
// a real SQLite store (behind FaultyStore). Every error kind has its one HTTP
// status; the token check comes first and wrong tokens are limited per
// address; the phase calls and verify answer as documented; a store failure
// is a 500 whose SQLite text stays in the log.
#include "server/hit/admin_api.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "server/hit/completion_code.h"
#include "server/store/hit_tables.h"
#include "server/store/migrations.h"
#include "server/store/store_writer.h"
#include "tests/server/hit/faulty_store.h"

namespace gda::hit {
namespace {

using nlohmann::json;
using Kind = AdminError::Kind;

class AdminApiTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const std::string path = ::testing::TempDir() + "/admin_api_" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".sqlite3";
    std::filesystem::remove(path);
    auto db = store::Database::Open(path);
    ASSERT_TRUE(db.ok());
    auto migrations = store::ReadMigrations(store::DefaultMigrationsDir());
    ASSERT_TRUE(migrations.ok());
    ASSERT_TRUE(store::ApplyMigrations(**db, *migrations).ok());
    writer_ = std::make_unique<store::StoreWriter>(std::move(*db));
    store_ = std::make_unique<testing::FaultyStore>(*writer_);
  }
  void Make(const std::string& token, AdminApi::AgentLoader load_agent = {}) {
    api_ = std::make_unique<AdminApi>(*store_, token, "secret-secret-secret", WorkRule{}, std::move(load_agent));
    for (AdminApi::Route& r : api_->Routes()) routes_[r.method + " " + r.path] = r.handler;
  }
  http::HttpResponse Call(const std::string& method, const std::string& path, const std::string& body = "",
                          const std::string& token = "tok", const std::string& address = "192.0.2.7",
                          std::map<std::string, std::string> query = {}) {
    http::HttpRequest req;
    req.method = method;
    req.path = path;
    req.body = body;
    req.query = std::move(query);
    req.headers["x-gda-remote"] = address;
    if (!token.empty()) req.headers["authorization"] = "Bearer " + token;
    auto it = routes_.find(method + " " + path);
    EXPECT_NE(it, routes_.end()) << method << " " << path;
    return it == routes_.end() ? http::HttpResponse{} : it->second(req);
  }

  std::unique_ptr<store::StoreWriter> writer_;
  std::unique_ptr<testing::FaultyStore> store_;
  std::unique_ptr<AdminApi> api_;
  std::map<std::string, http::HttpHandler> routes_;
};

TEST(AdminApiRespond, EveryErrorKindHasItsOneStatus) {
  const std::vector<std::pair<Kind, int>> expected = {
      {Kind::kBadRequest, 400}, {Kind::kUnauthorized, 401},    {Kind::kForbidden, 403}, {Kind::kNotFound, 404},
      {Kind::kConflict, 409},   {Kind::kTooManyRequests, 429}, {Kind::kInternal, 500}};
  for (const auto& [kind, status] : expected) {
    http::HttpResponse res = AdminApi::Respond({AdminError{kind, "why"}, nullptr});
    EXPECT_EQ(res.status, status);
    EXPECT_EQ(json::parse(res.body)["error"], "why");
    EXPECT_EQ(res.headers.count("WWW-Authenticate"), kind == Kind::kUnauthorized ? 1u : 0u);
    EXPECT_EQ(res.headers.count("Retry-After"), kind == Kind::kTooManyRequests ? 1u : 0u);
  }
  http::HttpResponse ok = AdminApi::Respond({std::nullopt, json({{"a", 1}}), 201});
  EXPECT_EQ(ok.status, 201);
  EXPECT_EQ(json::parse(ok.body)["a"], 1);
}

TEST(AdminApiRespond, StoreStatusesMapToKinds) {
  EXPECT_EQ(AdminApi::FromStatus(Status::NotFound("no phase named 'x'")).kind, Kind::kNotFound);
  EXPECT_EQ(AdminApi::FromStatus(Status::InvalidArgument("bad shape")).kind, Kind::kBadRequest);
  AdminError e = AdminApi::FromStatus(testing::FaultyStore::Failure());
  EXPECT_EQ(e.kind, Kind::kInternal);
  EXPECT_EQ(e.message.find("sqlite"), std::string::npos);
}

TEST_F(AdminApiTest, OffWithoutAToken) {
  Make("");
  for (const auto& [route, handler] : routes_) {
    const size_t space = route.find(' ');
    EXPECT_EQ(Call(route.substr(0, space), route.substr(space + 1)).status, 403) << route;
  }
}

TEST_F(AdminApiTest, WrongTokensAreLimitedPerAddress) {
  Make("tok");
  EXPECT_EQ(Call("GET", "/admin/api/phases", "", "").status, 401);
  for (int i = 1; i < 10; ++i) EXPECT_EQ(Call("GET", "/admin/api/phases", "", "guess").status, 401) << i;
  // Blocked before the token is looked at: the right one learns nothing either.
  http::HttpResponse blocked = Call("GET", "/admin/api/phases", "", "tok");
  EXPECT_EQ(blocked.status, 429);
  EXPECT_EQ(blocked.headers.count("Retry-After"), 1u);
  EXPECT_EQ(Call("GET", "/admin/api/phases", "", "tok", "192.0.2.8").status, 200);
}

TEST_F(AdminApiTest, PhaseCallsAnswerWithTheirStatuses) {
  Make("tok");
  const std::string phase = R"({"name":"p1","shape":"paper","split":"train","conditions":[{"name":"c","snapshot":"seed"}]})";
  EXPECT_EQ(Call("POST", "/admin/api/phases", phase).status, 201);
  EXPECT_EQ(Call("POST", "/admin/api/phases", phase).status, 409);
  EXPECT_EQ(Call("POST", "/admin/api/phases", "{not json").status, 400);
  EXPECT_EQ(Call("POST", "/admin/api/phases", R"({"name":"p2","shape":"round","conditions":[]})").status, 400);
  EXPECT_EQ(Call("POST", "/admin/api/phases/open", R"({"name":"nope"})").status, 404);
  EXPECT_EQ(Call("POST", "/admin/api/phases/open", "{}").status, 400);
  http::HttpResponse opened = Call("POST", "/admin/api/phases/open", R"({"name":"p1"})");
  EXPECT_EQ(opened.status, 200);
  EXPECT_EQ(json::parse(opened.body)["status"], "open");
  json list = json::parse(Call("GET", "/admin/api/phases").body);
  bool found = false;
  for (const json& p : list)
    if (p["name"] == "p1") {
      found = true;
      EXPECT_EQ(p["status"], "open");
      EXPECT_TRUE(p.contains("progress"));
    }
  EXPECT_TRUE(found);
}

// A phase whose agent cannot be loaded (its snapshot's files changed, say) is
// not opened to workers, who would each meet "the agent is not ready".
TEST_F(AdminApiTest, APhaseWhoseAgentCannotLoadIsNotOpened) {
  std::vector<std::string> asked;
  bool repaired = false;
  Make("tok", [&asked, &repaired](const std::string& id) {
    asked.push_back(id);
    return id == "broken" && !repaired ? Status::Corruption("broken: files do not match the manifest's content id")
                                       : Status::Ok();
  });
  ASSERT_EQ(Call("POST", "/admin/api/phases",
                 R"({"name":"p1","shape":"paper","split":"train","conditions":[{"name":"a","snapshot":"seed"},)"
                 R"({"name":"b","snapshot":"broken"}]})")
                .status,
            201);
  http::HttpResponse refused = Call("POST", "/admin/api/phases/open", R"({"name":"p1"})");
  EXPECT_EQ(refused.status, 409);
  EXPECT_NE(json::parse(refused.body)["error"].get<std::string>().find("condition 'b': agent snapshot broken cannot be served: broken: files do not match"),
            std::string::npos)
      << refused.body;
  EXPECT_EQ(asked, (std::vector<std::string>{"seed", "broken"}));
  for (const json& p : json::parse(Call("GET", "/admin/api/phases").body))
    if (p["name"] == "p1") {
      EXPECT_EQ(p["status"], "created");
    }
  // The snapshot put right, the same call opens it (asked again, not remembered).
  repaired = true;
  EXPECT_EQ(Call("POST", "/admin/api/phases/open", R"({"name":"p1"})").status, 200);
}

TEST_F(AdminApiTest, VerifyChecksTheCodeAgainstItsAssignment) {
  Make("tok");
  ASSERT_EQ(Call("POST", "/admin/api/phases",
                 R"({"name":"p1","shape":"paper","split":"train","conditions":[{"name":"c","snapshot":"seed"}]})")
                .status,
            201);
  store::AssignmentRow row;
  row.assignment_id = "ASSIGNMENT000001";
  row.hit_id = "HIT0000000000001";
  row.worker_id = "WORKER0000000001";
  row.phase = "p1";
  row.mode = "mturk";
  row.condition = "c";
  row.snapshot_id = "seed";
  std::vector<store::DialogRow> dialogs;
  ASSERT_TRUE(writer_->Run([&](store::Database& db) { return store::InsertAssignment(db, row, dialogs); }).ok());
  const std::string code =
      CompletionCode("secret-secret-secret", row.assignment_id, row.worker_id, row.hit_id);
  EXPECT_EQ(Call("GET", "/admin/api/verify", "", "tok", "192.0.2.7", {{"assignment_id", row.assignment_id}}).status,
            400);
  json good = json::parse(
      Call("GET", "/admin/api/verify", "", "tok", "192.0.2.7", {{"assignment_id", row.assignment_id}, {"code", code}})
          .body);
  EXPECT_EQ(good["valid"], true);
  EXPECT_EQ(good["submitted"], false);
  EXPECT_EQ(good["worker_id"], row.worker_id);
  EXPECT_TRUE(good.contains("work"));
  json wrong = json::parse(Call("GET", "/admin/api/verify", "", "tok", "192.0.2.7",
                                {{"assignment_id", row.assignment_id}, {"code", "GDA-00000000000000000000"}})
                               .body);
  EXPECT_EQ(wrong["valid"], false);
  json unknown = json::parse(
      Call("GET", "/admin/api/verify", "", "tok", "192.0.2.7", {{"assignment_id", "NOSUCHASSIGNMENT"}, {"code", code}})
          .body);
  EXPECT_EQ(unknown["valid"], false);
  EXPECT_EQ(unknown["reason"], "unknown assignment");
}

TEST_F(AdminApiTest, AStoreFailureIsA500WithoutItsText) {
  Make("tok");
  store_->FailNext(1);
  http::HttpResponse res = Call("GET", "/admin/api/phases");
  EXPECT_EQ(res.status, 500);
  EXPECT_EQ(res.body.find("sqlite"), std::string::npos);
  EXPECT_EQ(Call("GET", "/admin/api/phases").status, 200);  // the next call is served
}

}  // namespace
}  // namespace gda::hit
