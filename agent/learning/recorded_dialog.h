// A RecordedDialog is one stored dialog as a researcher's tools read it (the
// worker calibration, the report, approval): who did it in which phase and
// condition, the task drawn, what the agent performed, how it ended, and every
// turn record after the opening (the shape the live agent and study imports
// both store). Plain value.
#ifndef GDA_AGENT_LEARNING_RECORDED_DIALOG_H_
#define GDA_AGENT_LEARNING_RECORDED_DIALOG_H_

#include <cstdint>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "agent/dialog/command_eval.h"

namespace gda::learning {

struct RecordedDialog {
  int64_t id = 0;             // dialogs.id
  int64_t assignment = 0;     // assignments.id
  std::string assignment_id;  // MTurk's id (or "study:..." for imports)
  std::string worker;
  std::string phase;
  std::string condition;
  int position = 0;       // order within the HIT
  std::string task_type;  // walking, delivery, relocation
  std::string status;     // pending, open, done, exited, answered
  dialog::TaskValues drawn;
  std::optional<dialog::TaskValues> performed;
  std::vector<nlohmann::json> turns;  // records of turns 1.. (worker inputs), in order

  int WorkerTurns() const { return static_cast<int>(turns.size()); }  // the opening is no turn
  bool Acted() const { return performed.has_value(); }
  bool Succeeded() const { return performed && *performed == drawn; }
};

}  // namespace gda::learning

#endif  // GDA_AGENT_LEARNING_RECORDED_DIALOG_H_
