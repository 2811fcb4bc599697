// HitService in C++, without a network: a fake WebSocketConnection records
// what the service sends, the store is a real SQLite file behind StoreWriter,
// the agent is the scripted FakeAgent. A whole HIT earns a verifiable code; a
// HIT whose tasks were exited with too few on-task turns earns none; errors
// come from the table (fatal ones close); the unknown-type error lists the
// handler table.
#include "server/hit/hit_service.h"

#include <gtest/gtest.h>

#include <chrono>
#include <condition_variable>
#include <filesystem>

#include "server/hit/completion_code.h"
#include "server/store/migrations.h"
#include "server/store/phase_tables.h"
#include "tests/server/fake_agent.h"

namespace gda::hit {
namespace {

using nlohmann::json;

class FakeConnection : public http::WebSocketConnection {
 public:
  explicit FakeConnection(uint64_t id) : id_(id) { request_.headers["x-gda-remote"] = "192.0.2.1"; }
  uint64_t id() const override { return id_; }
  void Send(std::string text) override {
    std::lock_guard<std::mutex> lock(mu_);
    inbox_.push_back(json::parse(text));
    cv_.notify_all();
  }
  void Close(std::string reason) override {
    std::lock_guard<std::mutex> lock(mu_);
    closed_ = reason;
    cv_.notify_all();
  }
  const http::HttpRequest& request() const override { return request_; }
  const std::string& remote() const override { return remote_; }

  // The next message of `type` (dropping others before it); null after 5 s.
  json Next(const std::string& type) {
    std::unique_lock<std::mutex> lock(mu_);
    json found;
    cv_.wait_for(lock, std::chrono::seconds(5), [&] {
      while (!inbox_.empty()) {
        json m = inbox_.front();
        inbox_.erase(inbox_.begin());
        if (m["type"] == type) {
          found = m;
          return true;
        }
      }
      return false;
    });
    return found;
  }
  std::string closed() {
    std::lock_guard<std::mutex> lock(mu_);
    return closed_;
  }

 private:
  uint64_t id_;
  http::HttpRequest request_;
  std::string remote_ = "192.0.2.1:4000";
  std::mutex mu_;
  std::condition_variable cv_;
  std::vector<json> inbox_;
  std::string closed_;
};

class HitServiceTest : public ::testing::Test {
 protected:
  void Start(int max_turns = 30, int min_on_task_turns = 5) {
    auto world = world::World::Load(world::WorldPaths::Default());
    ASSERT_TRUE(world.ok()) << world.status().message();
    world_ = std::make_unique<world::World>(std::move(*world));
    const std::string path = ::testing::TempDir() + "/hit_service_" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".sqlite3";
    std::filesystem::remove(path);
    auto db = store::Database::Open(path);
    ASSERT_TRUE(db.ok());
    auto migrations = store::ReadMigrations(store::DefaultMigrationsDir());
    ASSERT_TRUE(migrations.ok());
    ASSERT_TRUE(store::ApplyMigrations(**db, *migrations).ok());
    store::PhaseRow phase;
    phase.name = "p";
    phase.nearby = {10, 3, 27, 7};
    phase.conditions = {{"c", "fake"}};
    phase.max_turns = max_turns;
    ASSERT_TRUE(store::InsertPhase(**db, phase).ok());
    ASSERT_TRUE(store::SetPhaseStatus(**db, "p", "open").ok());
    store_ = std::make_unique<store::StoreWriter>(std::move(*db));
    HitOptions options;
    options.secret = "test-secret-0123456789";
    options.work_rule.min_on_task_turns = min_on_task_turns;
    service_ = std::make_shared<HitService>(*world_, *store_, metrics_, [this](const std::string&) { return &agent_; },
                                            options);
  }
  void TearDown() override {
    if (service_) service_->Shutdown();
    service_.reset();
    store_.reset();
  }
  std::shared_ptr<FakeConnection> Open() {
    auto c = std::make_shared<FakeConnection>(next_id_++);
    service_->OnOpen(c);
    return c;
  }
  json Hello(const std::shared_ptr<FakeConnection>& c, const std::string& assignment = "ASSIGNMENT000001") {
    service_->OnMessage(c, json({{"type", "hello"}, {"mode", "mturk"}, {"assignment_id", assignment},
                                 {"hit_id", "HIT0000000000001"}, {"worker_id", "WORKER0000000001"},
                                 {"turk_submit_to", "https://www.mturk.com"}})
                               .dump());
    return c->Next("state");
  }
  json Say(const std::shared_ptr<FakeConnection>& c, int turn, json input) {
    service_->OnMessage(c, json({{"type", "say"}, {"turn", turn}, {"input", input}}).dump());
    return c->Next("agent");
  }
  json Survey(const std::shared_ptr<FakeConnection>& c) {
    json answers = json::object();
    for (const char* item : store::kSurveyItems) answers[item] = 4;
    service_->OnMessage(c, json({{"type", "survey"}, {"answers", answers}}).dump());
    return c->Next("state");
  }

