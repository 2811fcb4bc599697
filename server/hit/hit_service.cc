// HitService: connections, message dispatch and the hello handshake. The HIT
// flow after hello (begin, say, init_answer, next, survey) is in hit_flow.cc.
#include "server/hit/hit_service.h"

#include <spdlog/spdlog.h>

#include <cctype>
#include <random>
#include <set>

#include "server/hit/hit_plan.h"
#include "server/hit/live_assignment.h"
#include "server/store/hit_tables.h"
#include "server/store/phase_tables.h"

namespace gda::hit {

struct HitService::Conn {
  std::shared_ptr<Live> live;
  bool hello_sent = false;
};

namespace {

bool IsId(const std::string& s) {
  if (s.empty() || s.size() > 128) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_' && c != '-' && c != '.') return false;
  return true;
}

// MTurk's assignment, worker and HIT ids: upper-case letters and digits,
// 12 to 64 of them (e.g. 3ZY8KE4ISJ2I94C4EXAMPLE, A1B2C3D4E5F6G7).
bool IsMturkId(const std::string& s) {
  if (s.size() < 12 || s.size() > 64) return false;
  for (char c : s)
    if (!(c >= 'A' && c <= 'Z') && !(c >= '0' && c <= '9')) return false;
  return true;
}

std::string Field(const nlohmann::json& j, const char* name) {
  auto it = j.find(name);
  return it != j.end() && it->is_string() ? it->get<std::string>() : std::string();
}

const char* kTypes = "hello, begin, say, init_answer, next, survey, ping";

}  // namespace

HitService::HitService(const world::World& world, store::StoreWriter& store, http::Metrics& metrics,
                       AgentProvider agents, HitOptions options)
    : world_(world), store_(store), metrics_(metrics), agents_(std::move(agents)), options_(std::move(options)),
      pilot_limiter_(options_.pilot_per_hour / 3600.0, 5), pool_(options_.pool_threads) {
  metrics_.Describe("gda_connections_active", "gauge", "open WebSocket connections");
  metrics_.Describe("gda_sessions_total", "counter", "hello handshakes completed (one session row each)");
  metrics_.Describe("gda_turns_total", "counter", "dialog turns stored and answered");
  metrics_.Describe("gda_turn_latency_seconds", "histogram", "worker input received to agent reply sent");
  metrics_.Describe("gda_errors_total", "counter", "error messages sent to clients, by code");
  metrics_.Describe("gda_assignments_submitted_total", "counter", "surveys stored with a completion code");
  metrics_.Describe("gda_assignments_without_code_total", "counter",
                    "surveys stored without a code: the dialogs did not meet the work rule");
}

HitService::~HitService() = default;

size_t HitService::live_connections() const {
  std::lock_guard<std::mutex> lock(mu_);
  return conns_.size();
}

void HitService::Error(const ConnPtr& conn, const std::string& code, const std::string& message, bool fatal) {
  metrics_.Increment("gda_errors_total", "code=\"" + code + "\"");
  conn->Send(http::ErrorMessage(code, message, fatal));
  if (fatal) conn->Close(code);
}

void HitService::OnRejected(const std::string& code) { metrics_.Increment("gda_errors_total", "code=\"" + code + "\""); }

void HitService::OnOpen(const ConnPtr& conn) {
  std::lock_guard<std::mutex> lock(mu_);
  conns_[conn->id()] = std::make_shared<Conn>();
  metrics_.Set("gda_connections_active", static_cast<double>(conns_.size()));
}

void HitService::OnClose(const ConnPtr& conn, const std::string& reason) {
  std::shared_ptr<Live> live;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = conns_.find(conn->id());
    if (it != conns_.end()) live = it->second->live;
    conns_.erase(conn->id());
    metrics_.Set("gda_connections_active", static_cast<double>(conns_.size()));
  }
  if (!live) return;
  // Off the I/O thread: the assignment's lock may be held across a store round trip.
  pool_.Post([this, live, conn, reason] {
    std::lock_guard<std::mutex> lock(live->mu);
    if (live->conn != conn) return;  // taken over; the new connection owns it
    live->conn = nullptr;
    const int64_t session = live->session_id;
    store_.Submit([session, reason](store::Database& db) { return store::EndSession(db, session, reason); }, nullptr);
    if (live->busy) return;  // the turn's callback still needs it in memory
    // Dropped from memory; a return reloads it from the store and restores its dialog.
    std::lock_guard<std::mutex> map_lock(mu_);
    live->evicted = true;
    auto it = lives_.find(live->row.assignment_id);
    if (it != lives_.end() && it->second == live) lives_.erase(it);
  });
}

