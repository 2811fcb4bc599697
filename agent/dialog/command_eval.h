// Scoring command understanding against the tasks workers were given: the
// study's command pairs (commands-train.jsonl), what the top grounded action
// of an Understanding names, and a CommandEvaluation that tallies full-task
// exact match and role precision/recall/F1 per action type. Plain values.
#ifndef GDA_AGENT_DIALOG_COMMAND_EVAL_H_
#define GDA_AGENT_DIALOG_COMMAND_EVAL_H_

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agent/dialog/roles.h"
#include "agent/dialog/understanding.h"
#include "agent/util/status.h"

namespace gda::dialog {

// Role -> value; the action is a role too ({action: walk, goal: 3422}).
using TaskValues = std::map<Role, std::string>;

struct RoleAnswer {
  Role role = Role::kGoal;
  std::string utterance;  // what the worker said when asked about `role`
};

struct CommandPair {  // one line of commands-train.jsonl
  TaskValues task;
  std::string command;
  std::vector<std::string> rephrasings;
  std::vector<RoleAnswer> role_answers;
};

// Parses one JSON line. Errors: malformed JSON, no task.action or command,
// an unknown role name.
Result<CommandPair> ParseCommandPair(const std::string& line);
// Reads every non-empty line of `path`; errors read "path:line: what".
Result<std::vector<CommandPair>> LoadCommandPairs(const std::string& path);

// The task named by the top grounded action: readings best first, within one
// its groundings best first, the first denotation that is an action
// (walk(3422) -> {action: walk, goal: 3422}). Empty when none grounds to one.
// Groundings tied with it at the top confidence (an ambiguous description;
// untrained concept models give every object 0.5) keep only the roles they all
// agree on, so a tie broken by list order never counts as a right answer.
TaskValues TopAction(const Understanding& u);
// The value `u` gives for `role` when it answers a question about that role:
// the first atom (readings and groundings best first) whose type fits the role
// (rooms for source and goal, people for recipient, items for patient), or the
// role's argument of an action denotation ("go to the lounge" as a goal). ""
// when none, or when values tie at the top confidence.
std::string TopAnswer(const Understanding& u, Role role, const semantics::Ontology& ontology);
// The argmax of each role's B_x (∅ included) for the roles B_x mentions, left
// out where it is ∅ or tied: what the first turn's belief would name.
TaskValues BeliefArgmax(const Understanding& u);

// Role counts leave the action out: it is scored as Tally::action_right.
struct RoleCounts {
  int gold = 0;       // roles the truth fills
  int predicted = 0;  // roles the prediction fills
  int correct = 0;    // predicted and equal to the truth
  double Precision() const { return predicted ? static_cast<double>(correct) / predicted : 0; }
  double Recall() const { return gold ? static_cast<double>(correct) / gold : 0; }
  double F1() const;
  void Add(const TaskValues& truth, const TaskValues& predicted);
};

struct Tally {  // one group of items (an action type, a role, or all)
  int n = 0;
  int parsed = 0;        // any grounded reading
  int exact = 0;         // every role of the truth predicted and nothing else
  int belief_exact = 0;  // BeliefArgmax names exactly the truth's roles (none missing, none extra)
  int action_right = 0;  // commands only: the top action's type is the task's
  RoleCounts roles;
  nlohmann::json ToJson(bool command) const;  // belief_exact and action for commands
};

class CommandEvaluation {
 public:
  // One command: its task, the top action's values, the belief's argmax, and
  // whether any reading grounded.
  void AddCommand(const TaskValues& task, const TaskValues& top, const TaskValues& belief, bool parsed);
  // One role answer: the task's value for `role` and the answer's ("" none).
  void AddAnswer(Role role, const std::string& truth, const std::string& answer, bool parsed);
  // Parse + ground time of one command, milliseconds.
  void AddLatency(double ms) { latencies_ms_.push_back(ms); }

  const Tally& Commands(const std::string& action) const;  // "walk", "bring", "move" or "all"
  const Tally& Answers(const std::string& role) const;     // a role name or "all"
  double LatencyPercentile(double p) const;                 // p in [0, 1]; 0 with no latencies

  // Human-readable lines, one per action type and role plus totals.
  std::string Report() const;
  // {"commands": {"all": {...}, "walk": ...}, "answers": {...}, "latency_ms": {...}}.
  nlohmann::json ToJson() const;

 private:
  std::map<std::string, Tally> commands_;
  std::map<std::string, Tally> answers_;
  std::vector<double> latencies_ms_;
};

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_COMMAND_EVAL_H_
