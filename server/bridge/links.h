// The bridge's two seams. ServerLink is the WebSocket to `gda serve` (one
// implementation over Beast, ws_link.cc; an in-memory one in the tests).
// Robot is the robot's side: speech out, speech and pointing in, the table's
// objects, and carrying out one step (ROS in ros_robot.cc, stdin/stdout in
// sim_robot.cc). Both are used from one thread, the session's.
#ifndef GDA_SERVER_BRIDGE_LINKS_H_
#define GDA_SERVER_BRIDGE_LINKS_H_

#include <chrono>
#include <optional>
#include <string>
#include <vector>

#include "agent/util/status.h"
#include "server/bridge/action_plan.h"
#include "server/bridge/spoken_input.h"

namespace gda::bridge {

using Millis = std::chrono::milliseconds;

class ServerLink {
 public:
  virtual ~ServerLink() = default;
  // Opens a new connection (closing any old one); IoError when it cannot.
  virtual Status Connect() = 0;
  virtual Status Send(const std::string& text) = 0;
  // The next message; NotFound when none came within `timeout`, IoError when
  // the connection is gone.
  virtual Result<std::string> Receive(Millis timeout) = 0;
  // GET /api/world over HTTP: the office directory as JSON text.
  virtual Result<std::string> FetchWorld() = 0;
};

struct RobotEvent {
  enum class Kind { kSpeech, kPointing, kEnd };  // kEnd: no more input will come (stdin closed, shutdown)
  Kind kind = Kind::kSpeech;
  Heard heard;
  int oidx = -1;
  std::chrono::steady_clock::time_point received{};  // when the robot side got it
};

struct StepOutcome {
  std::string result = "succeeded";  // succeeded, failed, preempted, timed_out
  std::string detail;
  bool ok() const { return result == "succeeded"; }
};

class Robot {
 public:
  virtual ~Robot() = default;
  virtual void Say(const std::string& text) = 0;
  // The next speech or pointing event; nullopt when none came within `timeout`.
  virtual std::optional<RobotEvent> Listen(Millis timeout) = 0;
  // Object indices on the table in front of the robot, in their order (may be empty).
  virtual std::vector<int> TableObjects() = 0;
  // Carries out one step and waits for it, at most its timeout.
  virtual StepOutcome Execute(const Step& step, const RoomPoses& poses) = 0;
};

}  // namespace gda::bridge

#endif  // GDA_SERVER_BRIDGE_LINKS_H_
