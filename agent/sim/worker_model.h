// A WorkerModel says how real workers answered the agent, estimated from
// stored study conversations with the drawn task as the truth: per question
// kind, how often a confirmation was answered wrongly (yes to a wrong value,
// no to a right one), a choice list got a wrong entry or none, a concept answer
// disagreed with the other workers' majority label, or a reply answered
// something else (text where yes/no, an object or a choice was asked); and how
// likely a worker was to quit at each turn reached. SimulatedWorker samples
// from it. A plain value; the file starts with a magic and a version.
#ifndef GDA_AGENT_SIM_WORKER_MODEL_H_
#define GDA_AGENT_SIM_WORKER_MODEL_H_

#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "agent/learning/recorded_dialog.h"
#include "agent/util/status.h"

namespace gda::sim {

// A share with the counts it came from (an estimate, so kept as k of n).
struct Rate {
  int k = 0;
  int n = 0;
  double Value() const { return n ? static_cast<double>(k) / n : 0.0; }
};

// What workers did when asked one kind of question ("confirm_role", ...).
struct AnswerRates {
  int asked = 0;
  Rate off_topic;        // replies of another kind than asked (typed text to a yes/no question, ...)
  Rate denied_right;     // confirmations: "no" when the value asked about was the drawn one
  Rate confirmed_wrong;  // confirmations: "yes" when it was not
  Rate wrong_entry;      // choice lists: an entry that is not the drawn value
  Rate no_entry;         // choice lists: none of them (the right one was listed: lists hold every candidate)
  Rate disagree;         // concept questions: an answer the other workers' majority label contradicts
  Rate none_when_some;   // concept_show: "none" although the majority calls a nearby object W
  Rate wrong_object;     // concept_show: an object the majority does not call W
};

// Quitting: the chance that a worker who has given `from_turn`..`to_turn`
// inputs leaves before the next one, per turn in that band.
struct QuitBand {
  int from_turn = 0;
  int to_turn = 0;  // inclusive
  Rate quit;        // k = dialogs exited at a turn in the band, n = turn positions reached in it
};

struct WorkerModel {
  static constexpr const char* kMagic = "gda-worker-model";
  static constexpr int kVersion = 1;

  std::vector<std::string> phases;  // what it was estimated from
  std::string rebuilt_by;           // the command that wrote it
  int dialogs = 0;
  std::map<std::string, AnswerRates> kinds;
  std::vector<QuitBand> quitting;

  const AnswerRates& For(const std::string& kind) const;  // all-zero rates for a kind never seen
  double QuitChance(int turns_given) const;

  nlohmann::json ToJson() const;
  // Errors: not a worker model (magic), a newer version than this build reads, a malformed field.
  static Result<WorkerModel> FromJson(const nlohmann::json& j);
  static Result<WorkerModel> Load(const std::string& path);
  Status Save(const std::string& path) const;
  std::string Table() const;  // one line per question kind, then the quitting bands
};

// Estimates the model from dialogs that ended (done or exited; init-phase
// "answered" dialogs have no clarification dialog and are skipped).
WorkerModel CalibrateWorkers(const std::vector<learning::RecordedDialog>& dialogs);

}  // namespace gda::sim

#endif  // GDA_AGENT_SIM_WORKER_MODEL_H_
