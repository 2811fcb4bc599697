// `gda serve`: the HIT service. Loads the world, opens the SQLite store under
// --data-dir (applying migrations), and serves HTTP until SIGINT or SIGTERM.
#include <spdlog/spdlog.h>

#include <malloc.h>

#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "agent/util/strings.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"
#include "server/cli/world_flags.h"
#include "agent/dialog/dialog.h"
#include "server/hit/agent_registry.h"
#include "server/hit/hit_app.h"
#include "server/store/migrations.h"
#include "server/store/phase_tables.h"

namespace gda::cli {

class ServeCommand : public Command {
 public:
  std::string Name() const override { return "serve"; }
  std::string Synopsis() const override {
    return "gda serve [--port N] [--host ADDR] [--data-dir DIR] [--pilot] [--admin-token T]";
  }
  std::string Summary() const override { return "run the HIT service (HTTP and WebSocket) on the built-in world"; }
  void DefineFlags(FlagSet& flags) override {
    flags.Add("host", &options_.http.host, "address to listen on (loopback by default; put a TLS proxy in front)");
    flags.Add("port", &options_.http.port, "TCP port; 0 picks a free one and prints it");
    flags.Add("threads", &options_.http.threads, "I/O threads");
    flags.Add("agent-threads", &options_.hit.pool_threads, "threads that run agent turns, off the I/O threads");
    flags.Add("data-dir", &options_.data_dir, "where gda.sqlite3, the completion-code secret and snapshots live");
    flags.Add("web-dir", &options_.web_dir, "the HIT page (HTML, CSS, JavaScript)");
    flags.Add("hit-text", &hit_text_, "the HIT's instructions, survey and input limits (hits/README.md); "
              "empty: <hits-dir>/hit_text.json");
    flags.Add("migrations-dir", &options_.migrations_dir, "schema migrations NNNN_name.sql (env GDA_MIGRATIONS_DIR)");
    flags.Add("admin-token", &options_.admin_token, "bearer token of the admin API /admin/api/ (env GDA_ADMIN_TOKEN); empty: off");
    flags.Add("snapshots-dir", &snapshots_dir_, "agent snapshots, one folder per id (default DATA_DIR/snapshots)");
    flags.Add("word-vectors", &word_vectors_, "let unknown words borrow the entries of similar words");
    flags.Add("parse-cache-mb", &parse_cache_mb_,
              "MiB per agent for the parses of utterances read before (workers repeat answers: 77 % of the studies' "
              "texts had been typed before); 0: parse every utterance");
    flags.Add("pilot", &pilot_,
              "allow the standalone pilot mode (no MTurk parameters; shows a completion code); off by default: "
              "pilot rows are kept apart, out of phase progress and gda export unless --include-pilot");
    flags.Add("min-on-task-turns", &options_.hit.work_rule.min_on_task_turns,
              "a completion code needs every task's dialog to reach an action, or this many on-task worker turns "
              "(answers of the kind asked, or text the agent understood)");
    flags.Add("pilot-per-hour", &options_.hit.pilot_per_hour, "new pilot assignments per peer address per hour (burst 5)");
    flags.Add("ws-idle-timeout", &options_.websocket.idle_timeout_s, "seconds without traffic before a WebSocket closes (pings at half)");
    flags.Add("ws-rate", &options_.websocket.messages_per_second, "messages per second per connection (burst: 3 s worth)");
    flags.Add("max-connections", &max_connections_,
              "open connections (HTTP and WebSocket) in all; more get 503; 0: the descriptor limit less 64");
    flags.Add("max-connections-per-address", &max_connections_per_address_,
              "open connections from one peer address; more get 429; 0: no cap (behind a proxy all share its address)");
    flags.Add("ws-pending-mb", &ws_pending_mb_,
              "MiB that all WebSocket messages and request bodies still arriving may hold together; over it a "
              "WebSocket is closed (1013), a request gets 503");
    flags.Add("metrics-address", &options_.metrics_address,
              "HOST:PORT of a second listener serving only /metrics without a token (keep it private); "
              "empty: /metrics on the main port, behind --admin-token");
    flags.Add("ws-origins", &ws_origins_,
              "comma-separated Origins a browser's WebSocket may come from besides this server's own host; "
              "* for any (no Origin, e.g. the robot bridge, is always allowed)");
    flags.Add("header-timeout", &options_.http.header_timeout_s, "seconds for a request's headers to arrive, else 408");
    flags.Add("body-timeout", &options_.http.body_timeout_s, "seconds for a request's body to arrive after its headers, else 408");
    world_.Define(flags);
  }

