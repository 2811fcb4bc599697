// gda_fake_serve: the real HIT service (HitApp) with the scripted FakeAgent,
// for the integration, browser and load tests only; never shipped as `gda serve`.
// Flags: --port N --data-dir D --web-dir W --hit-text F --migrations-dir M --admin-token T
//        --agent-ms X (CPU per turn) --threads N --agent-threads N --ws-rate R
//        --ws-idle-timeout S --any-submit-host --max-connections N
//        --pilot --pilot-per-hour N --metrics-address H:P --ws-origins LIST --min-on-task-turns N --max-connections-per-address N --ws-pending-mb M --header-timeout S --body-timeout S
#include <algorithm>
#include <csignal>
#include <cstdlib>
#include <iostream>
#include <string>

#include "server/hit/hit_app.h"
#include "server/store/migrations.h"
#include "tests/server/fake_agent.h"

int main(int argc, char** argv) {
  gda::hit::HitAppOptions o;
  o.http.port = 0;
  o.web_dir = std::string(GDA_SOURCE_DIR) + "/web";
  o.migrations_dir = gda::store::DefaultMigrationsDir();
  o.agent_ready = true;
  double agent_ms = 0;
  for (int i = 1; i < argc; ++i) {
    std::string a = argv[i];
    auto next = [&]() -> std::string { return i + 1 < argc ? argv[++i] : ""; };
    if (a == "--port") o.http.port = std::atoi(next().c_str());
    else if (a == "--data-dir") o.data_dir = next();
    else if (a == "--web-dir") o.web_dir = next();
    else if (a == "--hit-text") o.hit_text_path = next();
    else if (a == "--migrations-dir") o.migrations_dir = next();
    else if (a == "--admin-token") o.admin_token = next();
    else if (a == "--agent-ms") agent_ms = std::atof(next().c_str());
    else if (a == "--threads") o.http.threads = std::atoi(next().c_str());
    else if (a == "--agent-threads") o.hit.pool_threads = std::atoi(next().c_str());
    else if (a == "--ws-rate") o.websocket.messages_per_second = std::atof(next().c_str());
    else if (a == "--ws-idle-timeout") o.websocket.idle_timeout_s = std::atoi(next().c_str());
    else if (a == "--any-submit-host") o.hit.allow_any_submit_host = true;
    else if (a == "--pilot") o.hit.allow_pilot = true;
    else if (a == "--metrics-address") o.metrics_address = next();
    else if (a == "--ws-origins") {
      o.websocket.allowed_origins.clear();
      std::string list = next();
      for (size_t at = 0; at <= list.size();) {
        size_t comma = std::min(list.find(',', at), list.size());
        if (comma > at) o.websocket.allowed_origins.push_back(list.substr(at, comma - at));
        at = comma + 1;
      }
    }
    else if (a == "--min-on-task-turns") o.hit.work_rule.min_on_task_turns = std::atoi(next().c_str());
    else if (a == "--pilot-per-hour") o.hit.pilot_per_hour = std::atof(next().c_str());
    else if (a == "--max-connections") o.http.max_connections = std::strtoul(next().c_str(), nullptr, 10);
    else if (a == "--max-connections-per-address") o.http.max_connections_per_address = std::strtoul(next().c_str(), nullptr, 10);
    else if (a == "--ws-pending-mb") o.http.max_pending_message_bytes = std::strtoul(next().c_str(), nullptr, 10) << 20;
    else if (a == "--header-timeout") o.http.header_timeout_s = std::atoi(next().c_str());
    else if (a == "--body-timeout") o.http.body_timeout_s = std::atoi(next().c_str());
    else {
      std::cerr << "unknown flag " << a << "\n";
      return 2;
    }
  }
  o.websocket.burst = std::max(o.websocket.burst, o.websocket.messages_per_second * 3);
  auto world = gda::world::World::Load(gda::world::WorldPaths::Default());
  if (!world.ok()) {
    std::cerr << world.status().message() << "\n";
    return 1;
  }
  gda::testing::FakeAgent agent(agent_ms);
  sigset_t stop;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop, nullptr);
  auto app = gda::hit::HitApp::Start(o, *world, [&agent](const std::string&) { return &agent; });
  if (!app.ok()) {
    std::cerr << app.status().message() << "\n";
    return 1;
  }
  if ((*app)->metrics_port() != 0) std::cout << "gda_fake_serve: metrics on port " << (*app)->metrics_port() << std::endl;
  std::cout << "gda_fake_serve: listening on http://127.0.0.1:" << (*app)->port() << "/ ; database " << (*app)->db_path()
            << std::endl;
  int sig = 0;
  sigwait(&stop, &sig);
  app->reset();
  return 0;
}
