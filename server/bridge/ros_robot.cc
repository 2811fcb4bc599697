#include "server/bridge/ros_robot.h"

#include <actionlib/client/simple_action_client.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <nlohmann/json.hpp>
#include <ros/ros.h>
#include <ros/network.h>
#include <ros/publication.h>
#include <ros/topic_manager.h>
#include <ros/xmlrpc_manager.h>
#include <xmlrpcpp/XmlRpcClient.h>
#include <spdlog/spdlog.h>
#include <std_msgs/String.h>

#include <atomic>
#include <cmath>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <optional>
#include <map>
#include <mutex>
#include <thread>

#include "server/bridge/sim_robot.h"

namespace gda::bridge {
namespace {

using MoveBaseClient = actionlib::SimpleActionClient<move_base_msgs::MoveBaseAction>;
using Json = nlohmann::json;

class RosRobot : public Robot {
 public:
  explicit RosRobot(const RosOptions& options)
      : options_(options), nh_("~"), spinner_(1), master_up_(ros::master::check()) {
    Register();
    spinner_.start();
    monitor_ = std::thread([this] { WatchMaster(); });
  }
  ~RosRobot() override {
    stop_ = true;
    if (monitor_.joinable()) monitor_.join();
    spinner_.stop();
  }

  void Say(const std::string& text) override {
    ReregisterIfNeeded();
    // A subscriber that is still connecting would miss the first words.
    for (int i = 0; i < 20 && say_.getNumSubscribers() == 0 && ros::ok(); ++i)
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    std_msgs::String msg;
    msg.data = text;
    say_.publish(msg);
    if (heard_at_ && !options_.latency_log.empty()) {
      std::ofstream(options_.latency_log, std::ios::app)
          << std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - *heard_at_).count() << "\n";
    }
    heard_at_.reset();
    spdlog::info("bridge: say: {}", text);
  }

  std::optional<RobotEvent> Listen(Millis timeout) override {
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    std::unique_lock<std::mutex> lock(mu_);
    while (events_.empty() && !stop_ && ros::ok()) {
      lock.unlock();
      ReregisterIfNeeded();
      lock.lock();
      // In slices, so a master that came back is noticed while waiting for speech.
      const auto slice = std::min(deadline, std::chrono::steady_clock::now() + std::chrono::milliseconds(200));
      if (cv_.wait_until(lock, slice, [&] { return !events_.empty(); })) break;
      if (std::chrono::steady_clock::now() >= deadline) return std::nullopt;
    }
    if (events_.empty()) return RobotEvent{RobotEvent::Kind::kEnd, {}, -1};
    RobotEvent e = events_.front();
    events_.pop_front();
    if (e.kind == RobotEvent::Kind::kSpeech) heard_at_ = e.received;
    return e;
  }

  std::vector<int> TableObjects() override {
    std::lock_guard<std::mutex> lock(mu_);
    return table_;
  }

  StepOutcome Execute(const Step& step, const RoomPoses& poses) override {
    ReregisterIfNeeded();
    if (step.kind == StepKind::kNavigate) return Navigate(step, poses);
    return Manipulate(step);
  }

 private:
  // Creates the topics and the action client that have no live connection, so
  // they register with the master that is up now; ones still connected to their
  // peers keep working without a master and are left alone (re-creating them
  // would drop those connections).
  void Register() {
    auto advertise = [&](ros::Publisher& p, const char* name) {
      if (!p || p.getNumSubscribers() == 0) p = nh_.advertise<std_msgs::String>(name, 10);
    };
    auto subscribe = [&](ros::Subscriber& s, const char* name, void (RosRobot::*cb)(const std_msgs::String::ConstPtr&)) {
      if (!s || s.getNumPublishers() == 0) s = nh_.subscribe(name, 10, cb, this);
    };
    advertise(say_, "say");
    advertise(grasp_, "grasp_request");
    advertise(hand_over_, "hand_over_request");
    advertise(place_, "place_request");
    subscribe(transcript_, "transcript", &RosRobot::OnTranscript);
    subscribe(pointed_, "pointed", &RosRobot::OnPointed);
    subscribe(table_topic_, "table_objects", &RosRobot::OnTable);
    subscribe(result_, "manipulation_result", &RosRobot::OnResult);
    if (!move_base_ || !move_base_->isServerConnected())
      move_base_ = std::make_unique<MoveBaseClient>(options_.move_base, /*spin_thread=*/false);
    ReadTableParam();
  }

