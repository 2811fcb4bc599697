// A Simulation runs whole dialogs between an agent and simulated workers, one
// per study command, and tallies the paper's Table II figures per task type:
// success rate, clarification questions in successful dialogs, perception
// questions and turns, with 95 % intervals on success. Deterministic for a seed.
#ifndef GDA_AGENT_SIM_SIMULATION_H_
#define GDA_AGENT_SIM_SIMULATION_H_

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agent/dialog/agent_model.h"
#include "agent/sim/study_command.h"
#include "agent/sim/worker_model.h"

namespace gda::sim {

struct DialogOutcome {
  std::string type;  // walking, delivery, relocation
  bool success = false;
  bool gave_up = false;
  int clarification_questions = 0;  // task and new-word questions after the opening one
  int perception_questions = 0;     // concept questions about nearby objects
  int turns = 0;                    // worker inputs
  std::string performed;            // the action the agent performed ("" if none)
  std::vector<double> turn_millis;  // agent time per turn
  std::string transcript;           // "agent: ..." / "worker: ..." lines
};

struct SimulationReport {
  std::vector<DialogOutcome> dialogs;
  // Per task type and "all": dialogs, acted (ended with an action), abandoned (the worker
  // quit), success (among acted dialogs, as `gda report` counts) with its 95 % Wilson
  // interval success_low/success_high, success_rate (of all dialogs), clarification_questions
  // (mean over successful dialogs), perception_questions (mean), turns (mean).
  nlohmann::json Summary() const;
  std::string Table() const;  // human-readable lines
};

struct SimulationOptions {
  std::vector<int> nearby = {10, 3, 27, 7, 18, 2, 20, 17};  // fold0's training objects
  uint64_t seed = 1;
  const WorkerModel* worker_model = nullptr;  // nullptr: the truthful oracle; borrowed
  int wrong_noes = 0;  // per dialog, confirmations of a right value the worker first answers "no"
};

// Runs one dialog per command with the agent in `model`.
SimulationReport Simulate(const dialog::AgentModel& model, const std::vector<StudyCommand>& commands,
                          const SimulationOptions& options);

}  // namespace gda::sim

#endif  // GDA_AGENT_SIM_SIMULATION_H_
