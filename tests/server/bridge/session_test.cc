// BridgeSession against an in-memory server that speaks the protocol's
// sequence (hello/state, begin, say/agent, next, ping/pong) and can drop the
// connection, and a scripted robot.
#include "server/bridge/session.h"

#include <gtest/gtest.h>

#include <deque>

#include "tests/server/bridge/bridge_test_util.h"

namespace gda::bridge {
namespace {

using Json = nlohmann::json;

Json Output(const std::string& text, const std::string& expects, bool done = false, Json action = nullptr) {
  return {{"text", text}, {"spans", Json::array()}, {"expects", expects}, {"options", Json::array()},
          {"objects", Json::array()}, {"done", done}, {"action", action}, {"question", {{"kind", "x"}}}};
}

class FakeServer : public ServerLink {
 public:
  // The agent's outputs in order: [0] is the opening, one per input after.
  std::vector<Json> outputs;
  std::vector<Json> inputs;      // stored inputs
  std::vector<Json> reports;     // action_result messages
  bool refuse_reports = false;   // answer action_result as a server without it would
  int drop_at_say = -1;          // drop the connection instead of answering this say (by count)
  int connects = 0, says = 0, hellos = 0;
  std::string stage = "instructions";

  Status Connect() override {
    ++connects;
    if (refuse_connects > 0) {
      --refuse_connects;
      return Status::IoError("refused");
    }
    connected_ = true;
    queue_.clear();
    return Status::Ok();
  }
  Status Send(const std::string& text) override {
    if (!connected_) return Status::IoError("closed");
    Json m = Json::parse(text);
    const std::string type = m["type"];
    if (type == "hello") ++hellos, queue_.push_back(State());
    if (type == "begin") stage = "tasks", queue_.push_back(State());
    if (type == "ping") queue_.push_back({{"type", "pong"}});
    if (type == "next") stage = "survey", queue_.push_back(State());
    if (type == "action_result") {
      reports.push_back(m);
      queue_.push_back(refuse_reports ? Json{{"type", "error"}, {"code", "unknown_type"}, {"fatal", false}}
                                      : Json{{"type", "action_recorded"}, {"task_index", 0}});
    }
    if (type == "say") {
      if (says++ == drop_at_say) {
        connected_ = false;  // the input is lost with the connection
        return Status::Ok();
      }
      if (m["turn"] != static_cast<int>(inputs.size()) + 1) {
        queue_.push_back({{"type", "error"}, {"code", "out_of_order"}, {"fatal", false}, {"message", "stale"}});
        return Status::Ok();
      }
      inputs.push_back(m["input"]);
      queue_.push_back({{"type", "agent"}, {"turn", inputs.size()}, {"output", outputs[inputs.size()]},
                        {"user_turns", inputs.size()}, {"max_turns", 30}, {"task_status", "open"}});
    }
    return Status::Ok();
  }
  Result<std::string> Receive(Millis) override {
    if (!connected_) return Status::IoError("closed");
    if (queue_.empty()) return Status::NotFound("nothing");
    Json m = queue_.front();
    queue_.pop_front();
    return m.dump();
  }
  Result<std::string> FetchWorld() override { return TestWorld().dump(); }
  int refuse_connects = 0;