  int Run() override {
    // Buffers of 128 KiB and more (WebSocket messages, request bodies) are
    // mmapped and go back to the system when freed; glibc would otherwise raise
    // this threshold after the first free and keep a burst's memory for good.
    mallopt(M_MMAP_THRESHOLD, 128 * 1024);
    // Before the slow loads: a broken HIT text is refused at once (HitApp loads it again).
    options_.hit_text_path = hit_text_.empty() ? world_.paths.hits_dir + "/hit_text.json" : hit_text_;
    if (auto text = hit::LoadHitText(options_.hit_text_path); !text.ok()) return Fail(text.status());
    auto world = world_.Load();
    if (!world.ok()) return 1;
    if (options_.admin_token.empty())
      if (const char* t = std::getenv("GDA_ADMIN_TOKEN")) options_.admin_token = t;
    options_.hit.allow_pilot = pilot_;
    // What --help promises: a burst of 3 s worth (never under the default 30).
    options_.websocket.burst = std::max(options_.websocket.burst, options_.websocket.messages_per_second * 3);
    if (max_connections_ < 0 || max_connections_per_address_ < 0 || ws_pending_mb_ < 1)
      return Fail(Status::InvalidArgument("--max-connections and --max-connections-per-address must be >= 0, --ws-pending-mb >= 1"));
    options_.websocket.allowed_origins.clear();
    for (const std::string& o : Split(ws_origins_, ','))
      if (!o.empty()) options_.websocket.allowed_origins.push_back(o);
    options_.http.max_connections = static_cast<size_t>(max_connections_);
    options_.http.max_connections_per_address = static_cast<size_t>(max_connections_per_address_);
    options_.http.max_pending_message_bytes = static_cast<size_t>(ws_pending_mb_) << 20;

    if (!(parse_cache_mb_ >= 0 && parse_cache_mb_ <= 65536))
      return Fail(Status::InvalidArgument("--parse-cache-mb must be 0 to 65536"));
    auto open_conditions = EnsureAPhase();
    if (!open_conditions.ok()) return Fail(open_conditions.status());

    // The agents that phases name: "seed" (the Initial agent, built now so the
    // first worker does not wait) and snapshots under --snapshots-dir.
    auto shared_world = std::make_shared<const gda::world::World>(std::move(*world));
    hit::AgentRegistry registry(shared_world,
                                snapshots_dir_.empty() ? options_.data_dir + "/snapshots" : snapshots_dir_, word_vectors_,
                                static_cast<size_t>(parse_cache_mb_ * 1048576.0));
    if (Status s = registry.Preload("seed"); !s.ok()) return Fail(s);
    // Every open phase's agents now: a snapshot that cannot load (a file
    // changed since it was written, a torn copy) stops the start here, where
    // the operator sees it, not at the first worker assigned to it.
    for (const auto& [phase, condition] : *open_conditions)
      if (Status s = registry.Preload(condition.snapshot); !s.ok())
        return Fail(Status::Corruption("phase " + phase + ", condition " + condition.name + ": agent snapshot " +
                                       condition.snapshot + " cannot be loaded: " + s.message() +
                                       " (restore it, or close the phase: gda phase close " + phase + ")"));
    hit::AgentProvider agents = [&registry](const std::string& id) { return registry.Get(id); };
    options_.collect_metrics = [&registry](http::Metrics& m) { registry.CollectMetrics(m); };
    options_.load_agent = [&registry](const std::string& id) { return registry.Preload(id); };
    options_.agent_ready = true;

    // Block the stop signals before any thread starts so that only sigwait sees them.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

    auto app = hit::HitApp::Start(options_, *shared_world, agents);
    if (!app.ok()) return Fail(app.status());
    spdlog::info("database {} (schema version {}, {} migration(s) applied)", (*app)->db_path(),
                 (*app)->schema_version(), (*app)->migrations_applied());
    spdlog::info("connection caps: {} in all, {} per address; {} MiB for WebSocket messages arriving",
                 (*app)->max_connections(), options_.http.max_connections_per_address, ws_pending_mb_);
    if ((*app)->metrics_port() != 0) spdlog::info("metrics on {} (port {})", options_.metrics_address, (*app)->metrics_port());
    std::cout << "gda serve: listening on http://" << options_.http.host << ":" << (*app)->port() << "/ ; data dir "
              << std::filesystem::absolute(options_.data_dir).lexically_normal().string() << " ; database "
              << (*app)->db_path() << std::endl;
    int sig = 0;
    sigwait(&stop_signals, &sig);
    spdlog::info("signal {}: stopping", sig);
    app->reset();
    return 0;
  }