  // Tells a master that was restarted every topic this node publishes and
  // subscribes to (roscpp does so only once, at advertise/subscribe), so nodes
  // that start after the restart find the bridge. The publishers the master
  // already knows are handed to our subscriptions through this node's own
  // publisherUpdate, as the master would.
  void RegisterWithMaster() {
    const std::string uri = ros::XMLRPCManager::instance()->getServerURI();
    auto call = [&](const char* method, const std::string& topic, const std::string& type, XmlRpc::XmlRpcValue& payload) {
      XmlRpc::XmlRpcValue args, result;
      args[0] = ros::this_node::getName();
      args[1] = topic;
      args[2] = type;
      args[3] = uri;
      return ros::master::execute(method, args, result, payload, false);
    };
    std::vector<std::string> topics;
    ros::this_node::getAdvertisedTopics(topics);
    for (const std::string& topic : topics) {
      ros::PublicationPtr publication = ros::TopicManager::instance()->lookupPublication(topic);
      XmlRpc::XmlRpcValue ignored;
      if (!call("registerPublisher", topic, publication ? publication->getDataType() : "*", ignored))
        spdlog::warn("bridge: could not register {} with the master", topic);
    }
    topics.clear();
    ros::this_node::getSubscribedTopics(topics);
    std::string host;
    uint32_t port = 0;
    if (!ros::network::splitURI(uri, host, port)) return;
    for (const std::string& topic : topics) {
      XmlRpc::XmlRpcValue publishers;
      if (!call("registerSubscriber", topic, "*", publishers) || publishers.size() == 0) continue;
      XmlRpc::XmlRpcClient self(host.c_str(), static_cast<int>(port), "/");
      XmlRpc::XmlRpcValue args, result;
      args[0] = "/master";
      args[1] = topic;
      args[2] = publishers;
      self.execute("publisherUpdate", args, result);
    }
  }

  void ReadTableParam() {
    std::vector<int> ids;
    std::string text;
    if (nh_.getParam("table_objects", ids)) {
    } else if (nh_.getParam("table_objects", text)) {
      Result<std::vector<int>> parsed = ParseObjectList(text);
      if (!parsed.ok()) {
        spdlog::error("bridge: ~table_objects: {}", parsed.status().message());
        return;
      }
      ids = *parsed;
    } else {
      return;
    }
    std::lock_guard<std::mutex> lock(mu_);
    table_ = ids;
  }

  void WatchMaster() {
    while (!stop_ && ros::ok()) {
      const bool up = ros::master::check();
      if (up != master_up_) {
        if (up) spdlog::info("bridge: the ROS master is back; registering again");
        else spdlog::warn("bridge: lost the ROS master; the dialog goes on, retrying every {} s", options_.master_check_s);
        master_up_ = up;
        if (up) reregister_ = true;
      }
      std::this_thread::sleep_for(std::chrono::duration<double>(options_.master_check_s));
    }
  }

  void ReregisterIfNeeded() {
    if (!reregister_.exchange(false)) return;
    RegisterWithMaster();
    Register();
  }

  void Push(RobotEvent e) {
    {
      std::lock_guard<std::mutex> lock(mu_);
      events_.push_back(std::move(e));
    }
    cv_.notify_all();
  }

  void OnTranscript(const std_msgs::String::ConstPtr& msg) {
    Push({RobotEvent::Kind::kSpeech, ParseTranscript(msg->data), -1, std::chrono::steady_clock::now()});
  }

  void OnPointed(const std_msgs::String::ConstPtr& msg) {
    Result<std::vector<int>> ids = ParseObjectList(msg->data);
    if (!ids.ok() || ids->size() != 1) {
      spdlog::warn("bridge: ~pointed '{}' is not one object index; ignored", msg->data);
      return;
    }
    Push({RobotEvent::Kind::kPointing, {}, ids->front()});
  }

  void OnTable(const std_msgs::String::ConstPtr& msg) {
    Result<std::vector<int>> ids = ParseObjectList(msg->data);
    if (!ids.ok()) {
      spdlog::warn("bridge: ~table_objects: {}; ignored", ids.status().message());
      return;
    }
    std::lock_guard<std::mutex> lock(mu_);
    table_ = *ids;
  }

