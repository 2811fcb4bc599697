// Task instantiations a worker is shown (hits/tasks/<type>_<split>.json): an
// action with the roles it needs, e.g. bring(patient=oidx_6, recipient=h).
// Plain values; safe to share between threads once loaded.
#ifndef GDA_AGENT_WORLD_TASKS_H_
#define GDA_AGENT_WORLD_TASKS_H_

#include <map>
#include <string>
#include <vector>

#include "agent/util/status.h"
#include "agent/world/objects.h"
#include "agent/world/office.h"

namespace gda::world {

// The roles an action takes, in the order of its arguments in the ontology.
const std::vector<std::string>& RolesOf(const std::string& action);
// Every action with its roles.
const std::map<std::string, std::vector<std::string>>& ActionRoles();

struct Task {
  std::string action;                       // walk, bring, move
  std::map<std::string, std::string> roles;  // role -> constant ("goal" -> "3512")
  std::string ToString() const;             // e.g. action:walk;goal:3512
};

// Task type names: "walking", "delivery", "relocation"; split names: "init", "train", "test".
struct TaskSplit {
  std::string type;
  std::string split;
  std::vector<Task> tasks;
};

// Reads one task file, checking every role against the action and every value
// against the office and the objects. Errors name the file and the task index.
Result<std::vector<Task>> LoadTasks(const std::string& path, const Office& office, const ObjectSet& objects);

// Reads every <type>_<split>.json under `dir` (9 files in the built-in world).
Result<std::vector<TaskSplit>> LoadTaskSplits(const std::string& dir, const Office& office, const ObjectSet& objects);

}  // namespace gda::world

#endif  // GDA_AGENT_WORLD_TASKS_H_