 private:
  // A fresh data directory gets one open phase, "default" (the paper's HIT on
  // the training split with the Initial agent), so that `gda serve` hosts
  // dialogs out of the box; a database that has phases is left as it is.
  // Returns each open phase's conditions (phase name, condition).
  Result<std::vector<std::pair<std::string, store::AgentCondition>>> EnsureAPhase() {
    std::error_code ec;
    std::filesystem::create_directories(options_.data_dir, ec);
    const std::string path = std::filesystem::absolute(options_.data_dir + "/gda.sqlite3").lexically_normal().string();
    GDA_RETURN_IF_ERROR(store::CheckDatabaseFile(path));
    auto db = store::Database::Open(path);
    if (!db.ok()) return db.status();
    auto migrations = store::ReadMigrations(options_.migrations_dir.empty() ? store::DefaultMigrationsDir()
                                                                           : options_.migrations_dir);
    if (!migrations.ok()) return migrations.status();
    GDA_RETURN_IF_ERROR(store::ApplyMigrations(**db, *migrations));
    auto phases = store::ListPhases(**db);
    if (!phases.ok()) return phases.status();
    std::vector<std::pair<std::string, store::AgentCondition>> open;
    for (const store::PhaseRow& p : *phases)
      for (const store::AgentCondition& c : p.conditions)
        if (p.status == "open" && p.shape != "init") open.emplace_back(p.name, c);
    if (!phases->empty()) return open;
    store::PhaseRow phase;
    phase.name = "default";
    phase.nearby = {10, 3, 27, 7, 18, 2, 20, 17};
    phase.conditions.push_back({"default", "seed"});
    GDA_RETURN_IF_ERROR(store::InsertPhase(**db, phase));
    GDA_RETURN_IF_ERROR(store::SetPhaseStatus(**db, "default", "open"));
    spdlog::info("no phases yet: opened phase 'default' (paper HIT, train split, Initial agent); see gda phase --help");
    return open;
  }

  static int Fail(const Status& s) {
    spdlog::error("{}", s.message());
    return 1;
  }

  hit::HitAppOptions options_ = [] {
    hit::HitAppOptions o;
    o.web_dir = std::string(GDA_SOURCE_DIR) + "/web";
    o.migrations_dir = store::DefaultMigrationsDir();
    return o;
  }();
  bool pilot_ = false;
  std::string ws_origins_ = "https://www.mturk.com,https://workersandbox.mturk.com";
  int max_connections_ = 0, max_connections_per_address_ = 256, ws_pending_mb_ = 64;
  bool word_vectors_ = true;
  double parse_cache_mb_ = 16;
  std::string snapshots_dir_;
  std::string hit_text_;
  WorldFlags world_;
};

GDA_DEFINE_COMMAND_FACTORY(ServeCommand)

}  // namespace gda::cli
