// The robot as a terminal, for a demo without ROS (--sim): what the robot
// says goes to stdout as "robot: ...", each stdin line is something heard;
// "/point N" points at object N, "/table 3,6,12" sets the table's objects.
// Steps are logged ("action: navigate 3510 x y yaw") and succeed at once, as
// there is no robot to fail. End of input ends the session. One thread.
#ifndef GDA_SERVER_BRIDGE_SIM_ROBOT_H_
#define GDA_SERVER_BRIDGE_SIM_ROBOT_H_

#include <cstdio>
#include <deque>
#include <string>
#include <vector>

#include "server/bridge/links.h"

namespace gda::bridge {

class SimRobot : public Robot {
 public:
  // Reads `in_fd`, writes `out`; `table` is the starting list of objects.
  SimRobot(int in_fd, std::FILE* out, std::vector<int> table);
  void Say(const std::string& text) override;
  std::optional<RobotEvent> Listen(Millis timeout) override;
  std::vector<int> TableObjects() override { return table_; }
  StepOutcome Execute(const Step& step, const RoomPoses& poses) override;

 private:
  bool ReadLines(Millis timeout);  // false at end of input

  int in_fd_;
  std::FILE* out_;
  std::vector<int> table_;
  std::string partial_;
  std::deque<std::string> lines_;
  bool eof_ = false;
};

// "3,6,12" or "oidx_3 oidx_6" -> {3, 6, 12}; InvalidArgument naming a bad entry.
Result<std::vector<int>> ParseObjectList(const std::string& text);

}  // namespace gda::bridge

#endif  // GDA_SERVER_BRIDGE_SIM_ROBOT_H_
