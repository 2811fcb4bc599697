// A SimulatedWorker pursues one study command's task the way the paper's
// workers did, made repeatable: it opens with the command (then its
// rephrasings), answers a role question with that role's recorded answers in
// order and then with a name from the world, answers confirmations
// truthfully, answers concept questions about nearby objects from the
// annotations, picks the right entry of a choice list, and gives up after 30
// turns. With a WorkerModel it errs as real workers did: it quits at each turn
// with the model's chance, answers a yes/no, object or choice question with its
// command instead at the off-topic rate, denies right values and confirms wrong
// ones, picks a wrong entry or none, and contradicts the annotations at the
// rates calibrated per question kind. Deterministic for a seed; borrows the
// world, the annotations and the model.
#ifndef GDA_AGENT_SIM_SIMULATED_WORKER_H_
#define GDA_AGENT_SIM_SIMULATED_WORKER_H_

#include <map>
#include <optional>
#include <random>
#include <string>

#include "agent/dialog/dialog_io.h"
#include "agent/sim/study_command.h"
#include "agent/sim/worker_model.h"
#include "agent/world/world.h"

namespace gda::sim {

class SimulatedWorker {
 public:
  static constexpr int kPatienceTurns = 30;  // workers could leave for the survey after 30 turns

  // `model` nullptr: the oracle, which never errs and never quits before kPatienceTurns.
  SimulatedWorker(const world::World* world, StudyCommand command, const WorkerModel* model = nullptr,
                  uint64_t seed = 0);

  // The reply to the agent's output; nullopt when the worker gives up.
  std::optional<dialog::DialogInput> Reply(const dialog::DialogOutput& out);
  int turns() const { return turns_; }
  // A hurried worker's slip: the first `n` confirmations whose value is right
  // are answered "no" (then truthfully). 0 by default.
  void set_wrong_noes(int n) { wrong_noes_ = n; }

 private:
  std::string NameFor(const std::string& role) const;  // a name from the world for the task's value
  std::string NextRoleAnswer(const std::string& role);
  std::optional<bool> Label(const std::string& word, int oidx) const;
  bool ConfirmsTheTask(const dialog::QuestionInfo& q) const;  // a confirm_role/confirm_task names the truth
  bool Chance(double p);  // true with probability p (false for the oracle)
  dialog::DialogInput TruthfulReply(const dialog::DialogOutput& out);
  dialog::DialogInput Err(const dialog::DialogOutput& out, dialog::DialogInput truthful);

  const world::World* world_;
  StudyCommand command_;
  const WorkerModel* model_;
  std::mt19937_64 rng_;
  int turns_ = 0;
  int wrong_noes_ = 0;
  size_t rephrasings_used_ = 0;
  std::map<std::string, size_t> answers_used_;  // role -> role_answers given so far
  std::map<std::pair<int, std::string>, bool> labels_;  // annotations: (oidx, word) -> applies
};

}  // namespace gda::sim

#endif  // GDA_AGENT_SIM_SIMULATED_WORKER_H_
