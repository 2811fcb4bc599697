// DialogAgent is the Agent behind the transport-free API: it owns one loaded
// AgentModel (a snapshot) and starts or restores TaskDialogs on it. Safe to
// share between threads; each dialog is used by one thread at a time.
#ifndef GDA_AGENT_DIALOG_DIALOG_AGENT_H_
#define GDA_AGENT_DIALOG_DIALOG_AGENT_H_

#include <memory>
#include <string>

#include "agent/dialog/agent_model.h"
#include "agent/dialog/dialog.h"

namespace gda::dialog {

class DialogAgent : public Agent {
 public:
  // `id` names the agent in sessions (the snapshot's content id, or "seed").
  DialogAgent(std::unique_ptr<AgentModel> model, std::string id);

  std::string snapshot_id() const override { return id_; }
  Result<std::unique_ptr<Dialog>> StartDialog(const DialogContext& context) const override;
  Result<std::unique_ptr<Dialog>> RestoreDialog(const nlohmann::json& state) const override;
  const AgentModel& model() const { return *model_; }

 private:
  std::unique_ptr<AgentModel> model_;
  std::string id_;
};

}  // namespace gda::dialog

#endif  // GDA_AGENT_DIALOG_DIALOG_AGENT_H_
