// A BridgeSession is one robot assignment on `gda serve`, driven by speech:
// it says hello (resuming the assignment if the server already has it),
// speaks each agent turn, turns what it hears into the protocol's input,
// carries out the agent's final task as robot steps and says how they went.
// When the connection drops it reconnects with backoff and resumes at the
// same turn, resending an input whose answer never came. Single-threaded:
// Run() owns the links for its duration.
#ifndef GDA_SERVER_BRIDGE_SESSION_H_
#define GDA_SERVER_BRIDGE_SESSION_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "server/bridge/agent_turn.h"
#include "server/bridge/links.h"

namespace gda::bridge {

struct SessionConfig {
  std::string mode = "mturk";  // hello's mode: mturk (ids shaped as MTurk's) or pilot (gda serve --pilot)
  std::string assignment_id, hit_id, worker_id;
  std::string turk_submit_to = "https://workersandbox.mturk.com";
  std::string phase;            // empty: the server's open phase
  Millis backoff_initial{250};  // reconnect wait, doubled per failure up to backoff_max
  Millis backoff_max{8000};
  Millis reply_timeout{30000};  // for the server's answer to one request
  Millis ping_interval{20000};  // keep-alive while waiting for speech (the server closes idle sockets at 60 s)
  double min_confidence = 0.5;  // transcripts below it are re-asked
  std::string action_log;       // JSONL file every carried-out task is appended to; empty: none
};

// One carried-out task: the steps and how each went.
struct ActionRecord {
  int task_index = 0;
  std::map<std::string, std::string> task;
  std::vector<std::pair<Step, StepOutcome>> steps;  // stops at the first step that did not succeed
  bool ok() const { return !steps.empty() && steps.back().second.ok(); }
};

class BridgeSession {
 public:
  BridgeSession(SessionConfig config, ServerLink& server, Robot& robot, const RoomPoses& poses);
  // Runs until the assignment reaches its survey (OK), the robot's input ends
  // (OK), or the server refuses the session (non-OK with its words).
  Status Run();
  const std::vector<ActionRecord>& actions() const { return actions_; }
  int reconnects() const { return reconnects_; }

 private:
  using Json = nlohmann::json;
  Status Resume();                     // connect with backoff, hello, adopt the state
  Status Adopt(const Json& state);
  Result<Json> Request(const Json& message, const std::vector<std::string>& answers);
  Status Turn();                       // one step of the dialog
  Status Listen();                     // until an input for the current question is pending
  Status SendInput();
  Status Finish();                     // carry out the final task, report it, then `next`
  Status Report(const ActionRecord& record);
  Status KeepAlive();
  void Speak(const std::string& text);
  void Log(const ActionRecord& record) const;
  static const char* Outcome(const ActionRecord& record);
  static nlohmann::json StepsJson(const ActionRecord& record);

  SessionConfig config_;
  ServerLink& server_;
  Robot& robot_;
  const RoomPoses& poses_;
  std::optional<Directory> directory_;
  std::vector<int> table_;

  // Where the dialog stands, from the server's last state or agent message.
  std::string stage_, shape_, task_status_;
  int task_index_ = -1, user_turns_ = 0, max_turns_ = 30;
  AgentTurn current_;
  std::pair<int, int> spoken_{-1, -1};  // (task, turn) last said aloud
  std::optional<Json> pending_;         // input heard but not yet answered, for turn current_.turn + 1
  std::optional<int> pointed_;
  std::set<int> executed_;              // task indices whose action was carried out
  std::set<int> reported_;              // ... and whose action_result the server answered
  std::vector<ActionRecord> actions_;
  bool over_ = false, input_ended_ = false;
  int reconnects_ = 0;
};

}  // namespace gda::bridge

#endif  // GDA_SERVER_BRIDGE_SESSION_H_
