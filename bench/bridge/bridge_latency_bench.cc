// Prints the robot bridge's latency from a transcript received to the speech
// it publishes in answer (p50, p99, max), against a real `gda serve` on
// loopback with the real Initial agent, and the share of it that is the
// server's answer to `say`. The bridge core runs as in gda-robot-bridge (the
// Beast WebSocket link, the session); the robot is in-process, so ROS's own
// publish/subscribe hop is not in the figure.
// usage: gda_bridge_bench GDA_BINARY [ASSIGNMENTS (default 10)]
#include <fcntl.h>
#include <spawn.h>
#include <csignal>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <regex>
#include <sstream>
#include <thread>

#include "server/bridge/session.h"
#include "server/bridge/ws_link.h"

extern char** environ;

namespace {

using namespace gda::bridge;
using Clock = std::chrono::steady_clock;

bool Has(const std::string& s, const char* p) { return s.find(p) != std::string::npos; }

// A person who wants the robot to go to Bob's office, answering what they hear.
class TimedRobot : public Robot {
 public:
  std::vector<double> latencies_ms;
  void Say(const std::string& text) override {
    if (heard_at_) latencies_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - *heard_at_).count());
    heard_at_.reset();
    std::string t = text;
    for (char& c : t) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (Has(t, "the choices are")) next_ = Has(t, "bob's office") ? "bob's office" : "the first one";
    else if (Has(t, "among these nearby objects") || Has(t, "please show me one")) next_ = "none of them";
    else if (Has(t, "would you use") || Has(t, "heard the word") || Has(t, "same thing")) next_ = "no";
    else if (Has(t, "what should i do") || Has(t, "tell me what to do") || Has(t, "what kind of task")) next_ = "go to bob's office";
    else if (Has(t, "where should i go") || Has(t, "which room")) next_ = "bob's office";
    else if (Has(t, "you want me to")) next_ = Has(t, "go to bob's office") || Has(t, "go somewhere") ? "yes" : "no";
    else if (Has(t, "who should i") || Has(t, "what should i")) next_ = "none of them";
  }
  std::optional<RobotEvent> Listen(Millis) override {
    if (next_.empty()) return RobotEvent{RobotEvent::Kind::kEnd, {}, -1};
    RobotEvent e{RobotEvent::Kind::kSpeech, {next_, 1.0}, -1};
    next_.clear();
    heard_at_ = Clock::now();
    return e;
  }
  std::vector<int> TableObjects() override { return {3, 7, 18}; }
  StepOutcome Execute(const Step&, const RoomPoses&) override { return {"succeeded", ""}; }

 private:
  std::optional<Clock::time_point> heard_at_;
  std::string next_;
};

// The server's part: from sending `say` to its `agent` answer.
class TimedLink : public ServerLink {
 public:
  explicit TimedLink(ServerLink& inner) : inner_(inner) {}
  std::vector<double> server_ms;
  gda::Status Connect() override { return inner_.Connect(); }
  gda::Status Send(const std::string& text) override {
    if (text.find("\"type\":\"say\"") != std::string::npos) sent_ = Clock::now();
    return inner_.Send(text);
  }
  gda::Result<std::string> Receive(Millis timeout) override {
    auto r = inner_.Receive(timeout);
    if (r.ok() && sent_ && r->find("\"type\":\"agent\"") != std::string::npos) {
      server_ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - *sent_).count());
      sent_.reset();
    }
    return r;
  }
  gda::Result<std::string> FetchWorld() override { return inner_.FetchWorld(); }

 private:
  ServerLink& inner_;
  std::optional<Clock::time_point> sent_;
};

int Run(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  pid_t pid;
  if (posix_spawn(&pid, argv[0], nullptr, nullptr, argv.data(), environ) != 0) return -1;
  int status = 0;
  waitpid(pid, &status, 0);
  return WEXITSTATUS(status);
}

double Percentile(std::vector<double> v, double p) {
  std::sort(v.begin(), v.end());
  return v.empty() ? 0 : v[std::min(v.size() - 1, static_cast<size_t>(p * (v.size() - 1) + 0.5))];
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) {
    std::cerr << "usage: gda_bridge_bench GDA_BINARY [ASSIGNMENTS]\n";
    return 2;
  }
  const std::string gda = argv[1];
  const int assignments = argc > 2 ? std::stoi(argv[2]) : 10;
  char dir_template[] = "/tmp/gda-bridge-bench-XXXXXX";
  const std::string dir = mkdtemp(dir_template);
  const std::string data = dir + "/var", log = dir + "/serve.log";
  if (Run({gda, "phase", "create", "bench", "--shape", "paper", "--nearby", "3,7,18", "--data-dir", data}) != 0 ||
      Run({gda, "phase", "open", "bench", "--data-dir", data}) != 0) {
    std::cerr << "gda phase create/open failed\n";
    return 1;
  }
  pid_t server;
  std::vector<std::string> serve = {gda, "serve", "--port", "0", "--data-dir", data, "--log-level", "warn"};
  std::vector<char*> sargv;
  for (std::string& a : serve) sargv.push_back(a.data());
  sargv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, 1, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, 1, 2);
  posix_spawn(&server, gda.c_str(), &fa, nullptr, sargv.data(), environ);
  std::string host;
  for (int i = 0; i < 300 && host.empty(); ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
    std::ifstream in(log);
    std::stringstream ss;
    ss << in.rdbuf();
    std::smatch m;
    const std::string text = ss.str();
    if (std::regex_search(text, m, std::regex("listening on http://([0-9.:]+)/"))) host = m[1];
  }
  if (host.empty()) {
    std::cerr << "gda serve did not start; see " << log << "\n";
    kill(server, SIGTERM);
    return 1;
  }
  auto poses = RoomPoses::Load(std::string(GDA_SOURCE_DIR) + "/data/office/room_poses.txt", {});
  TimedRobot robot;
  std::vector<double> server_ms;
  for (int a = 0; a < assignments; ++a) {
    WsLink ws(host);
    TimedLink link(ws);
    SessionConfig config;
    config.assignment_id = "BENCHASSIGN" + std::to_string(100000 + a);
    config.worker_id = "BENCHWORKER" + std::to_string(100000 + a);
    config.hit_id = "BENCHHIT0000001";
    BridgeSession session(config, link, robot, *poses);
    if (gda::Status s = session.Run(); !s.ok()) {
      std::cerr << "session failed: " << s.message() << "\n";
      kill(server, SIGTERM);
      return 1;
    }
    server_ms.insert(server_ms.end(), link.server_ms.begin(), link.server_ms.end());
  }
  kill(server, SIGTERM);
  waitpid(server, nullptr, 0);
  const auto& l = robot.latencies_ms;
  std::printf("transcript received -> speech published, %zu answers over %d assignments (3 dialogs each):\n", l.size(),
              assignments);
  std::printf("  p50 %.2f ms  p99 %.2f ms  max %.2f ms (target p99 <= 50 ms)\n", Percentile(l, 0.5), Percentile(l, 0.99),
              l.empty() ? 0 : *std::max_element(l.begin(), l.end()));
  std::printf("  of which gda serve answering say: p50 %.2f ms  p99 %.2f ms\n", Percentile(server_ms, 0.5),
              Percentile(server_ms, 0.99));
  std::printf("{\"answers\": %zu, \"p50_ms\": %.3f, \"p99_ms\": %.3f, \"server_p99_ms\": %.3f}\n", l.size(),
              Percentile(l, 0.5), Percentile(l, 0.99), Percentile(server_ms, 0.99));
  return 0;
}
