#include "agent/world/tasks.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "agent/util/strings.h"

namespace gda::world {
namespace {

Status CheckValue(const std::string& role, const std::string& value, const Office& office, const ObjectSet& objects) {
  if (role == "patient") {
    if (StartsWith(value, "oidx_")) {
      auto oidx = ParseInt(value.substr(5));
      if (oidx && objects.Find(*oidx)) return Status::Ok();
    }
    return Status::InvalidArgument("patient '" + value + "' is not a known object");
  }
  if (role == "recipient") {
    if (office.FindPerson(value)) return Status::Ok();
    return Status::InvalidArgument("recipient '" + value + "' is not a known person");
  }
  if (office.FindRoom(value)) return Status::Ok();
  return Status::InvalidArgument(role + " '" + value + "' is not a known room");
}

}  // namespace

const std::map<std::string, std::vector<std::string>>& ActionRoles() {
  static const std::map<std::string, std::vector<std::string>> kRoles = {
      {"walk", {"goal"}}, {"bring", {"patient", "recipient"}}, {"move", {"patient", "source", "goal"}}};
  return kRoles;
}

const std::vector<std::string>& RolesOf(const std::string& action) {
  static const std::vector<std::string> kNone;
  auto it = ActionRoles().find(action);
  return it == ActionRoles().end() ? kNone : it->second;
}

std::string Task::ToString() const {
  std::string out = "action:" + action;
  for (const std::string& role : RolesOf(action)) {
    auto it = roles.find(role);
    out += ";" + role + ":" + (it == roles.end() ? "" : it->second);
  }
  return out;
}

Result<std::vector<Task>> LoadTasks(const std::string& path, const Office& office, const ObjectSet& objects) {
  std::ifstream in(path);
  if (!in) return Status::IoError(path + ": cannot open file");
  nlohmann::json doc = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) return Status::Corruption(path + ": not valid JSON");
  if (!doc.is_array()) return Status::Corruption(path + ": expected a JSON array of tasks");
  std::vector<Task> tasks;
  for (size_t i = 0; i < doc.size(); ++i) {
    const std::string where = path + ": task " + std::to_string(i) + ": ";
    const nlohmann::json& t = doc[i];
    if (!t.is_object() || !t.contains("action") || !t["action"].is_string())
      return Status::Corruption(where + "expected an object with a string 'action'");
    Task task;
    task.action = t["action"].get<std::string>();
    const auto& roles = RolesOf(task.action);
    if (roles.empty()) return Status::Corruption(where + "unknown action '" + task.action + "'");
    for (auto it = t.begin(); it != t.end(); ++it) {
      if (it.key() == "action") continue;
      if (std::find(roles.begin(), roles.end(), it.key()) == roles.end())
        return Status::Corruption(where + "'" + task.action + "' has no role '" + it.key() + "'");
      if (!it.value().is_string()) return Status::Corruption(where + "role '" + it.key() + "' must be a string");
      Status s = CheckValue(it.key(), it.value().get<std::string>(), office, objects);
      if (!s.ok()) return Status::Corruption(where + s.message());
      task.roles[it.key()] = it.value().get<std::string>();
    }
    for (const std::string& role : roles)
      if (!task.roles.count(role)) return Status::Corruption(where + "missing role '" + role + "'");
    tasks.push_back(std::move(task));
  }
  return tasks;
}

Result<std::vector<TaskSplit>> LoadTaskSplits(const std::string& dir, const Office& office, const ObjectSet& objects) {
  std::vector<TaskSplit> splits;
  for (const char* type : {"walking", "delivery", "relocation"}) {
    for (const char* split : {"init", "train", "test"}) {
      std::string path = dir + "/" + type + "_" + split + ".json";
      if (!std::filesystem::exists(path)) return Status::IoError(path + ": task file is missing");
      auto tasks = LoadTasks(path, office, objects);
      if (!tasks.ok()) return tasks.status();
      splits.push_back({type, split, std::move(*tasks)});
    }
  }
  return splits;
}

}  // namespace gda::world
