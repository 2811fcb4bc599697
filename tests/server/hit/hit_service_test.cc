// HitService in C++, without a network: a fake WebSocketConnection records
// what the service sends, the store is a real SQLite file behind StoreWriter
// (wrapped in FaultyStore to inject failures), the clock and the seed source
// are the test's, the agent is the scripted FakeAgent. A whole HIT earns a
// verifiable code; a HIT whose tasks were exited with too few on-task turns
// earns none; errors come from the table (fatal ones close); the seed picks
// the condition and the tasks; pilot HITs are limited on the service's clock;
// store failures reach the worker as the table's words; a session a crash
// left open is closed at restart and the HIT resumes where it was.
#include "server/hit/hit_service.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <thread>
#include <filesystem>

#include "server/hit/completion_code.h"
#include "server/hit/work_check.h"
#include "server/store/migrations.h"
#include "server/store/phase_tables.h"
#include "server/store/hit_tables.h"
#include "server/store/store_writer.h"
#include "tests/server/fake_agent.h"
#include "tests/server/hit/faulty_store.h"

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
  // `conditions` name the phase's agent conditions (all served by FakeAgent).
  void Start(int max_turns = 30, int min_on_task_turns = 5, std::vector<std::string> conditions = {"c"}) {
    auto world = world::World::Load(world::WorldPaths::Default());
    ASSERT_TRUE(world.ok()) << world.status().message();
    world_ = std::make_unique<world::World>(std::move(*world));
    const std::string path = ::testing::TempDir() + "/hit_service_" +
                             ::testing::UnitTest::GetInstance()->current_test_info()->name() + ".sqlite3";
    // The WAL and its index too: a run that crashed leaves them, and SQLite
    // would replay the old WAL into the fresh database.
    for (const char* suffix : {"", "-wal", "-shm"}) std::filesystem::remove(path + suffix);
    auto db = store::Database::Open(path);
    ASSERT_TRUE(db.ok());
    auto migrations = store::ReadMigrations(store::DefaultMigrationsDir());
    ASSERT_TRUE(migrations.ok());
    ASSERT_TRUE(store::ApplyMigrations(**db, *migrations).ok());
    store::PhaseRow phase;
    phase.name = "p";
    phase.nearby = {10, 3, 27, 7};
    for (const std::string& c : conditions) phase.conditions.push_back({c, "fake"});
    phase.max_turns = max_turns;
    ASSERT_TRUE(store::InsertPhase(**db, phase).ok());
    ASSERT_TRUE(store::SetPhaseStatus(**db, "p", "open").ok());
    writer_ = std::make_unique<store::StoreWriter>(std::move(*db));
    store_ = std::make_unique<testing::FaultyStore>(*writer_);
    options_.secret = "test-secret-0123456789";
    options_.work_rule.min_on_task_turns = min_on_task_turns;
    options_.clock = [this] { return std::chrono::steady_clock::time_point(std::chrono::seconds(now_s_.load())); };
    options_.seed_source = [this] { return next_seed_.fetch_add(1); };
    MakeService();
  }
  void MakeService() {
    service_ = std::make_shared<HitService>(*world_, *store_, metrics_, [this](const std::string&) { return &agent_; },
                                            options_);
  }
  // What a SIGKILL leaves: the service gone without closing its connections.
  void Crash() {
    service_->Shutdown();
    service_.reset();
  }
  // One row of `sql` (a single-column SELECT) from the store, "" when none.
  std::string Query(const std::string& sql) {
    std::string out;
    Status s = writer_->Run([&](store::Database& db) -> Status {
      auto st = db.Prepare(sql);
      if (!st.ok()) return st.status();
      if (st->Step()) out = st->ColumnText(0);
      return st->status();
    });
    EXPECT_TRUE(s.ok()) << s.message();
    return out;
  }
  void TearDown() override {
    if (service_) service_->Shutdown();
    service_.reset();
    store_.reset();
    writer_.reset();
  }
  std::shared_ptr<FakeConnection> Open() {
    auto c = std::make_shared<FakeConnection>(next_id_++);
    service_->OnOpen(c);
    return c;
  }
  json Hello(const std::shared_ptr<FakeConnection>& c, const std::string& assignment = "ASSIGNMENT000001",
             const std::string& worker = "WORKER0000000001") {
    service_->OnMessage(c, json({{"type", "hello"}, {"mode", "mturk"}, {"assignment_id", assignment},
                                 {"hit_id", "HIT0000000000001"}, {"worker_id", worker},
                                 {"turk_submit_to", "https://www.mturk.com"}})
                               .dump());
    return c->Next("state");
  }
  // Sends a pilot hello on a new connection and returns the connection.
  std::shared_ptr<FakeConnection> PilotHello(const std::string& assignment) {
    auto c = Open();
    service_->OnMessage(c, json({{"type", "hello"}, {"mode", "pilot"}, {"assignment_id", assignment}}).dump());
    return c;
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
  std::unique_ptr<store::StoreWriter> writer_;
  std::unique_ptr<testing::FaultyStore> store_;
  HitOptions options_;
  std::atomic<int64_t> now_s_{1000};    // the service's clock, in seconds
  std::atomic<uint64_t> next_seed_{0};  // each new assignment takes the next seed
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

// The robot bridge's report of what it did for a dialog's task.
TEST_F(HitServiceTest, ARobotsActionResultIsStoredOnceTheDialogIsDone) {
  Start();
  auto c = Open();
  Hello(c);
  service_->OnMessage(c, R"({"type":"begin"})");
  c->Next("state");
  const json report = {{"type", "action_result"}, {"outcome", "failed"},
                       {"steps", {{{"kind", "navigate"}, {"room", "3512"}, {"result", "failed"}, {"detail", "blocked"}}}}};
  service_->OnMessage(c, report.dump());
  EXPECT_EQ(c->Next("error")["code"], "out_of_order") << "no action before the dialog has ended with one";
  Say(c, 1, {{"kind", "text"}, {"text", "go to 3512"}});
  ASSERT_EQ(Say(c, 2, {{"kind", "yes"}})["output"]["done"], true);
  service_->OnMessage(c, R"({"type":"action_result","outcome":"teleported"})");
  EXPECT_EQ(c->Next("error")["code"], "bad_message");
  service_->OnMessage(c, report.dump());
  EXPECT_EQ(c->Next("action_recorded")["task_index"], 0);
  std::string stored;
  ASSERT_TRUE(store_->Run([&](store::Database& db) {
    auto st = db.Prepare("SELECT d.position, r.outcome, json_extract(r.steps, '$[0].detail') FROM action_results r "
                         "JOIN dialogs d ON d.id = r.dialog");
    if (!st.ok()) return st.status();
    while (st->Step()) stored += st->ColumnText(0) + " " + st->ColumnText(1) + " " + st->ColumnText(2) + ";";
    return st->status();
  }).ok());
  EXPECT_EQ(stored, "0 failed blocked;");
  // A page that sends reports forever is refused after 16 per dialog, and nothing more is kept.
  for (int i = 1; i < 16; ++i) {
    service_->OnMessage(c, report.dump());
    ASSERT_EQ(c->Next("action_recorded")["task_index"], 0) << i;
  }
  service_->OnMessage(c, report.dump());
  EXPECT_EQ(c->Next("error")["code"], "rate_limited");
  int64_t rows = 0;
  ASSERT_TRUE(store_->Run([&](store::Database& db) {
    auto st = db.Prepare("SELECT COUNT(*) FROM action_results");
    if (!st.ok()) return st.status();
    if (st->Step()) rows = st->ColumnInt(0);
    return st->status();
  }).ok());
  EXPECT_EQ(rows, 16);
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

TEST_F(HitServiceTest, TheSeedPicksTheConditionAndTheTasks) {
  Start(30, 5, {"a", "b"});
  next_seed_ = 6;  // 6 % 2: condition a; 7: condition b
  auto c1 = Open();
  json first = Hello(c1, "ASSIGNMENT000001", "WORKER0000000001");
  auto c2 = Open();
  json second = Hello(c2, "ASSIGNMENT000002", "WORKER0000000002");
  ASSERT_FALSE(first.is_null());
  ASSERT_FALSE(second.is_null());
  EXPECT_EQ(Query("SELECT condition FROM assignments WHERE assignment_id = 'ASSIGNMENT000001'"), "a");
  EXPECT_EQ(Query("SELECT condition FROM assignments WHERE assignment_id = 'ASSIGNMENT000002'"), "b");
  EXPECT_EQ(Query("SELECT seed FROM assignments WHERE assignment_id = 'ASSIGNMENT000001'"), "3");  // seed >> 1
  // The same seed draws the same tasks.
  next_seed_ = 6;
  auto c3 = Open();
  json third = Hello(c3, "ASSIGNMENT000003", "WORKER0000000003");
  ASSERT_FALSE(third.is_null());
  EXPECT_EQ(third["tasks"], first["tasks"]);
}

TEST_F(HitServiceTest, PilotHitsAreLimitedPerAddressOnTheServiceClock) {
  options_.allow_pilot = true;  // 20 new pilot assignments per address per hour, burst 5
  Start();
  for (int i = 0; i < 5; ++i) ASSERT_FALSE(PilotHello("pilot" + std::to_string(i))->Next("state").is_null()) << i;
  EXPECT_EQ(PilotHello("pilot5")->Next("error")["code"], "pilot_rate_limited");
  EXPECT_EQ(Query("SELECT COUNT(*) FROM assignments"), "5");
  now_s_ += 181;  // 20 an hour: one more after 3 minutes
  EXPECT_FALSE(PilotHello("pilot6")->Next("state").is_null());
  EXPECT_EQ(PilotHello("pilot7")->Next("error")["code"], "pilot_rate_limited");
}

TEST_F(HitServiceTest, AStoreFailureAtHelloIsFatalAndNamesNoSqlite) {
  Start();
  auto c = Open();
  store_->FailNext(1);
  service_->OnMessage(c, json({{"type", "hello"}, {"mode", "mturk"}, {"assignment_id", "ASSIGNMENT000001"},
                               {"hit_id", "HIT0000000000001"}, {"worker_id", "WORKER0000000001"},
                               {"turk_submit_to", "https://www.mturk.com"}})
                             .dump());
  json e = c->Next("error");
  EXPECT_EQ(e["code"], "hello_failed");
  EXPECT_EQ(e["fatal"], true);
  EXPECT_EQ(e.dump().find("sqlite"), std::string::npos);
  for (int i = 0; i < 50 && c->closed().empty(); ++i) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(c->closed(), "hello_failed");
  // The store works again: the worker's reload gets the HIT.
  EXPECT_EQ(Hello(Open())["stage"], "instructions");
}

TEST_F(HitServiceTest, ATurnTheStoreCouldNotKeepIsSentAgain) {
  Start();
  auto c = Open();
  Hello(c);
  service_->OnMessage(c, R"({"type":"begin"})");
  ASSERT_EQ(c->Next("state")["stage"], "tasks");
  store_->FailNext(1);
  service_->OnMessage(c, json({{"type", "say"}, {"turn", 1}, {"input", {{"kind", "text"}, {"text", "go to 3512"}}}}).dump());
  json e = c->Next("error");
  EXPECT_EQ(e["code"], "store_failed");
  EXPECT_EQ(e["fatal"], false);
  EXPECT_EQ(e.dump().find("sqlite"), std::string::npos);
  EXPECT_EQ(Query("SELECT COUNT(*) FROM turns"), "1");  // the opening only
  // The same turn again is answered and stored once.
  EXPECT_EQ(Say(c, 1, {{"kind", "text"}, {"text", "go to 3512"}})["turn"], 1);
  EXPECT_EQ(Query("SELECT COUNT(*) FROM turns"), "2");
}

TEST_F(HitServiceTest, ASessionACrashLeftOpenIsClosedAtRestartAndTheHitResumes) {
  Start();
  auto c = Open();
  Hello(c);
  service_->OnMessage(c, R"({"type":"begin"})");
  c->Next("state");
  ASSERT_EQ(Say(c, 1, {{"kind", "text"}, {"text", "go to 3512"}})["turn"], 1);
  Crash();
  EXPECT_EQ(Query("SELECT COUNT(*) FROM sessions WHERE ended_at IS NULL"), "1");
  // What HitApp::Start does before it serves anyone.
  int64_t closed = 0;
  ASSERT_TRUE(writer_->Run([&](store::Database& db) -> Status {
                 auto n = store::CloseSessionsLeftOpen(db);
                 if (!n.ok()) return n.status();
                 closed = *n;
                 return Status::Ok();
               }).ok());
  EXPECT_EQ(closed, 1);
  EXPECT_EQ(Query("SELECT end_reason FROM sessions WHERE id = 1"), "server restart");
  MakeService();
  auto back = Open();
  json state = Hello(back);
  ASSERT_EQ(state["stage"], "tasks");
  EXPECT_EQ(state["task_index"], 0);
  ASSERT_EQ(state["transcript"].size(), 2u);  // the opening and turn 1, from the store
  EXPECT_EQ(Say(back, 2, {{"kind", "yes"}})["output"]["done"], true);
  EXPECT_EQ(Query("SELECT COUNT(*) FROM sessions"), "2");
  // A connection that closes ends its own session with its reason.
  service_->OnClose(back, "going away");
  for (int i = 0; i < 100 && Query("SELECT COUNT(*) FROM sessions WHERE ended_at IS NULL") != "0"; ++i)
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  EXPECT_EQ(Query("SELECT end_reason FROM sessions WHERE id = 2"), "going away");
}

// The state message is written as text: a worker's odd input (quotes, a
// backslash, a control character, bytes that are not UTF-8) still gives the
// page valid JSON on a reload, with the text as the reply carried it.
TEST_F(HitServiceTest, AnOddInputComesBackInTheStateMessageAsValidJson) {
  Start();
  auto c = Open();
  Hello(c);
  service_->OnMessage(c, R"({"type":"begin"})");
  c->Next("state");
  const std::string odd = "go to \"3512\" \\ now\x01 \xff\xfe";
  // The message itself as a client would send it: the odd bytes inside a JSON string.
  service_->OnMessage(c, json({{"type", "say"}, {"turn", 1}, {"input", {{"kind", "text"}, {"text", odd}}}})
                             .dump(-1, ' ', false, json::error_handler_t::replace));
  json reply = c->Next("agent");
  ASSERT_EQ(reply["turn"], 1);
  auto tab = Open();
  json state = Hello(tab);  // Next() parses the message: invalid JSON would fail here
  ASSERT_EQ(state["transcript"].size(), 2u);
  const std::string back = state["transcript"][1]["input"]["text"];
  EXPECT_EQ(back.substr(0, 20), "go to \"3512\" \\ now\x01 ");
  EXPECT_EQ(state["tasks"].size(), 3u);
  EXPECT_EQ(state["tasks"][0]["pictures"][0]["kind"], "map");
  EXPECT_EQ(state["survey_items"].size(), store::kSurveyItems.size());
}

// The survey's work check reads the tallies kept as turns committed, or reads
// the turns back where a dialog was left in an earlier run: either way the
// report is the one the stored turns give.
TEST_F(HitServiceTest, TheSurveysWorkReportIsTheOneTheStoredTurnsGive) {
  Start(/*max_turns=*/3, /*min_on_task_turns=*/2);
  for (bool crash : {false, true}) {
    const std::string assignment = crash ? "ASSIGNMENT000003" : "ASSIGNMENT000002";
    const std::string worker = crash ? "WORKER0000000003" : "WORKER0000000002";
    auto c = Open();
    Hello(c, assignment, worker);
    service_->OnMessage(c, R"({"type":"begin"})");
    c->Next("state");
    Say(c, 1, {{"kind", "text"}, {"text", "go to 3512"}});
    ASSERT_EQ(Say(c, 2, {{"kind", "yes"}})["output"]["done"], true);
    service_->OnMessage(c, R"({"type":"next"})");
    c->Next("state");
    Say(c, 1, {{"kind", "text"}, {"text", "asdf"}});
    if (crash) {
      Crash();
      MakeService();
      c = Open();
      ASSERT_EQ(Hello(c, assignment, worker)["task_index"], 1);
    }
    Say(c, 2, {{"kind", "no"}});
    Say(c, 3, {{"kind", "text"}, {"text", "asdf"}});
    service_->OnMessage(c, R"({"type":"next"})");
    c->Next("state");
    Say(c, 1, {{"kind", "text"}, {"text", "go to 3512"}});
    service_->OnMessage(c, R"({"type":"next"})");
    EXPECT_EQ(c->Next("error")["code"], "out_of_order");
    Say(c, 2, {{"kind", "no"}});
    Say(c, 3, {{"kind", "text"}, {"text", "go to 3512"}});
    ASSERT_EQ(Say(c, 4, {{"kind", "yes"}})["output"]["done"], true);
    service_->OnMessage(c, R"({"type":"next"})");
    ASSERT_EQ(c->Next("state")["stage"], "survey");
    const json work = Survey(c)["work"];
    json expected;
    ASSERT_TRUE(writer_->Run([&](store::Database& db) -> Status {
                   auto row = store::FindAssignment(db, assignment);
                   if (!row.ok()) return row.status();
                   auto dialogs = store::LoadDialogs(db, (*row)->id);
                   if (!dialogs.ok()) return dialogs.status();
                   auto turns = LoadAllTurns(db, *dialogs);
                   if (!turns.ok()) return turns.status();
                   expected = CheckWork(options_.work_rule, *dialogs, *turns).ToJson(options_.work_rule);
                   return Status::Ok();
                 }).ok());
    EXPECT_EQ(work, expected) << (crash ? "resumed" : "in one run");
    EXPECT_EQ(work["tasks"][1]["worker_turns"], 3);
  }
}

// next commits the move and the next task's opening in one transaction: when
// the store refuses it, the HIT stays where it was and next can come again.
TEST_F(HitServiceTest, ANextTheStoreCouldNotKeepLeavesTheHitWhereItWas) {
  Start();
  auto c = Open();
  Hello(c);
  service_->OnMessage(c, R"({"type":"begin"})");
  c->Next("state");
  Say(c, 1, {{"kind", "text"}, {"text", "go to 3512"}});
  ASSERT_EQ(Say(c, 2, {{"kind", "yes"}})["output"]["done"], true);
  store_->FailNext(1);
  service_->OnMessage(c, R"({"type":"next"})");
  EXPECT_EQ(c->Next("error")["code"], "store_failed");
  EXPECT_EQ(Query("SELECT task_index FROM assignments"), "0");
  EXPECT_EQ(Query("SELECT COUNT(*) FROM turns"), "3");  // the first dialog's, no opening of the second
  service_->OnMessage(c, R"({"type":"next"})");
  json state = c->Next("state");
  EXPECT_EQ(state["task_index"], 1);
  EXPECT_EQ(state["transcript"].size(), 1u);
  EXPECT_EQ(Query("SELECT task_index FROM assignments"), "1");
  EXPECT_EQ(Query("SELECT status FROM dialogs WHERE position = 0"), "done");
  EXPECT_EQ(Query("SELECT turns FROM dialogs WHERE position = 1"), "1");
  EXPECT_EQ(Say(c, 1, {{"kind", "text"}, {"text", "go to 3512"}})["turn"], 1);
}

}  // namespace
}  // namespace gda::hit
