// The cost of one dialog turn through HitService, without the network: a
// fake WebSocket connection, the real Initial agent, the real StoreWriter on a
// SQLite file in a temporary folder. BM_TurnAt/N times the N-th worker turn of
// a dialog (the turns before it run untimed), so turn 25 can be set beside
// turn 2; the worker answers as one who is never satisfied (the command in
// words it knows, "no" to every confirmation, "none" to lists), so the dialog
// runs on and every timed turn is of the same few kinds.
// BM_WillingDialog runs whole dialogs of a worker as scripts/loadtest's
// simulated one is: the command in words the agent knows, "yes" to its
// confirmations, the first entry of a list, "none" to concept questions (each
// such answer labels the eight nearby objects and re-grounds the dialog), and
// times every turn of the dialog: the loadtest's mix, without the network.
// Counter: process CPU per turn (every thread: pool, store writer); database
// bytes per turn come from scripts/loadtest, which measures the file after a
// clean shutdown.
// usage: gda_bench_hit_turn [--benchmark_filter=...] [--benchmark_min_time=...]
#include <benchmark/benchmark.h>

#include <condition_variable>
#include <ctime>
#include <filesystem>
#include <mutex>
#include <unistd.h>

#include "server/hit/agent_registry.h"
#include "server/hit/hit_service.h"
#include "server/store/migrations.h"
#include "server/store/phase_tables.h"
#include "server/store/store_writer.h"

using namespace gda;
using nlohmann::json;

namespace {

// Keeps the last message of each type; Wait blocks until a given type arrives.
class BenchConnection : public http::WebSocketConnection {
 public:
  explicit BenchConnection(uint64_t id) : id_(id) {}
  uint64_t id() const override { return id_; }
  void Send(std::string text) override {
    std::lock_guard<std::mutex> lock(mu_);
    last_ = std::move(text);
    ++sent_;
    cv_.notify_all();
  }
  void Close(std::string) override {}
  const http::HttpRequest& request() const override { return request_; }
  const std::string& remote() const override { return remote_; }
  // The message sent after the `seen`-th one.
  json WaitAfter(uint64_t seen) {
    std::unique_lock<std::mutex> lock(mu_);
    cv_.wait(lock, [&] { return sent_ > seen; });
    return json::parse(last_);
  }
  uint64_t sent() {
    std::lock_guard<std::mutex> lock(mu_);
    return sent_;
  }

