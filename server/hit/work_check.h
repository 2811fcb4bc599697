// CheckWork decides whether a HIT's dialogs earn a completion code, and says
// per task what was done. A task counts when its dialog reached an action,
// when an init task was answered, or when it had at least
// WorkRule::min_on_task_turns worker turns on task: an answer of the kind the
// agent asked for (yes/no, an object, a choice; "none of them" never counts),
// or text the agent understood (its turn record holds a grounded reading, a
// yes/no or a perceptual word). Every task must count.
// Pure functions over stored rows (or their tallies); thread-safe.
#ifndef GDA_SERVER_HIT_WORK_CHECK_H_
#define GDA_SERVER_HIT_WORK_CHECK_H_

#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "server/store/hit_tables.h"

namespace gda::hit {

struct WorkRule {
  int min_on_task_turns = 5;  // for a task whose dialog reached no action (gda serve --min-on-task-turns)
};

struct TaskWork {
  int position = 0;
  std::string task_type, status;
  int worker_turns = 0, on_task_turns = 0;
  nlohmann::json action;        // the action the agent performed, or null
  bool action_matches = false;  // it is the task the worker was shown
  bool counts = false;
};

struct WorkReport {
  std::vector<TaskWork> tasks;
  bool earns_code = false;
  // {"earns_code", "rule": {...}, "tasks": [{position, task_type, status, worker_turns,
  //  on_task_turns, action, action_matches, counts}]}
  nlohmann::json ToJson(const WorkRule& rule) const;
};

// What CheckWork reads of one dialog's stored turns, gathered turn by turn:
// HitService keeps one per dialog as its turns commit, so that the survey
// need not read the turns back.
struct DialogTally {
  int worker_turns = 0, on_task_turns = 0;
  nlohmann::json action;  // the action of the last stored output that has one, or null
  // Adds the dialog's next stored turn: `turn` (0 is the agent's opening, with
  // no input), its input, the output before it (ignored for the opening), its
  // output and record (whole or as stored: IsOnTask reads only what the stored form keeps).
  // `text_understood`: what the record's understanding would say of a text
  // input (UnderstandingRecord::MadeSomethingOf), for a record without it.
  void Add(int turn, const nlohmann::json& input, const nlohmann::json& previous_output, const nlohmann::json& output,
           const nlohmann::json& record, std::optional<bool> text_understood = std::nullopt);
};

// `turns[i]` are the stored turns of `dialogs[i]`, in order, records included
// (whole or as stored: IsOnTask reads only what the stored form keeps).
WorkReport CheckWork(const WorkRule& rule, const std::vector<store::DialogRow>& dialogs,
                     const std::vector<std::vector<store::TurnRow>>& turns);
// The same from each dialog's tally of its stored turns (`tallies[i]` of `dialogs[i]`).
WorkReport CheckTalliedWork(const WorkRule& rule, const std::vector<store::DialogRow>& dialogs,
                            const std::vector<DialogTally>& tallies);

// The stored turns of each of `dialogs`, in order, records as stored
// (store::LoadTurnsWithStoredRecords).
Result<std::vector<std::vector<store::TurnRow>>> LoadAllTurns(store::Database& db,
                                                             const std::vector<store::DialogRow>& dialogs);

// True when a worker input answered the output before it in the way it asked.
bool IsOnTask(const nlohmann::json& input, const nlohmann::json& previous_output, const nlohmann::json& record,
              std::optional<bool> text_understood = std::nullopt);

}  // namespace gda::hit

#endif  // GDA_SERVER_HIT_WORK_CHECK_H_
