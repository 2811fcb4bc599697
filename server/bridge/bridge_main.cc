// gda-robot-bridge: a robot (ROS 1, or a terminal with --sim) as a client of
// `gda serve` over the WebSocket protocol (server/http/PROTOCOL.md).
#include <spdlog/sinks/stdout_color_sinks.h>
#include <spdlog/spdlog.h>
#include <unistd.h>

#include <chrono>
#include <fstream>
#include <iostream>
#include <random>

#include "server/bridge/espeak_robot.h"
#include "server/bridge/session.h"
#include "server/bridge/sim_robot.h"
#include "server/bridge/ws_link.h"
#include "server/cli/flags.h"
#ifdef GDA_BRIDGE_WITH_ROS
#include "server/bridge/ros_robot.h"
#endif

namespace {

using namespace gda;
using namespace gda::bridge;

// A fresh assignment id in MTurk's shape (upper-case letters and digits).
std::string NewAssignmentId() {
  std::random_device rd;
  std::string id = "ROBOT";
  for (int i = 0; i < 15; ++i) id += "0123456789ABCDEF"[rd() % 16];
  return id;
}

// Peak resident set in MiB from /proc/self/status (VmHWM), or -1.
double PeakRssMiB() {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("VmHWM:", 0) == 0) return std::stod(line.substr(6)) / 1024.0;
  return -1;
}

}  // namespace

