#include "server/bridge/sim_robot.h"

#include <poll.h>
#include <unistd.h>

#include <cctype>

namespace gda::bridge {

Result<std::vector<int>> ParseObjectList(const std::string& text) {
  std::vector<int> ids;
  std::string item;
  for (char c : text + ",") {
    if (c == ',' || std::isspace(static_cast<unsigned char>(c))) {
      if (item.empty()) continue;
      std::string digits = item.rfind("oidx_", 0) == 0 ? item.substr(5) : item;
      if (digits.empty() || digits.size() > 6 || digits.find_first_not_of("0123456789") != std::string::npos)
        return Status::InvalidArgument("not an object index: '" + item + "' (expected N or oidx_N)");
      ids.push_back(std::stoi(digits));
      item.clear();
    } else {
      item += c;
    }
  }
  return ids;
}

SimRobot::SimRobot(int in_fd, std::FILE* out, std::vector<int> table)
    : in_fd_(in_fd), out_(out), table_(std::move(table)) {}

void SimRobot::Say(const std::string& text) {
  std::fprintf(out_, "robot: %s\n", text.c_str());
  std::fflush(out_);
}

bool SimRobot::ReadLines(Millis timeout) {
  if (eof_) return false;
  pollfd p{in_fd_, POLLIN, 0};
  if (::poll(&p, 1, static_cast<int>(timeout.count())) <= 0) return true;
  char buf[4096];
  ssize_t n = ::read(in_fd_, buf, sizeof buf);
  if (n <= 0) {
    eof_ = true;
    if (!partial_.empty()) lines_.push_back(partial_), partial_.clear();
    return !lines_.empty();
  }
  for (ssize_t i = 0; i < n; ++i) {
    if (buf[i] == '\n') lines_.push_back(partial_), partial_.clear();
    else partial_ += buf[i];
  }
  return true;
}

std::optional<RobotEvent> SimRobot::Listen(Millis timeout) {
  if (lines_.empty() && !ReadLines(timeout) && lines_.empty()) return RobotEvent{RobotEvent::Kind::kEnd, {}, -1};
  while (!lines_.empty()) {
    std::string line = lines_.front();
    lines_.pop_front();
    if (line.rfind("/point ", 0) == 0) {
      Result<std::vector<int>> ids = ParseObjectList(line.substr(7));
      if (ids.ok() && ids->size() == 1) return RobotEvent{RobotEvent::Kind::kPointing, {}, ids->front()};
      std::fprintf(out_, "sim: /point takes one object index, e.g. /point 6\n");
      continue;
    }
    if (line.rfind("/table", 0) == 0) {
      Result<std::vector<int>> ids = ParseObjectList(line.substr(6));
      if (ids.ok()) table_ = *ids;
      else std::fprintf(out_, "sim: %s\n", ids.status().message().c_str());
      continue;
    }
    return RobotEvent{RobotEvent::Kind::kSpeech, ParseTranscript(line), -1};
  }
  if (eof_) return RobotEvent{RobotEvent::Kind::kEnd, {}, -1};
  return std::nullopt;
}

StepOutcome SimRobot::Execute(const Step& step, const RoomPoses& poses) {
  std::string where;
  if (!step.room.empty()) {
    const Pose* pose = poses.Find(step.room);
    where = " " + step.room + (pose ? " (" + std::to_string(pose->x) + ", " + std::to_string(pose->y) + ", " +
                                          std::to_string(pose->yaw) + ")"
                                    : " (no pose)");
    if (!pose) return {"failed", "no pose for room " + step.room};
  }
  std::fprintf(out_, "action: %s%s%s%s\n", ToString(step.kind), where.c_str(),
               step.object.empty() ? "" : (" " + step.object).c_str(), step.person.empty() ? "" : (" to " + step.person).c_str());
  std::fflush(out_);
  return {"succeeded", "simulated"};
}

}  // namespace gda::bridge
