// What the robot does for the agent's final task: a sequence of steps
// (navigation goals and grasp / hand-over / place requests), and the room
// poses navigation drives to (data/office/room_poses.txt). Plain values;
// RoomPoses is read-only after Load and safe to share between threads.
#ifndef GDA_SERVER_BRIDGE_ACTION_PLAN_H_
#define GDA_SERVER_BRIDGE_ACTION_PLAN_H_

#include <map>
#include <string>
#include <vector>

#include "agent/util/status.h"
#include "server/bridge/agent_turn.h"

namespace gda::bridge {

enum class StepKind { kNavigate, kGrasp, kHandOver, kPlace };

struct Step {
  StepKind kind = StepKind::kNavigate;
  std::string room;    // kNavigate: where to; kPlace: where it is put down
  std::string object;  // kGrasp, kHandOver, kPlace: "oidx_6"
  std::string person;  // kHandOver: who takes it
};

const char* ToString(StepKind kind);

// walk: go to the goal. bring: grasp the object here, go to the recipient's
// office, hand it over. move: go to the source, grasp, go to the goal, place.
// A task with a missing role or a recipient without an office is InvalidArgument.
Result<std::vector<Step>> PlanTask(const std::map<std::string, std::string>& task, const Directory& directory);

struct Pose {
  double x = 0, y = 0, yaw = 0;  // metres, metres, radians in the map frame
};

class RoomPoses {
 public:
  // Reads "room x y yaw" lines ('#' starts a comment); a bad line is
  // "path:line: what". Every room of `rooms` must have a pose, else NotFound
  // naming the missing ones.
  static Result<RoomPoses> Load(const std::string& path, const std::vector<std::string>& rooms);
  const Pose* Find(const std::string& room) const;
  // The rooms of `rooms` without a pose, comma-separated; empty when all have one.
  std::string Missing(const std::vector<std::string>& rooms) const;
  size_t size() const { return poses_.size(); }

 private:
  std::map<std::string, Pose> poses_;
};

// What the robot says about a step that did not finish: "I could not reach
// Bob's office, room thirty-five ten." `outcome` is failed, preempted or timed_out.
std::string StepFailureText(const Step& step, const std::string& outcome, const Directory& directory,
                            const std::vector<int>& table);

}  // namespace gda::bridge

#endif  // GDA_SERVER_BRIDGE_ACTION_PLAN_H_