 private:
  uint64_t id_;
  http::HttpRequest request_;
  std::string remote_ = "192.0.2.1:4000";
  std::mutex mu_;
  std::condition_variable cv_;
  std::string last_;
  uint64_t sent_ = 0;
};

double ProcessCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// The HIT service over a fresh database with one open phase and the Initial agent.
struct Service {
  Service() {
    auto loaded = world::World::Load(world::WorldPaths::Default());
    if (!loaded.ok()) throw std::runtime_error(loaded.status().message());
    world = std::make_shared<const world::World>(std::move(*loaded));
    dir = std::filesystem::temp_directory_path() / ("gda-bench-hit-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    path = (dir / "gda.sqlite3").string();
    auto db = store::Database::Open(path);
    auto migrations = store::ReadMigrations(store::DefaultMigrationsDir());
    if (!db.ok() || !migrations.ok() || !store::ApplyMigrations(**db, *migrations).ok())
      throw std::runtime_error("cannot set up the database in " + dir.string());
    store::PhaseRow phase;
    phase.name = "bench";
    phase.nearby = {10, 3, 27, 7, 18, 2, 20, 17};
    phase.conditions.push_back({"initial", "seed"});
    phase.max_turns = 30;
    if (!store::InsertPhase(**db, phase).ok() || !store::SetPhaseStatus(**db, "bench", "open").ok())
      throw std::runtime_error("cannot create the phase");
    writer = std::make_unique<store::StoreWriter>(std::move(*db));
    registry = std::make_unique<hit::AgentRegistry>(world, dir.string(), true);
    if (!registry->Preload("seed").ok()) throw std::runtime_error("cannot build the Initial agent");
    hit::HitOptions options;
    options.secret = "bench-secret-0123456789";
    service = std::make_unique<hit::HitService>(*world, *writer, metrics,
                                                [this](const std::string& id) { return registry->Get(id); }, options);
  }
  ~Service() {
    service->Shutdown();
    service.reset();
    writer.reset();
    std::filesystem::remove_all(dir);
  }
  // A new assignment on a new connection, at its first task; returns the opening output.
  json StartHit(std::shared_ptr<BenchConnection>* conn) {
    *conn = std::make_shared<BenchConnection>(++next_id);
    service->OnOpen(*conn);
    char id[32];
    std::snprintf(id, sizeof id, "BENCHA%010llu", static_cast<unsigned long long>(next_id));
    uint64_t seen = (*conn)->sent();
    service->OnMessage(*conn, json({{"type", "hello"}, {"mode", "mturk"}, {"assignment_id", id},
                                    {"hit_id", "BENCHHIT000001"}, {"worker_id", std::string(id) + "W"},
                                    {"turk_submit_to", "https://www.mturk.com"}}).dump());
    (*conn)->WaitAfter(seen);
    seen = (*conn)->sent();
    service->OnMessage(*conn, R"({"type":"begin"})");
    json state = (*conn)->WaitAfter(seen);
    return state["transcript"].back()["output"];
  }
  // The never-satisfied worker's reply to `output`.
  static json Reply(const json& output, int turn) {
    // Words the Initial agent knows: a new word would time the word-vector search instead.
    static const char* kCommands[] = {"go to the kitchen", "go to alice 's office", "walk to the lab"};
    const std::string expects = output.value("expects", "text");
    if (expects == "yes_no") return {{"kind", "no"}};
    if (expects == "object" || expects == "choice") return {{"kind", "none"}};
    return {{"kind", "text"}, {"text", kCommands[turn % 3]}};
  }
  // The willing worker's reply to `output` (nothing once the dialog is done).
  static json WillingReply(const json& output) {
    const std::string expects = output.value("expects", "text");
    const std::string kind = output["question"].value("kind", "");
    if (expects == "yes_no") return {{"kind", kind.rfind("confirm", 0) == 0 ? "yes" : "no"}};
    if (expects == "object") return {{"kind", "none"}};
    if (expects == "choice") {
      const json& options = output["options"];
      if (options.is_array() && !options.empty() && options[0].is_string())
        return {{"kind", "choice"}, {"choice", options[0]}};
      return {{"kind", "none"}};
    }
    return {{"kind", "text"}, {"text", "go to the kitchen"}};
  }
  json Say(const std::shared_ptr<BenchConnection>& conn, int turn, const json& input) {
    const uint64_t seen = conn->sent();
    service->OnMessage(conn, json({{"type", "say"}, {"turn", turn}, {"input", input}}).dump());
    json m = conn->WaitAfter(seen);
    if (m.value("type", "") != "agent") throw std::runtime_error("turn " + std::to_string(turn) + ": " + m.dump());
    if (std::getenv("GDA_BENCH_VERBOSE"))
      std::fprintf(stderr, "turn %d %s -> %s\n", turn, input.dump().c_str(), m["output"]["question"].dump().c_str());
    return m["output"];
  }

  std::shared_ptr<const world::World> world;
  std::filesystem::path dir;
  std::string path;
  std::unique_ptr<store::StoreWriter> writer;
  std::unique_ptr<hit::AgentRegistry> registry;
  http::Metrics metrics;
  std::unique_ptr<hit::HitService> service;
  uint64_t next_id = 0;
};

Service& TheService() {
  static Service service;
  return service;
}

void BM_TurnAt(benchmark::State& state) {
  Service& s = TheService();
  const int at = static_cast<int>(state.range(0));
  double cpu = 0;
  int64_t turns = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::shared_ptr<BenchConnection> conn;
    json out = s.StartHit(&conn);
    for (int t = 1; t < at && !out.value("done", false); ++t) out = s.Say(conn, t, Service::Reply(out, t));
    if (out.value("done", false)) {
      state.SkipWithError("the dialog ended before the timed turn");
      break;
    }
    const json input = Service::Reply(out, at);
    const double c0 = ProcessCpuSeconds();
    state.ResumeTiming();
    s.Say(conn, at, input);
    state.PauseTiming();
    cpu += ProcessCpuSeconds() - c0;
    ++turns;
    s.service->OnClose(conn, "bench");
    state.ResumeTiming();
  }
  state.counters["cpu_ms_per_turn"] = turns ? cpu * 1000 / static_cast<double>(turns) : 0;
}
BENCHMARK(BM_TurnAt)->Arg(2)->Arg(10)->Arg(25)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(60);

void BM_WillingDialog(benchmark::State& state) {
  Service& s = TheService();
  double cpu = 0;
  int64_t turns = 0, concept_answers = 0;
  for (auto _ : state) {
    state.PauseTiming();
    std::shared_ptr<BenchConnection> conn;
    json out = s.StartHit(&conn);
    state.ResumeTiming();
    const double c0 = ProcessCpuSeconds();
    for (int t = 1; t < 30 && !out.value("done", false); ++t, ++turns) {
      if (out["question"].value("kind", "") == "concept_show") ++concept_answers;
      out = s.Say(conn, t, Service::WillingReply(out));
    }
    cpu += ProcessCpuSeconds() - c0;
    state.PauseTiming();
    s.service->OnClose(conn, "bench");
    state.ResumeTiming();
  }
  state.counters["cpu_ms_per_turn"] = turns ? cpu * 1000 / static_cast<double>(turns) : 0;
  state.counters["turns_per_dialog"] = static_cast<double>(turns) / static_cast<double>(state.iterations());
  state.counters["concept_answers"] = static_cast<double>(concept_answers) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_WillingDialog)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(100);

}  // namespace

BENCHMARK_MAIN();
