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

using C = ClientErrorCode;

}  // namespace

uint64_t RandomSeed() {
  std::random_device device;
  return (static_cast<uint64_t>(device()) << 32) ^ device();
}

HitService::HitService(const world::World& world, store::Store& store, http::Metrics& metrics,
                       AgentProvider agents, HitOptions options)
    : world_(world), store_(store), metrics_(metrics), agents_(std::move(agents)), options_(std::move(options)),
      pilot_limiter_(options_.pilot_per_hour / 3600.0, 5, options_.clock), pool_(options_.pool_threads) {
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

void HitService::Send(const ConnPtr& conn, const ClientError& error) {
  const ClientErrorSpec& spec = Spec(error.code);
  metrics_.Increment("gda_errors_total", std::string("code=\"") + spec.metric + "\"");
  conn->Send(ErrorJson(error));
  if (spec.fatal) conn->Close(spec.wire);
}

ClientError HitService::FromStatus(const Status& status, StatusSource source) {
  // The worker gets the table's words; the store's or agent's own go to the log.
  ClientError e = StatusToClientError(status, source);
  if (e.code != ClientErrorCode::kBadInput) spdlog::warn("{}: {}", Spec(e.code).wire, status.message());
  return e;
}

void HitService::OnRejected(const std::string& code) {
  auto known = FromWire(code);
  metrics_.Increment("gda_errors_total", std::string("code=\"") + (known ? Spec(*known).metric : "transport") + "\"");
}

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
    // The worker may not come back: the dialog's state as of its last turn is
    // kept (a concept question asked since the snapshot is not asked again in their other HITs).
    if (nlohmann::json state = StateIfBehind(*live, /*restore=*/false); !state.is_null()) {
      const int64_t dialog = live->current()->id;
      const int turn = live->current()->turns - 1;
      store_.Submit([dialog, turn, state = std::move(state)](store::Database& db) {
        return store::SaveDialogState(db, dialog, state, turn);
      }, nullptr);
    }
    // Dropped from memory; a return reloads it from the store and restores its dialog.
    std::lock_guard<std::mutex> map_lock(mu_);
    live->evicted = true;
    auto it = lives_.find(live->row.assignment_id);
    if (it != lives_.end() && it->second == live) lives_.erase(it);
  });
}

// A message type is one entry: when it may come, and its handler. Handlers
// run on the pool; ping is answered at once on the I/O thread.
struct HitService::MessageType {
  enum class When { kFirst, kAfterHello, kAnyTime };
  const char* type;
  When when;
  HandlerResult (HitService::*handle)(const ConnPtr&, const std::shared_ptr<Live>&, const Json&);
};

const std::vector<HitService::MessageType>& HitService::MessageTypes() {
  using W = MessageType::When;
  static const std::vector<MessageType> kTypes = {
      {"hello", W::kFirst, &HitService::HandleHello},     {"begin", W::kAfterHello, &HitService::HandleBegin},
      {"say", W::kAfterHello, &HitService::HandleSay},     {"init_answer", W::kAfterHello, &HitService::HandleInitAnswer},
      {"next", W::kAfterHello, &HitService::HandleNext},   {"survey", W::kAfterHello, &HitService::HandleSurvey},
      {"ping", W::kAnyTime, nullptr},      {"action_result", W::kAfterHello, &HitService::HandleActionResult},
  };
  return kTypes;
}

template <typename Handle>
HandlerResult HitService::Guarded(const std::string& type, const std::shared_ptr<Live>& live, const Handle& handle) {
  // The barrier: anything a handler did not expect becomes an `internal`
  // error to this client; the details go to the log, never to the worker.
  try {
    return handle();
  } catch (const std::exception& e) {
    spdlog::error("{} handler failed (assignment {}): {}", type, live ? live->row.assignment_id : "-", e.what());
    return ClientError{C::kInternal, ""};
  }
}

void HitService::OnMessage(const ConnPtr& conn, std::string text) {
  if (HandlerResult e = Dispatch(conn, text)) Send(conn, *e);
}

