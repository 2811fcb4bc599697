#include "server/bridge/action_plan.h"

#include <fstream>
#include <sstream>

#include "server/bridge/speech_text.h"

namespace gda::bridge {
namespace {

Status Need(const std::map<std::string, std::string>& task, const char* role, std::string* value) {
  auto it = task.find(role);
  if (it == task.end() || it->second.empty())
    return Status::InvalidArgument(std::string("the task has no ") + role);
  *value = it->second;
  return Status::Ok();
}

}  // namespace

const char* ToString(StepKind kind) {
  switch (kind) {
    case StepKind::kNavigate: return "navigate";
    case StepKind::kGrasp: return "grasp";
    case StepKind::kHandOver: return "hand_over";
    case StepKind::kPlace: return "place";
  }
  return "?";
}

Result<std::vector<Step>> PlanTask(const std::map<std::string, std::string>& task, const Directory& directory) {
  std::string action, patient, recipient, source, goal;
  if (Status s = Need(task, "action", &action); !s.ok()) return s;
  if (action == "walk") {
    if (Status s = Need(task, "goal", &goal); !s.ok()) return s;
    return std::vector<Step>{{StepKind::kNavigate, goal, "", ""}};
  }
  if (action == "bring") {
    if (Status s = Need(task, "patient", &patient); !s.ok()) return s;
    if (Status s = Need(task, "recipient", &recipient); !s.ok()) return s;
    const Person* person = directory.FindPerson(recipient);
    if (!person || person->office.empty())
      return Status::InvalidArgument("the recipient '" + recipient + "' has no office to deliver to");
    return std::vector<Step>{{StepKind::kGrasp, "", patient, ""},
                             {StepKind::kNavigate, person->office, "", ""},
                             {StepKind::kHandOver, "", patient, recipient}};
  }
  if (action == "move") {
    if (Status s = Need(task, "patient", &patient); !s.ok()) return s;
    if (Status s = Need(task, "source", &source); !s.ok()) return s;
    if (Status s = Need(task, "goal", &goal); !s.ok()) return s;
    return std::vector<Step>{{StepKind::kNavigate, source, "", ""},
                             {StepKind::kGrasp, source, patient, ""},
                             {StepKind::kNavigate, goal, "", ""},
                             {StepKind::kPlace, goal, patient, ""}};
  }
  return Status::InvalidArgument("unknown action '" + action + "'");
}

Result<RoomPoses> RoomPoses::Load(const std::string& path, const std::vector<std::string>& rooms) {
  std::ifstream in(path);
  if (!in) return Status::IoError(path + ": cannot open the room poses file");
  RoomPoses poses;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (size_t hash = line.find('#'); hash != std::string::npos) line.resize(hash);
    std::istringstream fields(line);
    std::string room, extra;
    Pose pose;
    if (!(fields >> room)) continue;
    if (!(fields >> pose.x >> pose.y >> pose.yaw) || (fields >> extra))
      return Status::AtLine(path, n, "expected 'room x y yaw' (metres, metres, radians)");
    if (!poses.poses_.emplace(room, pose).second) return Status::AtLine(path, n, "room " + room + " listed twice");
  }
  const std::string missing = poses.Missing(rooms);
  if (!missing.empty()) return Status::NotFound(path + ": no pose for room(s) " + missing);
  return poses;
}

std::string RoomPoses::Missing(const std::vector<std::string>& rooms) const {
  std::string missing;
  for (const std::string& r : rooms)
    if (!poses_.count(r)) missing += (missing.empty() ? "" : ", ") + r;
  return missing;
}

const Pose* RoomPoses::Find(const std::string& room) const {
  auto it = poses_.find(room);
  return it == poses_.end() ? nullptr : &it->second;
}

std::string StepFailureText(const Step& step, const std::string& outcome, const Directory& directory,
                            const std::vector<int>& table) {
  std::string what;
  switch (step.kind) {
    case StepKind::kNavigate: what = "reach " + SpokenReferent(step.room, directory, table); break;
    case StepKind::kGrasp: what = "pick up " + SpokenReferent(step.object, directory, table); break;
    case StepKind::kHandOver:
      what = "hand " + SpokenReferent(step.object, directory, table) + " to " +
             SpokenReferent(step.person, directory, table);
      break;
    case StepKind::kPlace: what = "put down " + SpokenReferent(step.object, directory, table); break;
  }
  if (outcome == "timed_out") return "I could not " + what + " in time, so I stopped.";
  if (outcome == "preempted") return "I was stopped before I could " + what + ".";
  return "I could not " + what + ".";
}

}  // namespace gda::bridge
