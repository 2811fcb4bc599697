#include "agent/sim/study_command.h"

#include <fstream>
#include <nlohmann/json.hpp>

namespace gda::sim {

std::string TaskType(const world::Task& task) {
  if (task.action == "walk") return "walking";
  if (task.action == "bring") return "delivery";
  return "relocation";
}

Result<std::vector<StudyCommand>> LoadStudyCommands(const std::string& path) {
  std::ifstream in(path);
  if (!in) return Status::IoError(path + ": cannot open file");
  std::vector<StudyCommand> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    nlohmann::json j = nlohmann::json::parse(line, nullptr, false);
    if (j.is_discarded() || !j.is_object()) return Status::AtLine(path, n, "not a JSON object");
    try {
      StudyCommand c;
      c.source = j.value("source", "");
      c.uid = j.value("uid", "");
      const auto& task = j.at("task");
      c.task.action = task.at("action").get<std::string>();
      for (const std::string& role : world::RolesOf(c.task.action)) {
        if (!task.contains(role)) return Status::AtLine(path, n, "task lacks role '" + role + "'");
        c.task.roles[role] = task.at(role).get<std::string>();
      }
      if (world::RolesOf(c.task.action).empty()) return Status::AtLine(path, n, "unknown action '" + c.task.action + "'");
      c.command = j.at("command").get<std::string>();
      c.rephrasings = j.value("rephrasings", std::vector<std::string>{});
      for (const auto& ra : j.value("role_answers", nlohmann::json::array()))
        c.role_answers.push_back({ra.at("role").get<std::string>(), ra.at("utterance").get<std::string>()});
      c.agent_outcome_correct = j.value("agent_outcome_correct", false);
      out.push_back(std::move(c));
    } catch (const nlohmann::json::exception& e) {
      return Status::AtLine(path, n, e.what());
    }
  }
  return out;
}

}  // namespace gda::sim