HandlerResult HitService::Dispatch(const ConnPtr& conn, const std::string& text) {
  Json msg;
  try {
    msg = Json::parse(text);
  } catch (const Json::exception& e) {
    // parse_error for bad syntax, out_of_range for numbers beyond double (1e400):
    // both are the client's fault and must not reach the process boundary.
    return ClientError{C::kMalformedJson, std::string("message is not valid JSON: ") + e.what()};
  }
  if (!msg.is_object() || !msg.contains("type") || !msg["type"].is_string())
    return ClientError{C::kBadMessage, "a message is a JSON object with a string \"type\""};
  const std::string type = msg["type"];
  const MessageType* entry = nullptr;
  for (const MessageType& t : MessageTypes())
    if (type == t.type) entry = &t;
  if (!entry) {
    std::string names;  // only for the error: every message passes here
    for (const MessageType& t : MessageTypes()) names += std::string(names.empty() ? "" : ", ") + t.type;
    return ClientError{C::kUnknownType, "unknown message type \"" + type + "\"; expected one of " + names};
  }
  if (entry->when == MessageType::When::kAnyTime) {
    conn->Send(R"({"type":"pong"})");
    return std::nullopt;
  }
  std::shared_ptr<Conn> c;
  {
    std::lock_guard<std::mutex> lock(mu_);
    auto it = conns_.find(conn->id());
    if (it == conns_.end()) return std::nullopt;
    c = it->second;
    if (entry->when == MessageType::When::kFirst) {
      if (c->hello_sent) return ClientError{C::kOutOfOrder, "hello was already sent on this connection"};
      c->hello_sent = true;
    } else if (!c->live) {
      return ClientError{C::kOutOfOrder, "send hello first and wait for the state message before \"" + type + "\""};
    }
  }
  std::shared_ptr<Live> live = c->live;
  const Handler handle = entry->handle;
  if (handle == &HitService::HandleSay && live) {
    // A turn whose dialog is in memory runs here, on the I/O thread, when the
    // assignment is free: the agent's work is short and waits on nothing, and
    // the pool's two thread hand-offs cost more CPU than it. A held lock (a
    // handler waiting on the store) or a dialog to restore goes to the pool.
    const auto t0 = options_.clock();
    std::unique_lock<std::mutex> lock(live->mu, std::try_to_lock);
    if (lock.owns_lock() && live->dialog) {
      const std::string received_at = store::NowIso();
      return Guarded(type, live, [&] { return SayLocked(conn, live, msg, lock, t0, received_at); });
    }
  }
  pool_.Post([this, conn, live, type, msg = std::move(msg), handle] {
    if (HandlerResult error = Guarded(type, live, [&] { return (this->*handle)(conn, live, msg); })) Send(conn, *error);
  });
  return std::nullopt;
}

HandlerResult HitService::HandleHello(const ConnPtr& conn, const std::shared_ptr<Live>&, const Json& msg) {
  std::string mode = Field(msg, "mode"), assignment = Field(msg, "assignment_id"), worker = Field(msg, "worker_id");
  if (mode.empty()) mode = "mturk";
  if (mode == "pilot") {
    if (!options_.allow_pilot) return ClientError{C::kPilotDisabled, "this server only runs MTurk assignments"};
    if (!IsId(assignment)) return ClientError{C::kBadHello, "pilot mode needs an assignment_id (letters, digits)"};
    assignment = "pilot:" + assignment;
    worker = assignment;
  } else if (mode == "mturk") {
    if (assignment == "ASSIGNMENT_ID_NOT_AVAILABLE")
      return ClientError{C::kPreview, "this is a preview; accept the HIT to start"};
    if (!IsMturkId(assignment) || !IsMturkId(worker) || !IsMturkId(Field(msg, "hit_id")))
      return ClientError{C::kBadHello, "hello needs assignment_id, hit_id and worker_id as MTurk issues them (12 to 64 upper-case "
                   "letters and digits)"};
  } else {
    return ClientError{C::kBadHello, "mode must be \"mturk\" or \"pilot\""};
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
      bool turned_away = false;
      HandlerResult refused = LoadLive(conn, *live, hello, &turned_away);
      if (refused || turned_away) {
        lock.unlock();
        std::lock_guard<std::mutex> map_lock(mu_);
        live->evicted = true;
        if (lives_[assignment] == live) lives_.erase(assignment);
        return refused;
      }
    } else if (live->row.worker_id != worker) {
      return ClientError{C::kWrongWorker, "this assignment belongs to another worker"};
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
    if (!s.ok()) {
      FromStatus(s, StatusSource::kStore);  // logged
      return ClientError{C::kHelloFailed, "could not record the session"};
    }
    live->session_id = session;
    metrics_.Increment("gda_sessions_total");
    {
      std::lock_guard<std::mutex> map_lock(mu_);
      auto it = conns_.find(conn->id());
      if (it != conns_.end()) it->second->live = live;
    }
    if (Status e = EnsureDialog(*live); !e.ok() && e.code() != StatusCode::kUnsupported)
      Send(conn, FromStatus(e, StatusSource::kAgent));
    conn->Send(StateMessage(*live));
    return std::nullopt;
  }
}

