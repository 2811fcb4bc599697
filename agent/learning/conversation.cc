#include "agent/learning/conversation.h"

namespace gda::learning {

Result<dialog::TaskValues> TaskFromJson(const nlohmann::json& j) {
  if (!j.is_object()) return Status::InvalidArgument("a task is a JSON object");
  dialog::TaskValues task;
  for (const auto& [key, value] : j.items()) {
    if (value.is_null()) continue;
    auto role = dialog::RoleFromName(key);
    if (!role) return Status::InvalidArgument("unknown role '" + key + "' in task");
    if (!value.is_string()) return Status::InvalidArgument("task." + key + " is not a string");
    task[*role] = value.get<std::string>();
  }
  if (!task.count(dialog::Role::kAction)) return Status::InvalidArgument("task has no action");
  return task;
}

void AddTurn(const nlohmann::json& record, FinishedDialog* d) {
  if (!record.is_object()) return;
  auto q = record.find("question");
  auto in = record.find("input");
  if (q == record.end() || !q->is_object() || in == record.end() || !in->is_object()) return;
  if (in->value("kind", "") != "text") return;
  auto text_it = in->find("text");
  if (text_it == in->end() || !text_it->is_string()) return;
  const std::string text = text_it->get<std::string>();
  if (text.find_first_not_of(" \t\r\n") == std::string::npos) return;
  const std::string kind = q->value("kind", "");
  if (kind == "open_task" || kind == "rephrase_task") {
    d->commands.push_back(text);
  } else if (kind == "open_role") {
    auto role_it = q->find("role");
    if (role_it == q->end() || !role_it->is_string()) return;
    auto role = dialog::RoleFromName(role_it->get<std::string>());
    if (role && *role != dialog::Role::kAction) d->role_answers.push_back({*role, text});
  }
}

}  // namespace gda::learning