void HitService::OnMessage(const ConnPtr& conn, std::string text) {
  Json msg;
  try {
    msg = Json::parse(text);
  } catch (const Json::exception& e) {
    // parse_error for bad syntax, out_of_range for numbers beyond double (1e400):
    // both are the client's fault and must not reach the process boundary.
    return Error(conn, "malformed_json", std::string("message is not valid JSON: ") + e.what());
  }
  if (!msg.is_object() || !msg.contains("type") || !msg["type"].is_string())
    return Error(conn, "bad_message", "a message is a JSON object with a string \"type\"");
  const std::string type = msg["type"];
  if (type == "ping") return conn->Send(R"({"type":"pong"})");
  static const std::set<std::string> kFlow = {"begin", "say", "init_answer", "next", "survey"};
  if (type != "hello" && !kFlow.count(type))
    return Error(conn, "unknown_type", "unknown message type \"" + type + "\"; expected one of " + kTypes);
  std::shared_ptr<Conn> c;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = conns_.find(conn->id());
    if (it == conns_.end()) return;
    c = it->second;
    if (type == "hello") {
      if (c->hello_sent) return Error(conn, "out_of_order", "hello was already sent on this connection");
      c->hello_sent = true;
    } else if (!c->live) {
      return Error(conn, "out_of_order", "send hello first and wait for the state message before \"" + type + "\"");
    }
  }
  std::shared_ptr<Live> live = c->live;
  pool_.Post([this, conn, live, type, msg] {
    // The barrier: anything a handler did not expect becomes an `internal`
    // error to this client; the details go to the log, never to the worker.
    try {
      if (type == "hello") HandleHello(conn, msg);
      else if (type == "begin") HandleBegin(conn, live);
      else if (type == "say") HandleSay(conn, live, msg);
      else if (type == "init_answer") HandleInitAnswer(conn, live, msg);
      else if (type == "next") HandleNext(conn, live);
      else HandleSurvey(conn, live, msg);
    } catch (const std::exception& e) {
      spdlog::error("{} handler failed (assignment {}): {}", type, live ? live->row.assignment_id : "-", e.what());
      Error(conn, "internal", "the server could not handle this message; please try again");
    }
  });
}

