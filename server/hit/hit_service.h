// HitService runs the HIT over the WebSocket protocol (server/http/PROTOCOL.md):
// it identifies the assignment, walks it through instructions, tasks, survey
// and submission, and runs each dialog turn on the worker pool, sending the
// reply only after the store has committed the turn. One live connection per
// assignment (a second one takes over). Thread-safe: called on I/O threads,
// works on the pool (a turn whose dialog is in memory and whose assignment is
// free runs on the I/O thread), replies from the store's writer thread.
#ifndef GDA_SERVER_HIT_HIT_SERVICE_H_
#define GDA_SERVER_HIT_HIT_SERVICE_H_

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "agent/dialog/dialog.h"
#include "agent/world/world.h"
#include "server/hit/address_rate_limiter.h"
#include "server/hit/client_error.h"
#include "server/hit/hit_text.h"
#include "server/hit/work_check.h"
#include "server/hit/worker_pool.h"
#include "server/http/metrics.h"
#include "server/http/websocket.h"
#include "server/store/store.h"

namespace gda::store {
struct TurnWrite;
}  // namespace gda::store

namespace gda::hit {

struct TurnNotes;

// The agent for a snapshot id, or nullptr while none is loaded ("agent not
// ready"); the agent must outlive the service. Called on pool threads.
using AgentProvider = std::function<const dialog::Agent*(const std::string& snapshot_id)>;
// The service's monotonic time (turn latencies, the pilot rate limit).
using Clock = std::function<std::chrono::steady_clock::time_point()>;
// A new assignment's seed: it picks the condition, draws the tasks and seeds
// the dialogs. The real one reads 64 bits from std::random_device.
using SeedSource = std::function<uint64_t()>;
uint64_t RandomSeed();

struct HitOptions {
  std::string secret;                 // HMAC key for completion codes
  int pool_threads = 2;               // agent-turn threads
  bool allow_pilot = false;           // standalone mode without MTurk parameters (gda serve --pilot)
  WorkRule work_rule;                 // which HITs earn a completion code
  double pilot_per_hour = 20;         // new pilot assignments per peer address per hour (burst: 5)
  bool allow_any_submit_host = false; // tests only: accept a turkSubmitTo other than MTurk's two hosts
  HitText text;                       // input limits (hits/hit_text.json; HitApp loads it)
  // Seams for tests (LevelDB's Env); the defaults are the real ones.
  Clock clock = [] { return std::chrono::steady_clock::now(); };
  SeedSource seed_source = RandomSeed;
};

class HitService : public http::WebSocketHandler {
 public:
  HitService(const world::World& world, store::Store& store, http::Metrics& metrics, AgentProvider agents,
             HitOptions options);
  ~HitService() override;

  void OnOpen(const std::shared_ptr<http::WebSocketConnection>& conn) override;
  void OnMessage(const std::shared_ptr<http::WebSocketConnection>& conn, std::string text) override;
  void OnClose(const std::shared_ptr<http::WebSocketConnection>& conn, const std::string& reason) override;
  void OnRejected(const std::string& code) override;

  size_t live_connections() const;
  // Finishes the pool's queued work; call after the I/O threads have stopped.
  void Shutdown() { pool_.Shutdown(); }

  struct Live;  // one assignment in memory (hit_service.cc)

 private:
  struct Conn;
  using ConnPtr = std::shared_ptr<http::WebSocketConnection>;
  using Json = nlohmann::json;

  struct MessageType;
  static const std::vector<MessageType>& MessageTypes();

  // Sends `error` as its table entry says (counted; the socket closes if fatal).
  void Send(const ConnPtr& conn, const ClientError& error);
  // StatusToClientError, with the Status's own text logged.
  static ClientError FromStatus(const Status& status, StatusSource source);
  // Parses and routes one message; the error to send, if any.
  HandlerResult Dispatch(const ConnPtr& conn, const std::string& text);
  using Handler = HandlerResult (HitService::*)(const ConnPtr&, const std::shared_ptr<Live>&, const Json&);
  // Runs `handle` behind the barrier: an exception becomes an `internal` error
  // (its text logged). The error to send, if any.
  template <typename Handle>
  HandlerResult Guarded(const std::string& type, const std::shared_ptr<Live>& live, const Handle& handle);
  // The handlers (one MessageType entry each), on the pool. `live` is null for hello.
  HandlerResult HandleHello(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json& msg);
  HandlerResult HandleBegin(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json& msg);
  HandlerResult HandleSay(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json& msg);
  // HandleSay with live->mu held by `lock` (released while the agent works);
  // `t0` and `received_at` are when the input arrived.
  HandlerResult SayLocked(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json& msg,
                          std::unique_lock<std::mutex>& lock, std::chrono::steady_clock::time_point t0,
                          const std::string& received_at);
  // With live.mu held, once the store has answered for turn `w`: the turn
  // joins the live assignment and its reply goes out (or the error, if `s` is one).
  void FinishTurn(Live& live, store::TurnWrite& w, std::chrono::steady_clock::time_point t0, const Status& s,
                  TurnNotes* notes);
  HandlerResult HandleInitAnswer(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json& msg);
  HandlerResult HandleNext(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json& msg);
  HandlerResult HandleSurvey(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json& msg);
  HandlerResult HandleActionResult(const ConnPtr& conn, const std::shared_ptr<Live>& live, const Json& msg);

  // With live->mu held: loads (or creates) the assignment. A refusal is
  // returned; a repeat worker is sent turned_away here (*turned_away set).
  HandlerResult LoadLive(const ConnPtr& conn, Live& live, const Json& hello, bool* turned_away);
  // With live->mu held: makes sure the current task's dialog is live,
  // starting it (and storing its opening) or restoring it from its state.
  // `first`, when given, runs in the opening's transaction, before it; then
  // *first_status is that transaction's status (left empty when no opening was stored).
  Status EnsureDialog(Live& live, const store::Store::Job& first = nullptr,
                      std::optional<Status>* first_status = nullptr);
  // With live->mu held: the current dialog's SaveState() when its stored
  // snapshot is older than its last turn (restoring it first when `restore`
  // and it is not in memory), else null.
  nlohmann::json StateIfBehind(Live& live, bool restore);
  // With live->mu held: the current dialog's ClosedState() as it finishes
  // (restoring it when needed), or null when its stored state is closed already.
  nlohmann::json ClosingState(Live& live);
  // With live->mu held: moves to the next task (or the survey) and stores it.
  Status Advance(Live& live, const std::string& finished_status);
  // With live->mu held: the whole state the page renders (the "state" message), as JSON text.
  std::string StateMessage(const Live& live) const;
  void SendToLive(Live& live, const std::string& text);

  const world::World& world_;
  store::Store& store_;
  http::Metrics& metrics_;
  AgentProvider agents_;
  HitOptions options_;
  mutable std::mutex mu_;
  std::map<uint64_t, std::shared_ptr<Conn>> conns_;        // by connection id
  std::map<std::string, std::shared_ptr<Live>> lives_;     // by assignment id
  AddressRateLimiter pilot_limiter_;                       // new pilot assignments per address
  WorkerPool pool_;  // last: its threads stop before the maps go
};

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_HIT_SERVICE_H_
