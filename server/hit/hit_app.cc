#include "server/hit/hit_app.h"

#include <spdlog/spdlog.h>

#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "server/hit/completion_code.h"
#include "server/hit/hit_plan.h"
#include "server/store/hit_tables.h"
#include "server/store/migrations.h"

namespace gda::hit {

Result<std::unique_ptr<HitApp>> HitApp::Start(HitAppOptions options, const world::World& world, AgentProvider agents) {
  std::unique_ptr<HitApp> app(new HitApp());
  // The HIT's words and limits first: a broken file stops the start before
  // anything is opened ("path: what").
  auto text = LoadHitText(options.hit_text_path);
  if (!text.ok()) return text.status();
  options.hit.text = *text;
  std::error_code ec;
  std::filesystem::create_directories(options.data_dir, ec);
  if (ec) return Status::IoError("cannot create --data-dir " + options.data_dir + ": " + ec.message());
  app->db_path_ = std::filesystem::absolute(options.data_dir + "/gda.sqlite3").lexically_normal().string();
  GDA_RETURN_IF_ERROR(store::CheckDatabaseFile(app->db_path_));
  auto db = store::Database::Open(app->db_path_);
  if (!db.ok()) return db.status();
  auto migrations = store::ReadMigrations(options.migrations_dir);
  if (!migrations.ok()) return migrations.status();
  GDA_RETURN_IF_ERROR(store::ApplyMigrations(**db, *migrations, &app->migrations_applied_, &app->schema_version_));
  auto start = (*db)->Prepare("INSERT INTO server_starts(version, world_dir) VALUES (?, ?)");
  if (!start.ok()) return start.status();
  GDA_RETURN_IF_ERROR(start->Bind(1, std::string("0.1.0")).Bind(2, world.paths().data_dir).Run());
  if (options.hit.secret.empty()) {
    auto codes = store::CountCompletionCodes(**db);
    if (!codes.ok()) return codes.status();
    auto secret = LoadOrCreateSecret(options.data_dir + "/secret", *codes);
    if (!secret.ok()) return secret.status();
    options.hit.secret = *secret;
  }
  // Nothing is connected yet: a session still open was cut by a crash.
  auto left_open = store::CloseSessionsLeftOpen(**db);
  if (!left_open.ok()) return left_open.status();
  if (*left_open > 0) spdlog::info("closed {} session(s) left open by the last run ('server restart')", *left_open);
  // The writer's page cache holds the pages that live dialogs touch (with the
  // default 2 MB they are read back from the WAL turn after turn).
  GDA_RETURN_IF_ERROR((*db)->Exec("PRAGMA cache_size=-32768;"));
  app->store_ = std::make_unique<store::StoreWriter>(std::move(*db));
  AdminApi::AgentLoader load_agent = options.load_agent;
  if (!load_agent && agents)
    load_agent = [agents](const std::string& id) {
      return agents(id) ? Status::Ok() : Status::Unsupported("it cannot be loaded (the server log says why)");
    };
  app->service_ = std::make_shared<HitService>(world, *app->store_, app->metrics_, std::move(agents), options.hit);
  if (options.collect_metrics) app->metrics_.AddCollector(options.collect_metrics);
  app->admin_ = std::make_unique<AdminApi>(*app->store_, options.admin_token, options.hit.secret, options.hit.work_rule,
                                           std::move(load_agent));
  app->thumbnails_ = std::make_unique<http::Thumbnails>("/objects/", world.paths().data_dir + "/ispy32/images");
  // The page may be framed only by MTurk's worker and sandbox sites (the
  // ExternalQuestion iframe) and itself, and post only to them.
  const std::string mturk = "https://www.mturk.com https://workersandbox.mturk.com";
  options.http.response_headers["Content-Security-Policy"] =
      "default-src 'self'; script-src 'self'; style-src 'self'; img-src 'self'; connect-src 'self'; "
      "form-action 'self' " + mturk + "; frame-ancestors 'self' " + mturk + "; base-uri 'none'; object-src 'none'";
  options.http.response_headers["Referrer-Policy"] = "no-referrer";
  app->server_ = std::make_unique<http::HttpServer>(options.http);
  http::HttpServer& server = *app->server_;

  nlohmann::json summary = world.Summary();
  const bool agent_ready = options.agent_ready;
  server.Route("GET", "/healthz", [summary, agent_ready](const http::HttpRequest&) {
    nlohmann::json j = {{"status", "ok"}, {"agent_ready", agent_ready}, {"rooms", summary["rooms"]},
                        {"objects", summary["objects"]}};
    return http::HttpResponse::Json(j.dump() + "\n");
  });
  const std::string directory = Directory(world).dump();
  server.Route("GET", "/api/world", [directory](const http::HttpRequest&) {
    http::HttpResponse res = http::HttpResponse::Json(directory);
    res.headers["Cache-Control"] = "public, max-age=300";
    return res;
  });
  const std::string hit_text = options.hit.text.page.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
  server.Route("GET", "/api/hit", [hit_text](const http::HttpRequest&) { return http::HttpResponse::Json(hit_text); });
  HitApp* self = app.get();
  auto render_metrics = [self](const http::HttpRequest&) {
    std::string text = self->metrics_.Render();
    text += "# HELP gda_store_committed_total store jobs committed\n# TYPE gda_store_committed_total counter\n";
    text += "gda_store_committed_total " + std::to_string(self->store_->committed()) + "\n";
    text += "# HELP gda_store_transactions_total SQLite transactions (group commits)\n";
    text += "# TYPE gda_store_transactions_total counter\ngda_store_transactions_total " +
            std::to_string(self->store_->transactions()) + "\n";
    return http::HttpResponse{200, "text/plain; version=0.0.4; charset=utf-8", text, {}};
  };
  if (options.metrics_address.empty()) {
    const bool has_token = !options.admin_token.empty();
    server.Route("GET", "/metrics", [self, render_metrics, has_token](const http::HttpRequest& req) {
      if (!has_token)
        return http::HttpResponse::Text(
            "/metrics is behind the admin token: start gda serve with --admin-token, or --metrics-address HOST:PORT\n", 403);
      if (auto refused = self->admin_->Authorize(req)) return *refused;
      return render_metrics(req);
    });
  } else {
    const size_t colon = options.metrics_address.rfind(':');
    if (colon == std::string::npos)
      return Status::InvalidArgument("--metrics-address must be HOST:PORT, not '" + options.metrics_address + "'");
    http::HttpServerOptions m;
    m.host = options.metrics_address.substr(0, colon);
    m.port = std::atoi(options.metrics_address.c_str() + colon + 1);
    m.threads = 1;
    app->metrics_server_ = std::make_unique<http::HttpServer>(m);
    app->metrics_server_->Route("GET", "/metrics", render_metrics);
  }
  server.RoutePrefix("GET", "/objects/", [self](const http::HttpRequest& req) { return self->thumbnails_->Serve(req); });
  app->admin_->Register(server);
  server.WebSocket("/ws", app->service_, options.websocket);
  server.ServeFolder("/maps/", world.paths().data_dir + "/office/maps");
  server.ServeFolder("/people/", world.paths().data_dir + "/office/people");
  server.ServeFolder("/", options.web_dir);
  GDA_RETURN_IF_ERROR(server.Start());
  if (app->metrics_server_) GDA_RETURN_IF_ERROR(app->metrics_server_->Start());
  return app;
}

HitApp::~HitApp() {
  Stop();
  // Order matters: the I/O threads are stopped; the pool finishes (its sends
  // queue on the stopped io_context harmlessly) while the store still runs;
  // only then do the server (and its sessions) and the store go.
  if (service_) service_->Shutdown();
  metrics_server_.reset();
  server_.reset();
  service_.reset();
  store_.reset();
}

void HitApp::Stop() {
  if (metrics_server_) {
    metrics_server_->Stop();
    metrics_server_->Wait();
  }
  if (server_) {
    server_->Stop();
    server_->Wait();
  }
}

}  // namespace gda::hit