void HitService::HandleHello(const ConnPtr& conn, const Json& msg) {
  std::string mode = Field(msg, "mode"), assignment = Field(msg, "assignment_id"), worker = Field(msg, "worker_id");
  if (mode.empty()) mode = "mturk";
  if (mode == "pilot") {
    if (!options_.allow_pilot) return Error(conn, "pilot_disabled", "this server only runs MTurk assignments", true);
    if (!IsId(assignment)) return Error(conn, "bad_hello", "pilot mode needs an assignment_id (letters, digits)", true);
    assignment = "pilot:" + assignment;
    worker = assignment;
  } else if (mode == "mturk") {
    if (assignment == "ASSIGNMENT_ID_NOT_AVAILABLE")
      return Error(conn, "preview", "this is a preview; accept the HIT to start", true);
    if (!IsMturkId(assignment) || !IsMturkId(worker) || !IsMturkId(Field(msg, "hit_id")))
      return Error(conn, "bad_hello",
                   "hello needs assignment_id, hit_id and worker_id as MTurk issues them (12 to 64 upper-case "
                   "letters and digits)", true);
  } else {
    return Error(conn, "bad_hello", "mode must be \"mturk\" or \"pilot\"", true);
  }
  for (;;) {
    std::shared_ptr<Live> live;
    {
      std::lock_guard<std::mutex> lock(mu_);
      auto& slot = lives_[assignment];
      if (!slot) slot = std::make_shared<Live>();
      live = slot;
    }
    std::unique_lock<std::mutex> lock(live->mu);
    if (live->evicted) continue;  // dropped between the lookup and the lock
    if (!live->loaded) {
      Json hello = msg;
      hello["assignment_id"] = assignment;
      hello["worker_id"] = worker;
      hello["mode"] = mode;
      if (!LoadLive(conn, *live, hello)) {
        lock.unlock();
        std::lock_guard<std::mutex> map_lock(mu_);
        live->evicted = true;
        if (lives_[assignment] == live) lives_.erase(assignment);
        return;
      }
    } else if (live->row.worker_id != worker) {
      return Error(conn, "wrong_worker", "this assignment belongs to another worker", true);
    }
    if (live->conn && live->conn != conn) {
      // A second tab (or a reconnect racing its own old socket) takes over.
      live->conn->Send(R"({"type":"taken_over","message":"This HIT was opened in another tab or window; continue there."})");
      live->conn->Close("taken over");
    }
    live->conn = conn;
    const int64_t assignment_row = live->row.id;
    const std::string remote = conn->remote();
    auto ua = conn->request().headers.find("user-agent");
    const std::string user_agent = ua == conn->request().headers.end() ? "" : ua->second.substr(0, 256);
    int64_t session = 0;
    Status s = store_.Run([&](store::Database& db) {
      auto id = store::InsertSession(db, assignment_row, remote, user_agent);
      if (!id.ok()) return id.status();
      session = *id;
      return Status::Ok();
    });
    if (!s.ok()) return Error(conn, "store_failed", "could not record the session: " + s.message(), true);
    live->session_id = session;
    metrics_.Increment("gda_sessions_total");
    {
      std::lock_guard<std::mutex> map_lock(mu_);
      auto it = conns_.find(conn->id());
      if (it != conns_.end()) it->second->live = live;
    }
    if (Status e = EnsureDialog(*live); !e.ok() && e.code() != StatusCode::kUnsupported)
      Error(conn, "agent_failed", e.message());
    conn->Send(StateMessage(*live).dump(-1, ' ', false, Json::error_handler_t::replace));
    return;
  }
}

