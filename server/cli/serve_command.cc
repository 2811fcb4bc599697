// `gda serve`: the HIT service. Loads the world, opens the SQLite store under
// --data-dir (applying migrations), and serves HTTP until SIGINT or SIGTERM.
#include <spdlog/spdlog.h>

#include <csignal>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>

#include "server/cli/command.h"
#include "server/cli/commands.h"
#include "server/cli/world_flags.h"
#include "server/http/http_server.h"
#include "server/store/database.h"
#include "server/store/migrations.h"

namespace gda::cli {

class ServeCommand : public Command {
 public:
  std::string Name() const override { return "serve"; }
  std::string Synopsis() const override { return "gda serve [--port N] [--host ADDR] [--data-dir DIR]"; }
  std::string Summary() const override { return "run the HIT service (HTTP and WebSocket) on the built-in world"; }
  void DefineFlags(FlagSet& flags) override {
    flags.Add("host", &http_.host, "address to listen on (loopback by default; put a TLS proxy in front)");
    flags.Add("port", &http_.port, "TCP port; 0 picks a free one and prints it");
    flags.Add("threads", &http_.threads, "I/O threads");
    flags.Add("data-dir", &data_dir_, "where the SQLite database (gda.sqlite3) and agent snapshots live");
    flags.Add("web-dir", &web_dir_, "the HIT page (HTML, CSS, JavaScript)");
    flags.Add("migrations-dir", &migrations_dir_, "schema migrations NNNN_name.sql (env GDA_MIGRATIONS_DIR)");
    world_.Define(flags);
  }

  int Run() override {
    auto world = world_.Load();
    if (!world.ok()) return 1;
    std::error_code ec;
    std::filesystem::create_directories(data_dir_, ec);
    if (ec) {
      spdlog::error("cannot create --data-dir {}: {}", data_dir_, ec.message());
      return 1;
    }
    const std::string db_path = std::filesystem::absolute(data_dir_ + "/gda.sqlite3").lexically_normal().string();
    auto db = store::Database::Open(db_path);
    if (!db.ok()) return Fail(db.status());
    auto migrations = store::ReadMigrations(migrations_dir_);
    if (!migrations.ok()) return Fail(migrations.status());
    int applied = 0, version = 0;
    if (Status s = store::ApplyMigrations(**db, *migrations, &applied, &version); !s.ok()) return Fail(s);
    auto start = (*db)->Prepare("INSERT INTO server_starts(version, world_dir) VALUES (?, ?)");
    if (!start.ok()) return Fail(start.status());
    if (Status s = start->Bind(1, std::string("0.1.0")).Bind(2, world_.paths.data_dir).Run(); !s.ok()) return Fail(s);

    // Block the stop signals before any thread starts so that only sigwait sees them.
    sigset_t stop_signals;
    sigemptyset(&stop_signals);
    sigaddset(&stop_signals, SIGINT);
    sigaddset(&stop_signals, SIGTERM);
    pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);

    http::HttpServer server(http_);
    nlohmann::json summary = world->Summary();
    server.Route("GET", "/healthz", [summary](const http::HttpRequest&) {
      nlohmann::json j = {{"status", "ok"}, {"agent_ready", false}, {"rooms", summary["rooms"]},
                          {"objects", summary["objects"]}};
      return http::HttpResponse::Json(j.dump() + "\n");
    });
    server.ServeFolder("/maps/", world_.paths.data_dir + "/office/maps");
    server.ServeFolder("/people/", world_.paths.data_dir + "/office/people");
    server.ServeFolder("/", web_dir_);
    if (Status s = server.Start(); !s.ok()) return Fail(s);

    spdlog::info("database {} (schema version {}, {} migration(s) applied)", db_path, version, applied);
    std::cout << "gda serve: listening on http://" << http_.host << ":" << server.port() << "/ ; data dir "
              << std::filesystem::absolute(data_dir_).lexically_normal().string() << " ; database " << db_path
              << std::endl;
    int sig = 0;
    sigwait(&stop_signals, &sig);
    spdlog::info("signal {}: stopping", sig);
    server.Stop();
    server.Wait();
    return 0;
  }

 private:
  static int Fail(const Status& s) {
    spdlog::error("{}", s.message());
    return 1;
  }

  http::HttpServerOptions http_;
  std::string data_dir_ = "var";
  std::string web_dir_ = std::string(GDA_SOURCE_DIR) + "/web";
  std::string migrations_dir_ = store::DefaultMigrationsDir();
  WorldFlags world_;
};

GDA_DEFINE_COMMAND_FACTORY(ServeCommand)

}  // namespace gda::cli
