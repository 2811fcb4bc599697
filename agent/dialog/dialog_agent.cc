#include "agent/dialog/dialog_agent.h"

#include <algorithm>

#include "agent/dialog/task_dialog.h"

namespace gda::dialog {

DialogAgent::DialogAgent(std::unique_ptr<AgentModel> model, std::string id) : model_(std::move(model)), id_(std::move(id)) {}

Result<std::unique_ptr<Dialog>> DialogAgent::StartDialog(const DialogContext& context) const {
  for (int oidx : context.nearby)
    if (!model_->world().objects().Find(oidx))
      return Status::InvalidArgument("nearby object " + std::to_string(oidx) + " does not exist");
  return std::unique_ptr<Dialog>(std::make_unique<TaskDialog>(model_.get(), context));
}

Result<std::unique_ptr<Dialog>> DialogAgent::RestoreDialog(const nlohmann::json& state) const {
  auto d = TaskDialog::Restore(model_.get(), state);
  if (!d.ok()) return d.status();
  return std::unique_ptr<Dialog>(std::move(*d));
}

}  // namespace gda::dialog