 private:
  Json State() const {
    Json transcript = Json::array();
    transcript.push_back({{"turn", 0}, {"input", nullptr}, {"output", outputs[0]}});
    for (size_t i = 0; i < inputs.size(); ++i)
      transcript.push_back({{"turn", i + 1}, {"input", inputs[i]}, {"output", outputs[i + 1]}});
    return {{"type", "state"}, {"stage", stage}, {"shape", "paper"}, {"task_index", 0},
            {"task_status", inputs.size() + 1 == outputs.size() ? "done" : "open"}, {"transcript", transcript},
            {"user_turns", inputs.size()}, {"max_turns", 30}};
  }
  bool connected_ = false;
  std::deque<Json> queue_;
};

class FakeRobot : public Robot {
 public:
  std::deque<std::string> heard;
  std::vector<std::string> said;
  std::vector<Step> steps;
  std::string outcome = "succeeded";
  void Say(const std::string& text) override { said.push_back(text); }
  std::optional<RobotEvent> Listen(Millis) override {
    if (heard.empty()) return RobotEvent{RobotEvent::Kind::kEnd, {}, -1};
    RobotEvent e{RobotEvent::Kind::kSpeech, {heard.front(), 1.0}, -1};
    heard.pop_front();
    return e;
  }
  std::vector<int> TableObjects() override { return {}; }
  StepOutcome Execute(const Step& step, const RoomPoses&) override {
    steps.push_back(step);
    return {outcome, ""};
  }
};

RoomPoses Poses() {
  const std::string path = std::string(GDA_TEST_DATA_DIR) + "/office/room_poses.txt";
  return std::move(*RoomPoses::Load(path, {}));
}

SessionConfig Config() {
  SessionConfig c;
  c.assignment_id = "ROBOTTEST000001";
  c.backoff_initial = Millis(1);
  c.backoff_max = Millis(4);
  c.reply_timeout = Millis(200);
  return c;
}

FakeServer WalkDialog() {
  FakeServer s;
  s.outputs = {Output("What should I do?", "text"), Output("You want me to go to Bob's office?", "yes_no"),
               Output("I will go to this room.", "nothing", true, {{"action", "walk"}, {"goal", "3510"}})};
  return s;
}

TEST(BridgeSession, WholeDialogBySpeechThenTheTaskIsCarriedOut) {
  FakeServer server = WalkDialog();
  FakeRobot robot;
  robot.heard = {"go to bob's office", "yeah"};
  RoomPoses poses = Poses();
  BridgeSession session(Config(), server, robot, poses);
  ASSERT_TRUE(session.Run().ok());
  ASSERT_EQ(server.inputs.size(), 2u);
  EXPECT_EQ(server.inputs[0], (Json{{"kind", "text"}, {"text", "go to bob's office"}}));
  EXPECT_EQ(server.inputs[1], (Json{{"kind", "yes"}}));
  ASSERT_EQ(robot.steps.size(), 1u);
  EXPECT_EQ(robot.steps[0].room, "3510");
  ASSERT_EQ(session.actions().size(), 1u);
  EXPECT_TRUE(session.actions()[0].ok());
  EXPECT_EQ(robot.said.front(), "What should I do?");
  EXPECT_EQ(robot.said.back(), "That was the last task. Thank you!");
  EXPECT_NE(std::find(robot.said.begin(), robot.said.end(), "I am done."), robot.said.end());
}

TEST(BridgeSession, UnclearAnswerIsReaskedNotSent) {
  FakeServer server = WalkDialog();
  FakeRobot robot;
  robot.heard = {"go to bob's office", "", "pineapple", "yes"};
  RoomPoses poses = Poses();
  BridgeSession session(Config(), server, robot, poses);
  ASSERT_TRUE(session.Run().ok());
  EXPECT_EQ(server.inputs.size(), 2u);
  EXPECT_EQ(robot.said[2], "Sorry, I did not catch that. You want me to go to Bob's office?");
  EXPECT_EQ(robot.said[3], "Please answer yes or no. You want me to go to Bob's office?");
}

TEST(BridgeSession, FailedGoalIsSaidAndRecorded) {
  FakeServer server = WalkDialog();
  FakeRobot robot;
  robot.heard = {"go to bob's office", "yes"};
  robot.outcome = "failed";
  RoomPoses poses = Poses();
  BridgeSession session(Config(), server, robot, poses);
  ASSERT_TRUE(session.Run().ok());
  ASSERT_EQ(session.actions().size(), 1u);
  EXPECT_FALSE(session.actions()[0].ok());
  EXPECT_NE(std::find(robot.said.begin(), robot.said.end(), "I could not reach Bob's office, room thirty-five ten."),
            robot.said.end());
  ASSERT_EQ(server.reports.size(), 1u) << "the session is told";
  EXPECT_EQ(server.reports[0]["outcome"], "failed");
  EXPECT_EQ(server.reports[0]["steps"][0]["room"], "3510");
}

TEST(BridgeSession, AServerWithoutActionResultDoesNotStopTheDialogs) {
  FakeServer server = WalkDialog();
  server.refuse_reports = true;
  FakeRobot robot;
  robot.heard = {"go to bob's office", "yes"};
  RoomPoses poses = Poses();
  BridgeSession session(Config(), server, robot, poses);
  ASSERT_TRUE(session.Run().ok());
  EXPECT_EQ(robot.said.back(), "That was the last task. Thank you!");
}

TEST(BridgeSession, StuckStepTimesOutAndSaysSo) {
  FakeServer server = WalkDialog();
  FakeRobot robot;
  robot.heard = {"go to bob's office", "yes"};
  robot.outcome = "timed_out";
  RoomPoses poses = Poses();
  BridgeSession session(Config(), server, robot, poses);
  ASSERT_TRUE(session.Run().ok());
  ASSERT_EQ(session.actions().size(), 1u);
  EXPECT_EQ(session.actions()[0].steps.back().second.result, "timed_out");
  EXPECT_NE(std::find(robot.said.begin(), robot.said.end(),
                      "I could not reach Bob's office, room thirty-five ten in time, so I stopped."),
            robot.said.end());
  EXPECT_EQ(robot.said.back(), "That was the last task. Thank you!") << "the dialog went on to its end";
}

TEST(BridgeSession, DroppedServerResumesAtTheSameTurnAndResendsTheLostInput) {
  FakeServer server = WalkDialog();
  server.drop_at_say = 1;  // the "yes" is lost with the connection
  server.refuse_connects = 0;
  FakeRobot robot;
  robot.heard = {"go to bob's office", "yes"};
  RoomPoses poses = Poses();
  BridgeSession session(Config(), server, robot, poses);
  ASSERT_TRUE(session.Run().ok());
  EXPECT_EQ(server.inputs.size(), 2u) << "the lost input was sent again, once";
  EXPECT_EQ(server.inputs[1], (Json{{"kind", "yes"}}));
  EXPECT_EQ(session.reconnects(), 1);
  EXPECT_EQ(server.hellos, 2);
  // The question was not asked twice: the person already answered it.
  EXPECT_EQ(std::count(robot.said.begin(), robot.said.end(), "You want me to go to Bob's office?"), 1);
  EXPECT_EQ(robot.steps.size(), 1u);
}

TEST(BridgeSession, ReconnectsWithBackoffUntilTheServerIsBack) {
  FakeServer server = WalkDialog();
  server.refuse_connects = 3;
  FakeRobot robot;
  robot.heard = {"go to bob's office", "yes"};
  RoomPoses poses = Poses();
  BridgeSession session(Config(), server, robot, poses);
  ASSERT_TRUE(session.Run().ok());
  EXPECT_EQ(server.connects, 4);
  EXPECT_EQ(server.inputs.size(), 2u);
}

}  // namespace
}  // namespace gda::bridge