HandlerResult HitService::LoadLive(const ConnPtr& conn, Live& live, const Json& hello, bool* turned_away) {
  const std::string assignment = Field(hello, "assignment_id"), worker = Field(hello, "worker_id");
  const std::string mode = Field(hello, "mode"), phase_name = Field(hello, "phase");
  std::string submit_to = Field(hello, "turk_submit_to");
  auto remote = conn->request().headers.find("x-gda-remote");
  const std::string address = remote == conn->request().headers.end() ? conn->remote() : remote->second;
  while (!submit_to.empty() && submit_to.back() == '/') submit_to.pop_back();
  if (mode == "mturk" && !options_.allow_any_submit_host && submit_to != "https://www.mturk.com" &&
      submit_to != "https://workersandbox.mturk.com") {
    return ClientError{C::kBadHello, "turk_submit_to must be https://www.mturk.com or https://workersandbox.mturk.com"};
  }
  if (mode == "mturk" && submit_to.rfind("http", 0) != 0) {
    return ClientError{C::kBadHello, "turk_submit_to must be an http(s) URL"};
  }
  std::optional<ClientErrorCode> refusal_code;
  bool repeat_worker = false;
  std::string refusal;
  std::vector<store::TurnRow> turns;
  const uint64_t seed = options_.seed_source();
  Status s = store_.Run([&](store::Database& db) -> Status {
    auto found = store::FindAssignment(db, assignment);
    if (!found.ok()) return found.status();
    if (*found) {
      live.row = **found;
      if (live.row.worker_id != worker) {
        refusal_code = C::kWrongWorker, refusal = "this assignment belongs to another worker";
        return Status::Ok();
      }
    } else {
      if (mode == "pilot" && !pilot_limiter_.Allow(address)) {
        refusal_code = C::kPilotRateLimited;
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
              refusal_code = C::kNoPhase, refusal = "several phases are open; the HIT link must name one (phase=...)";
              return Status::Ok();
            }
            phase = p;
          }
      }
      if (!phase || phase->status != "open") {
        refusal_code = C::kClosed, refusal = "This study is not taking new workers right now. Please return the HIT.";
        return Status::Ok();
      }
      if (phase->turn_away_repeat) {
        auto other = store::WorkerHasOtherAssignment(db, worker, assignment);
        if (!other.ok()) return other.status();
        if (*other) {
          repeat_worker = true;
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
    for (store::DialogRow& d : live.dialogs)  // held as text while the worker is on it (hit_tables.h)
      if (!d.state.is_null()) d.state_text = d.state.dump(), d.state = nullptr;
    // The keys follow the worker: what they were asked in earlier HITs is not asked again.
    auto others = store::DialogStatesOfWorker(db, live.row.worker_id, live.row.assignment_id);
    if (!others.ok()) return others.status();
    live.asked_of_worker.clear();
    for (const nlohmann::json& state : *others)
      for (std::string& key : dialog::ConceptQuestionsAsked(state)) live.asked_of_worker.push_back(std::move(key));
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
    return ClientError{C::kHelloFailed, "could not load the assignment"};
  }
  if (repeat_worker) {
    // Not an error: its own message type, so that the page words it kindly.
    *turned_away = true;
    metrics_.Increment("gda_errors_total", "code=\"turned_away\"");
    conn->Send(Json({{"type", "turned_away"}, {"message", refusal}}).dump());
    conn->Close("turned away");
    return std::nullopt;
  }
  if (refusal_code) return ClientError{*refusal_code, refusal};
  live.transcript.clear();
  for (const store::TurnRow& t : turns)
    live.transcript.push_back({t.turn, t.input.dump(-1, ' ', false, Json::error_handler_t::replace),
                               t.output.dump(-1, ' ', false, Json::error_handler_t::replace)});
  live.last_output = turns.empty() ? Json() : turns.back().output;
  // The work check's tallies: a dialog with no turns yet, and the current one from its turns just read.
  live.tallies.assign(live.dialogs.size(), std::nullopt);
  for (size_t i = 0; i < live.dialogs.size(); ++i)
    if (live.dialogs[i].turns == 0) live.tallies[i] = DialogTally{};
  if (store::DialogRow* d = live.current(); d && static_cast<int>(turns.size()) == d->turns) {
    DialogTally tally;
    for (size_t t = 0; t < turns.size(); ++t)
      tally.Add(static_cast<int>(t), turns[t].input, t > 0 ? turns[t - 1].output : Json(), turns[t].output,
                turns[t].record);
    live.tallies[live.row.task_index] = std::move(tally);
  }
  live.agent = live.phase.shape == "init" ? nullptr : agents_(live.row.snapshot_id);
  live.loaded = true;
  return std::nullopt;
}

void HitService::SendToLive(Live& live, const std::string& text) {
  if (live.conn) live.conn->Send(text);
}

}  // namespace gda::hit
