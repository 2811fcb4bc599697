// HitApp is the whole HIT service assembled: the store (migrations applied,
// one writer), the HTTP server with the page, pictures, thumbnails, /healthz,
// /metrics, /api/world, /api/hit, the admin API and the WebSocket at /ws, every
// response with a CSP that lets only MTurk's worker and sandbox sites frame it. `gda serve`
// and the test server both build one; the agent comes in as an AgentProvider.
// Start() is called once; Stop() is thread-safe.
#ifndef GDA_SERVER_HIT_HIT_APP_H_
#define GDA_SERVER_HIT_HIT_APP_H_

#include <functional>
#include <memory>
#include <string>

#include "agent/util/status.h"
#include "agent/world/world.h"
#include "server/hit/admin_api.h"
#include "server/hit/hit_service.h"
#include "server/http/http_server.h"
#include "server/http/metrics.h"
#include "server/http/thumbnails.h"
#include "server/store/store_writer.h"

namespace gda::hit {

struct HitAppOptions {
  http::HttpServerOptions http;
  http::WebSocketOptions websocket;
  HitOptions hit;                 // hit.secret empty: read or create <data_dir>/secret
  std::string data_dir = "var";   // holds gda.sqlite3 and secret
  std::string web_dir;            // the page
  // The HIT's instructions, survey and input limits (hits/README.md); loaded
  // at Start into hit.text and served at /api/hit.
  std::string hit_text_path = DefaultHitTextPath();
  std::string migrations_dir;
  std::string admin_token;        // empty: admin API off
  // "HOST:PORT" of a second listener that serves only /metrics (no token; keep
  // it off the public interface); empty: /metrics on the main port, behind the
  // admin token.
  std::string metrics_address;
  bool agent_ready = false;       // what /healthz reports
  // Sets figures kept outside the service (the agents' parse caches) at each /metrics.
  std::function<void(http::Metrics&)> collect_metrics;
  // Loads a snapshot's agent now, or says why it cannot: the admin API asks it
  // before it opens a phase. Unset: the agent provider's answer (loaded or not).
  std::function<Status(const std::string& snapshot_id)> load_agent;
};

class HitApp {
 public:
  // Opens the store, applies migrations, starts listening. The world must outlive the app.
  static Result<std::unique_ptr<HitApp>> Start(HitAppOptions options, const world::World& world, AgentProvider agents);
  ~HitApp();

  int port() const { return server_->port(); }
  int metrics_port() const { return metrics_server_ ? metrics_server_->port() : 0; }
  size_t max_connections() const { return server_->max_connections(); }
  const std::string& db_path() const { return db_path_; }
  int schema_version() const { return schema_version_; }
  int migrations_applied() const { return migrations_applied_; }
  void Stop();

 private:
  HitApp() = default;
  std::string db_path_;
  int schema_version_ = 0, migrations_applied_ = 0;
  http::Metrics metrics_;
  std::unique_ptr<store::StoreWriter> store_;
  std::shared_ptr<HitService> service_;
  std::unique_ptr<AdminApi> admin_;
  std::unique_ptr<http::Thumbnails> thumbnails_;
  std::unique_ptr<http::HttpServer> server_;
  std::unique_ptr<http::HttpServer> metrics_server_;
};

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_HIT_APP_H_