  std::unique_ptr<world::World> world_;
  std::unique_ptr<store::StoreWriter> store_;
  http::Metrics metrics_;
  testing::FakeAgent agent_;
  std::shared_ptr<HitService> service_;
  uint64_t next_id_ = 1;
};

TEST_F(HitServiceTest, WholeHitEarnsAVerifiableCode) {
  Start();
  auto c = Open();
  json state = Hello(c);
  ASSERT_EQ(state["stage"], "instructions");
  service_->OnMessage(c, R"({"type":"begin"})");
  state = c->Next("state");
  for (int t = 0; t < 3; ++t) {
    ASSERT_EQ(state["task_index"], t);
    EXPECT_EQ(Say(c, 1, {{"kind", "text"}, {"text", "go to 3512"}})["output"]["expects"], "yes_no");
    EXPECT_EQ(Say(c, 2, {{"kind", "yes"}})["output"]["done"], true);
    service_->OnMessage(c, R"({"type":"next"})");
    state = c->Next("state");
  }
  ASSERT_EQ(state["stage"], "survey");
  state = Survey(c);
  ASSERT_EQ(state["stage"], "submitted");
  const std::string code = state["completion_code"];
  EXPECT_TRUE(VerifyCompletionCode("test-secret-0123456789", "ASSIGNMENT000001", "WORKER0000000001",
                                   "HIT0000000000001", code));
  EXPECT_EQ(state["work"]["earns_code"], true);
  EXPECT_EQ(state["submit_url"], "https://www.mturk.com/mturk/externalSubmit");
}

TEST_F(HitServiceTest, ExitingEveryTaskWithoutWorkEarnsNoCode) {
  Start(/*max_turns=*/2, /*min_on_task_turns=*/5);
  auto c = Open();
  Hello(c);
  service_->OnMessage(c, R"({"type":"begin"})");
  json state = c->Next("state");
  for (int t = 0; t < 3; ++t) {
    Say(c, 1, {{"kind", "text"}, {"text", "asdf"}});
    Say(c, 2, {{"kind", "no"}});
    service_->OnMessage(c, R"({"type":"next"})");
    state = c->Next("state");
  }
  state = Survey(c);
  ASSERT_EQ(state["stage"], "submitted");
  EXPECT_EQ(state["completion_code"], "");
  EXPECT_FALSE(state.contains("submit_url"));
  EXPECT_EQ(state["work"]["tasks"][0]["status"], "exited");
  EXPECT_EQ(state["work"]["tasks"][0]["on_task_turns"], 1);  // the "no" answered a yes/no question
}

TEST_F(HitServiceTest, ErrorsComeFromTheTable) {
  Start();
  auto c = Open();
  service_->OnMessage(c, R"({"type":"dance"})");
  json e = c->Next("error");
  EXPECT_EQ(e["code"], "unknown_type");
  EXPECT_NE(e["message"].get<std::string>().find("hello, begin, say, init_answer, next, survey, ping"),
            std::string::npos);
  EXPECT_EQ(e["text"], Spec(ClientErrorCode::kUnknownType).page_text);
  EXPECT_EQ(c->closed(), "");
  service_->OnMessage(c, R"({"type":"ping","x":1e400})");
  EXPECT_EQ(c->Next("error")["code"], "malformed_json");
  service_->OnMessage(c, R"({"type":"hello","mode":"mturk","assignment_id":"short","hit_id":"H","worker_id":"W"})");
  e = c->Next("error");
  EXPECT_EQ(e["code"], "bad_hello");
  EXPECT_EQ(e["fatal"], true);
  for (int i = 0; i < 50 && c->closed().empty(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(c->closed(), "bad_hello");
}

}  // namespace
}  // namespace gda::hit