int main(int argc, char** argv) {
  auto log = spdlog::stderr_color_mt("bridge");
  spdlog::set_default_logger(log);
  bool sim = false;
  std::string server = "127.0.0.1:8080", tts = "none", poses_path = std::string(GDA_SOURCE_DIR) + "/data/office/room_poses.txt";
  std::string table_text, worker_id = "ROBOTBRIDGE0001", hit_id = "ROBOTHIT0000001";
  SessionConfig config;
  std::string move_base = "move_base", node_name = "gda_robot_bridge";
  double nav_timeout = 120, manip_timeout = 60;
  std::string latency_log;
#ifdef GDA_BRIDGE_WITH_ROS
  const bool have_ros = true;
#else
  const bool have_ros = false;
#endif
  cli::FlagSet flags("gda-robot-bridge [--server HOST:PORT] [--sim] [--tts none|espeak] [flags]",
                     std::string("Connects a robot to gda serve over its WebSocket protocol: speech in and out, the "
                                 "table's objects, pointing, and the agent's final task as move_base goals and "
                                 "grasp / hand-over / place requests. ROS topics, relative to the node: ~transcript, "
                                 "~say, ~pointed, ~table_objects, ~grasp_request, ~hand_over_request, ~place_request, "
                                 "~manipulation_result. This build ") +
                         (have_ros ? "has ROS." : "has no ROS (only --sim works)."));
  flags.Add("server", &server, "HOST:PORT of gda serve");
  flags.Add("sim", &sim, "no ROS: stdin is what the robot hears (/point N, /table 3,6,12), stdout what it says; actions are logged");
  flags.Add("tts", &tts, "none, or espeak: also speak through espeak-ng");
  flags.Add("room-poses", &poses_path, "room poses file, 'room x y yaw' per line (data/office/room_poses.txt)");
  flags.Add("table", &table_text, "object indices on the table, e.g. 3,6,12 (ROS: also ~table_objects)");
  flags.Add("mode", &config.mode, "hello's mode: mturk, or pilot (needs gda serve --pilot)");
  flags.Add("assignment-id", &config.assignment_id, "resume this assignment (default: a new ROBOT... id)");
  flags.Add("worker-id", &worker_id, "the worker id the robot's sessions are stored under");
  flags.Add("hit-id", &hit_id, "the HIT id sent in hello");
  flags.Add("phase", &config.phase, "phase to join (default: the server's open phase)");
  flags.Add("min-confidence", &config.min_confidence, "transcripts with a lower confidence (0..1) are re-asked");
  flags.Add("action-log", &config.action_log, "append every carried-out task and its steps' results here (JSONL)");
  flags.Add("move-base", &move_base, "ROS: the move_base action server's name");
  flags.Add("node-name", &node_name, "ROS: this node's name");
  flags.Add("navigation-timeout", &nav_timeout, "ROS: seconds one move_base goal may take");
  flags.Add("manipulation-timeout", &manip_timeout, "ROS: seconds a grasp / hand-over / place request may take");
  flags.Add("latency-log", &latency_log, "ROS: append the ms from each transcript received to the speech published in answer (benchmarks)");
  // ROS remappings (__name:=x, ~transcript:=/asr/text) are for ros::init, not for our flags.
  std::vector<std::string> args;
  for (int i = 1; i < argc; ++i)
    if (std::string(argv[i]).find(":=") == std::string::npos) args.push_back(argv[i]);
  if (Status s = flags.Parse(args); !s.ok()) {
    std::cerr << "gda-robot-bridge: " << s.message() << "\n(see gda-robot-bridge --help)\n";
    return 2;
  }
  if (flags.help_requested()) {
    std::cout << flags.Help();
    return 0;
  }
  if (!flags.log_level().empty()) spdlog::set_level(spdlog::level::from_str(flags.log_level()));
  if (tts != "none" && tts != "espeak") {
    std::cerr << "gda-robot-bridge: --tts must be none or espeak, got '" << tts << "'\n";
    return 2;
  }
  if (config.mode != "mturk" && config.mode != "pilot") {
    std::cerr << "gda-robot-bridge: --mode must be mturk or pilot, got '" << config.mode << "'\n";
    return 2;
  }
  std::string host, port;
  if (Status s = SplitHostPort(server, &host, &port); !s.ok()) {
    std::cerr << "gda-robot-bridge: " << s.message() << "\n";
    return 2;
  }
  Result<std::vector<int>> table = ParseObjectList(table_text);
  if (!table.ok()) {
    std::cerr << "gda-robot-bridge: --table: " << table.status().message() << "\n";
    return 2;
  }
  if (!sim && !have_ros) {
    std::cerr << "gda-robot-bridge: this build has no ROS (pkg-config found no roscpp); use --sim\n";
    return 2;
  }
  if (config.assignment_id.empty()) config.assignment_id = NewAssignmentId();
  config.worker_id = worker_id;
  config.hit_id = hit_id;

  std::unique_ptr<Robot> robot;
  if (sim) {
    robot = std::make_unique<SimRobot>(STDIN_FILENO, stdout, *table);
  } else {
#ifdef GDA_BRIDGE_WITH_ROS
    RosOptions ros;
    ros.node_name = node_name;
    ros.move_base = move_base;
    ros.navigation_timeout_s = nav_timeout;
    ros.manipulation_timeout_s = manip_timeout;
    ros.latency_log = latency_log;
    std::string error;
    robot = MakeRosRobot(argc, argv, ros, &error);
    if (!robot) {
      std::cerr << "gda-robot-bridge: ROS: " << error << "\n";
      return 1;
    }
#endif
  }
  std::unique_ptr<EspeakRobot> speaking;
  Robot* active = robot.get();
  if (tts == "espeak") {
    speaking = std::make_unique<EspeakRobot>(*robot);
    active = speaking.get();
  }

  WsLink link(server);
  // The poses are checked against the server's rooms once the directory is known.
  Result<RoomPoses> poses = RoomPoses::Load(poses_path, {});
  if (!poses.ok()) {
    std::cerr << "gda-robot-bridge: " << poses.status().message() << "\n";
    return 2;
  }
  spdlog::info("bridge: assignment {} on {} ({} room poses)", config.assignment_id, server, poses->size());
  BridgeSession session(config, link, *active, *poses);
  Status s = session.Run();
  spdlog::info("bridge: peak RSS {:.1f} MiB, {} reconnects", PeakRssMiB(), session.reconnects());
  if (!s.ok()) {
    std::cerr << "gda-robot-bridge: " << s.message() << "\n";
    return 1;
  }
  return 0;
}
