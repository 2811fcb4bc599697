// A StudyCommand is one finished dialog of the original studies, as a line of
// commands-train.jsonl: the task the worker was shown, their first command,
// the rephrasings and role answers they gave. Plain value.
#ifndef GDA_AGENT_SIM_STUDY_COMMAND_H_
#define GDA_AGENT_SIM_STUDY_COMMAND_H_

#include <string>
#include <utility>
#include <vector>

#include "agent/util/status.h"
#include "agent/world/tasks.h"

namespace gda::sim {

struct StudyCommand {
  std::string source;  // e.g. icra2019/fold0/train
  std::string uid;
  world::Task task;
  std::string command;
  std::vector<std::string> rephrasings;
  std::vector<std::pair<std::string, std::string>> role_answers;  // (role, utterance), in order
  bool agent_outcome_correct = false;
};

// Reads a .jsonl file of commands; a malformed line gives "path:line: what is wrong".
Result<std::vector<StudyCommand>> LoadStudyCommands(const std::string& path);

// The task type a command belongs to: "walking", "delivery" or "relocation".
std::string TaskType(const world::Task& task);

}  // namespace gda::sim

#endif  // GDA_AGENT_SIM_STUDY_COMMAND_H_
