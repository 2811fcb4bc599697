#include "agent/learning/conversation.h"

#include <cctype>
#include <set>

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

std::optional<bool> YesOrNoWord(const std::string& word) {
  static const std::set<std::string> kYes = {"yes", "y", "yeah", "yep", "yup", "ok", "okay", "correct", "right", "sure"};
  static const std::set<std::string> kNo = {"no", "n", "nope", "nah", "not", "wrong"};
  if (kYes.count(word)) return true;
  if (kNo.count(word)) return false;
  return std::nullopt;
}

namespace {

// A button's yes / no, or a typed one; nullopt for anything else ("it is a material").
std::optional<bool> YesOrNo(const nlohmann::json& input) {
  const std::string kind = input.value("kind", "");
  if (kind == "yes" || kind == "no") return kind == "yes";
  if (kind != "text" || !input.contains("text") || !input["text"].is_string()) return std::nullopt;
  std::string t;
  for (char c : input["text"].get<std::string>())
    if (std::isalpha(static_cast<unsigned char>(c))) t += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return YesOrNoWord(t);
}

}  // namespace

void AddTurn(const nlohmann::json& record, FinishedDialog* d) {
  if (!record.is_object()) return;
  auto q = record.find("question");
  auto in = record.find("input");
  if (q == record.end() || !q->is_object() || in == record.end() || !in->is_object()) return;
  if (q->value("kind", "") == "new_word_is_perceptual") {
    auto word = q->find("word");
    if (word == q->end() || !word->is_string() || word->get<std::string>().empty()) return;
    if (std::optional<bool> yes = YesOrNo(*in)) d->word_kinds.push_back({word->get<std::string>(), *yes});
    return;
  }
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
