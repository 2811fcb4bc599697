// The robot through ROS 1 (roscpp, no catkin). Speech in on ~transcript and
// speech out on ~say (std_msgs/String); the table's objects from the
// ~table_objects parameter or topic ("3,6,12"); pointing on ~pointed ("6" or
// "oidx_6"); navigation as move_base goals through actionlib; grasp, hand-over
// and place requests on ~grasp_request, ~hand_over_request, ~place_request
// (JSON {"id", "object", "room", "person"}) answered on ~manipulation_result
// ({"id", "ok", "detail"}). A spinner thread fills a queue the session reads.
// When the master goes away the dialog goes on over the connections already
// made; when it is back, the node registers all its topics with it again
// and creates those without a live connection anew.
#ifndef GDA_SERVER_BRIDGE_ROS_ROBOT_H_
#define GDA_SERVER_BRIDGE_ROS_ROBOT_H_

#include <memory>
#include <string>

#include "server/bridge/links.h"

namespace gda::bridge {

struct RosOptions {
  std::string node_name = "gda_robot_bridge";
  std::string move_base = "move_base";  // the action server's name
  std::string frame = "map";
  double navigation_timeout_s = 120;    // per move_base goal
  double manipulation_timeout_s = 60;   // per grasp / hand-over / place request
  double master_check_s = 1;            // how often the master is looked for
  std::string latency_log;              // append ms from each transcript received to the speech published in answer
};

// ros::init with `argc/argv` (ROS remappings are taken out of them), then the
// node. Returns nullptr and says why when ROS cannot start.
std::unique_ptr<Robot> MakeRosRobot(int& argc, char** argv, const RosOptions& options, std::string* error);

}  // namespace gda::bridge

#endif  // GDA_SERVER_BRIDGE_ROS_ROBOT_H_