bool HitService::LoadLive(const ConnPtr& conn, Live& live, const Json& hello) {
  const std::string assignment = Field(hello, "assignment_id"), worker = Field(hello, "worker_id");
  const std::string mode = Field(hello, "mode"), phase_name = Field(hello, "phase");
  std::string submit_to = Field(hello, "turk_submit_to");
  auto remote = conn->request().headers.find("x-gda-remote");
  const std::string address = remote == conn->request().headers.end() ? conn->remote() : remote->second;
  while (!submit_to.empty() && submit_to.back() == '/') submit_to.pop_back();
  if (mode == "mturk" && !options_.allow_any_submit_host && submit_to != "https://www.mturk.com" &&
      submit_to != "https://workersandbox.mturk.com") {
    Error(conn, "bad_hello", "turk_submit_to must be https://www.mturk.com or https://workersandbox.mturk.com", true);
    return false;
  }
  if (mode == "mturk" && submit_to.rfind("http", 0) != 0) {
    Error(conn, "bad_hello", "turk_submit_to must be an http(s) URL", true);
    return false;
  }
  std::string refusal_code, refusal;
  std::vector<store::TurnRow> turns;
  uint64_t seed = std::random_device{}();
  seed = (seed << 32) ^ std::random_device{}();
  Status s = store_.Run([&](store::Database& db) -> Status {
    auto found = store::FindAssignment(db, assignment);
    if (!found.ok()) return found.status();
    if (*found) {
      live.row = **found;
      if (live.row.worker_id != worker) {
        refusal_code = "wrong_worker", refusal = "this assignment belongs to another worker";
        return Status::Ok();
      }
    } else {
      if (mode == "pilot" && !pilot_limiter_.Allow(address)) {
        refusal_code = "pilot_rate_limited";
        refusal = "too many new pilot assignments from your address; try again later";
        return Status::Ok();
      }
      std::optional<store::PhaseRow> phase;
      if (!phase_name.empty()) {
        auto p = store::FindPhase(db, phase_name);
        if (!p.ok()) return p.status();
        phase = *p;
      } else {
        auto all = store::ListPhases(db);
        if (!all.ok()) return all.status();
        for (const auto& p : *all)
          if (p.status == "open") {
            if (phase) {
              refusal_code = "no_phase", refusal = "several phases are open; the HIT link must name one (phase=...)";
              return Status::Ok();
            }
            phase = p;
          }
      }
      if (!phase || phase->status != "open") {
        refusal_code = "closed", refusal = "This study is not taking new workers right now. Please return the HIT.";
        return Status::Ok();
      }
      if (phase->turn_away_repeat) {
        auto other = store::WorkerHasOtherAssignment(db, worker, assignment);
        if (!other.ok()) return other.status();
        if (*other) {
          refusal_code = "turned_away";
          refusal = "Thank you for your interest! You have already taken part in this study, and it needs people "
                    "who have not seen the robot before. Please return this HIT.";
          return Status::Ok();
        }
      }
      store::AssignmentRow row;
      row.assignment_id = assignment;
      row.hit_id = mode == "pilot" ? "pilot" : Field(hello, "hit_id");
      row.worker_id = worker;
      row.phase = phase->name;
      row.mode = mode;
      const store::AgentCondition& cond = phase->conditions[seed % phase->conditions.size()];
      row.condition = cond.name;
      row.snapshot_id = cond.snapshot;
      row.turk_submit_to = submit_to;
      row.seed = static_cast<int64_t>(seed >> 1);  // SQLite integers are signed
      auto dialogs = DrawDialogs(*phase, world_, seed);
      if (!dialogs.ok()) return dialogs.status();
      GDA_RETURN_IF_ERROR(store::InsertAssignment(db, row, *dialogs));
      live.row = row;
    }
    auto phase = store::FindPhase(db, live.row.phase);
    if (!phase.ok()) return phase.status();
    if (!*phase) return Status::Corruption("assignment names a missing phase " + live.row.phase);
    live.phase = **phase;
    auto dialogs = store::LoadDialogs(db, live.row.id);
    if (!dialogs.ok()) return dialogs.status();
    live.dialogs = std::move(*dialogs);
    if (live.current()) {
      auto t = store::LoadTurns(db, live.current()->id);
      if (!t.ok()) return t.status();
      turns = std::move(*t);
    }
    if (live.row.stage == "submitted") {  // what decided the code, for the page
      auto all = LoadAllTurns(db, live.dialogs);
      if (!all.ok()) return all.status();
      live.work = CheckWork(options_.work_rule, live.dialogs, *all).ToJson(options_.work_rule);
    }
    return Status::Ok();
  });
  if (!s.ok()) {
    spdlog::error("hello {}: {}", assignment, s.message());
    Error(conn, "store_failed", "could not load the assignment: " + s.message(), true);
    return false;
  }
  if (!refusal_code.empty()) {
    if (refusal_code == "turned_away") {
      metrics_.Increment("gda_errors_total", "code=\"turned_away\"");
      conn->Send(Json({{"type", "turned_away"}, {"message", refusal}}).dump());
      conn->Close("turned away");
    } else {
      Error(conn, refusal_code, refusal, true);
    }
    return false;
  }
  live.transcript = Json::array();
  for (const store::TurnRow& t : turns)
    live.transcript.push_back({{"turn", t.turn}, {"input", t.input}, {"output", t.output}});
  live.agent = live.phase.shape == "init" ? nullptr : agents_(live.row.snapshot_id);
  live.loaded = true;
  return true;
}

void HitService::SendToLive(Live& live, const std::string& text) {
  if (live.conn) live.conn->Send(text);
}

}  // namespace gda::hit