  void OnResult(const std_msgs::String::ConstPtr& msg) {
    Json j = Json::parse(msg->data, nullptr, false);
    if (!j.is_object() || !j.contains("id") || !j["id"].is_number_integer()) {
      spdlog::warn("bridge: ~manipulation_result needs {{\"id\", \"ok\", \"detail\"}}; got '{}'", msg->data);
      return;
    }
    {
      std::lock_guard<std::mutex> lock(mu_);
      results_[j["id"].get<int>()] = {j.value("ok", false) ? "succeeded" : "failed", j.value("detail", "")};
    }
    cv_.notify_all();
  }

  StepOutcome Navigate(const Step& step, const RoomPoses& poses) {
    const Pose* pose = poses.Find(step.room);
    if (!pose) return {"failed", "no pose for room " + step.room};
    if (!move_base_->waitForServer(ros::Duration(5))) return {"failed", "no move_base action server"};
    move_base_msgs::MoveBaseGoal goal;
    goal.target_pose.header.frame_id = options_.frame;
    goal.target_pose.header.stamp = ros::Time::now();
    goal.target_pose.pose.position.x = pose->x;
    goal.target_pose.pose.position.y = pose->y;
    goal.target_pose.pose.orientation.z = std::sin(pose->yaw / 2);
    goal.target_pose.pose.orientation.w = std::cos(pose->yaw / 2);
    spdlog::info("bridge: move_base goal {} ({}, {}, {})", step.room, pose->x, pose->y, pose->yaw);
    move_base_->sendGoal(goal);
    if (!move_base_->waitForResult(ros::Duration(options_.navigation_timeout_s))) {
      move_base_->cancelGoal();
      return {"timed_out", "no result within " + std::to_string(options_.navigation_timeout_s) + " s"};
    }
    const actionlib::SimpleClientGoalState state = move_base_->getState();
    if (state == actionlib::SimpleClientGoalState::SUCCEEDED) return {"succeeded", ""};
    if (state == actionlib::SimpleClientGoalState::PREEMPTED || state == actionlib::SimpleClientGoalState::RECALLED)
      return {"preempted", state.toString()};
    return {"failed", state.toString() + (state.getText().empty() ? "" : ": " + state.getText())};
  }

  StepOutcome Manipulate(const Step& step) {
    const int id = ++next_request_;
    Json request = {{"id", id}, {"object", step.object}, {"room", step.room}, {"person", step.person}};
    std_msgs::String msg;
    msg.data = request.dump();
    ros::Publisher& topic = step.kind == StepKind::kGrasp ? grasp_ : step.kind == StepKind::kHandOver ? hand_over_ : place_;
    if (topic.getNumSubscribers() == 0) return {"failed", std::string("nobody listens to ") + topic.getTopic()};
    topic.publish(msg);
    std::unique_lock<std::mutex> lock(mu_);
    const bool answered = cv_.wait_for(lock, std::chrono::duration<double>(options_.manipulation_timeout_s),
                                       [&] { return results_.count(id) > 0; });
    if (!answered) return {"timed_out", "no answer on ~manipulation_result"};
    StepOutcome outcome = results_[id];
    results_.erase(id);
    return outcome;
  }

  RosOptions options_;
  ros::NodeHandle nh_;
  ros::AsyncSpinner spinner_;
  ros::Publisher say_, grasp_, hand_over_, place_;
  ros::Subscriber transcript_, pointed_, table_topic_, result_;
  std::unique_ptr<MoveBaseClient> move_base_;
  std::thread monitor_;
  std::atomic<bool> stop_{false}, reregister_{false}, master_up_;
  std::mutex mu_;
  std::condition_variable cv_;
  std::deque<RobotEvent> events_;
  std::vector<int> table_;
  std::map<int, StepOutcome> results_;
  int next_request_ = 0;
  std::optional<std::chrono::steady_clock::time_point> heard_at_;  // the transcript being answered
};

}  // namespace

std::unique_ptr<Robot> MakeRosRobot(int& argc, char** argv, const RosOptions& options, std::string* error) {
  try {
    ros::init(argc, argv, options.node_name, ros::init_options::NoSigintHandler);
    // Without this a call to a missing master blocks for ever; with it the
    // node starts, and registers when the master appears.
    ros::master::setRetryTimeout(ros::WallDuration(1));
    if (!ros::master::check())
      spdlog::warn("bridge: no ROS master at {} yet; the bridge starts and registers when it appears", ros::master::getURI());
    return std::make_unique<RosRobot>(options);
  } catch (const std::exception& e) {
    *error = e.what();
    return nullptr;
  }
}

}  // namespace gda::bridge
