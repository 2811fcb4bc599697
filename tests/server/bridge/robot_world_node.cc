// The world around the bridge in the end-to-end test, as a ROS 1 node: a
// person who listens on the bridge's ~say and answers on its ~transcript (and
// points on ~pointed) from what they hear, the table's objects, a move_base
// action server that fails or never finishes goals to chosen rooms, and an arm
// that answers grasp / hand-over / place requests. The person wants, dialog by
// dialog, the tasks of --intents ("walk 3510|bring d|walk 3520"), and says
// each answer as "dialog D answer K: TEXT" on stdout; --hold-at D:K,... waits
// before that answer until the file --release-file PATH + ".D.K" exists, so
// the test can act there;
// --first-dialog N --prompt-first 1 is a person who comes in at dialog N and
// first says nothing, so the bridge asks again. Exits 0 when the bridge says the last task is over.
#include <actionlib/server/simple_action_server.h>
#include <move_base_msgs/MoveBaseAction.h>
#include <ros/ros.h>
#include <std_msgs/String.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

namespace {

using Server = actionlib::SimpleActionServer<move_base_msgs::MoveBaseAction>;

struct Intent {
  std::string action, value;  // walk ROOM, bring PERSON
};

std::string Lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}
bool Has(const std::string& s, const std::string& p) { return s.find(p) != std::string::npos; }

class World {
 public:
  World(std::vector<Intent> intents, std::map<std::string, std::pair<double, double>> rooms, std::set<std::string> fail,
        std::set<std::string> stuck, std::string table, std::string bridge)
      : intents_(std::move(intents)), rooms_(std::move(rooms)), fail_(std::move(fail)), stuck_(std::move(stuck)),
        table_text_(std::move(table)), move_base_(nh_, "move_base", [this](const auto& g) { Navigate(g); }, false) {
    transcript_ = nh_.advertise<std_msgs::String>(bridge + "/transcript", 10);
    pointed_ = nh_.advertise<std_msgs::String>(bridge + "/pointed", 10);
    table_ = nh_.advertise<std_msgs::String>(bridge + "/table_objects", 1, /*latch=*/true);
    result_ = nh_.advertise<std_msgs::String>(bridge + "/manipulation_result", 10);
    say_ = nh_.subscribe(bridge + "/say", 10, &World::OnSay, this);
    for (const char* kind : {"grasp_request", "hand_over_request", "place_request"})
      requests_.push_back(nh_.subscribe(bridge + "/" + kind, 10, &World::OnRequest, this));
    std_msgs::String t;
    t.data = table_text_;
    table_.publish(t);
    move_base_.start();
  }
  bool finished() const { return finished_; }
  // A person who walks up in the middle: their dialogs start at `dialog`.
  void StartAt(size_t dialog) { dialog_ = dialog; }
  // Says nothing (an empty transcript) so the bridge asks its question again.
  void Prompt() {
    std_msgs::String empty;
    for (int i = 0; i < 250 && transcript_.getNumSubscribers() == 0 && ros::ok(); ++i) ros::WallDuration(0.02).sleep();
    std::cout << "prompting with an empty transcript (" << transcript_.getNumSubscribers() << " listening)" << std::endl;
    transcript_.publish(empty);
  }
  void HoldAt(std::string at, std::string release_file) {
    hold_at_ = std::move(at);
    release_file_ = std::move(release_file);
  }

 private:
  const Intent& Wants() const { return intents_[std::min(dialog_, intents_.size() - 1)]; }

  // What the person calls the place or person they want.
  std::string TargetWords() const {
    const Intent& w = Wants();
    if (w.action == "bring") return w.value == "d" ? "dave" : w.value;
    if (w.value == "3510") return "bob's office";
    if (w.value == "3520") return "the kitchen";
    return w.value;
  }
  std::string SpokenTarget() const {
    const Intent& w = Wants();
    if (w.action == "bring") return w.value == "d" ? "dave" : w.value;
    if (w.value == "3510") return "bob's office";
    if (w.value == "3520") return "room thirty-five twenty";
    return w.value;
  }

  std::string Answer(const std::string& heard) {
    const std::string t = Lower(heard);
    const Intent& w = Wants();
    const std::string command = w.action == "walk" ? "go to " + TargetWords() : "bring the object to " + TargetWords();
    if (Has(t, "the choices are")) {
      std::string list = t.substr(t.find("the choices are:") + 16);
      std::vector<std::string> items;
      std::stringstream ss(list);
      for (std::string item; std::getline(ss, item, ';');) items.push_back(item);
      static const char* kOrd[] = {"first", "second", "third", "fourth", "fifth", "sixth", "seventh", "eighth"};
      for (size_t i = 0; i < items.size() && i < 8; ++i)
        if (Has(items[i], SpokenTarget()) || Has(items[i], "object"))
          return std::string("the ") + kOrd[i] + " one";
      return "none of them";
    }
    if (Has(t, "not one of those") || Has(t, "please show me one")) return "none of them";
    if (Has(t, "among these nearby objects")) {
      // Point at the first object on the table, then say "this one".
      std_msgs::String p;
      p.data = table_text_.substr(0, table_text_.find(','));
      WaitForListener(pointed_);
      pointed_.publish(p);
      return "";
    }
    if (Has(t, "would you use the word") || Has(t, "haven't heard the word") || Has(t, "mean the same thing"))
      return "no";
    if (Has(t, "what should i do") || Has(t, "tell me what to do") || Has(t, "what kind of task")) return command;
    if (Has(t, "where should i go") || Has(t, "which room")) return TargetWords();
    if (Has(t, "who should i deliver")) return TargetWords();
    if (Has(t, "what should i deliver") || Has(t, "what should i move")) return "the object";
    if (Has(t, "you want me to")) {
      bool yes = w.action == "walk" ? (Has(t, "go somewhere") || (Has(t, "go to") && Has(t, SpokenTarget())))
                                    : (Has(t, "deliver something to someone") ||
                                       (Has(t, "deliver") && (Has(t, SpokenTarget()) || !Has(t, " to "))) ||
                                       (Has(t, "deliver something to") && Has(t, SpokenTarget())));
      if (Has(t, "move something") || (w.action == "walk" && Has(t, "deliver"))) yes = false;
      return yes ? "yes" : "no";
    }
    return "";
  }

  // A message published before the bridge's subscriber has connected is lost
  // (after a master restart the bridge connects to this new node's topics
  // only once the master has told it of them: up to seconds on a busy machine).
  static void WaitForListener(const ros::Publisher& topic) {
    for (int i = 0; i < 250 && topic.getNumSubscribers() == 0 && ros::ok(); ++i) ros::WallDuration(0.02).sleep();
  }

  void OnSay(const std_msgs::String::ConstPtr& msg) {
    const std::string t = Lower(msg->data);
    std::cout << "heard: " << msg->data << std::endl;
    if (Has(t, "that was the last task")) {
      finished_ = true;
      return;
    }
    if (Has(t, "i am done") || Has(t, "i could not") || Has(t, "i was stopped") || Has(t, "let us move on")) {
      ++dialog_;
      answers_ = 0;
      return;
    }
    const std::string answer = Answer(msg->data);
    if (answer.empty()) return;
    ++answers_;
    // --hold-at D:K,... waits before answer K of dialog D until --release-file's PATH.D.K exists.
    if (("," + hold_at_ + ",").find("," + std::to_string(dialog_) + ":" + std::to_string(answers_) + ",") !=
        std::string::npos) {
      std::cout << "holding before dialog " << dialog_ << " answer " << answers_ << std::endl;
      const std::string release = release_file_ + "." + std::to_string(dialog_) + "." + std::to_string(answers_);
      while (ros::ok() && !std::ifstream(release)) ros::WallDuration(0.05).sleep();
    }
    std::cout << "dialog " << dialog_ << " answer " << answers_ << ": " << answer << std::endl;
    std_msgs::String out;
    out.data = answer;
    WaitForListener(transcript_);
    transcript_.publish(out);
  }

  void OnRequest(const ros::MessageEvent<std_msgs::String const>& event) {
    nlohmann::json req = nlohmann::json::parse(event.getMessage()->data);
    std::cout << "arm: " << event.getConnectionHeader()["topic"] << " " << req.dump() << std::endl;
    std_msgs::String out;
    out.data = nlohmann::json{{"id", req["id"]}, {"ok", true}, {"detail", "done"}}.dump();
    WaitForListener(result_);
    result_.publish(out);
  }

  void Navigate(const move_base_msgs::MoveBaseGoalConstPtr& goal) {
    std::string room = "?";
    for (const auto& [r, xy] : rooms_)
      if (std::hypot(xy.first - goal->target_pose.pose.position.x, xy.second - goal->target_pose.pose.position.y) < 0.01)
        room = r;
    std::cout << "move_base: goal " << room << std::endl;
    if (fail_.count(room)) {
      move_base_.setAborted(move_base_msgs::MoveBaseResult(), "blocked corridor");
      return;
    }
    for (int i = 0; stuck_.count(room) && i < 600 && !move_base_.isPreemptRequested(); ++i) ros::Duration(0.05).sleep();
    if (move_base_.isPreemptRequested()) {
      move_base_.setPreempted();
      return;
    }
    ros::Duration(0.1).sleep();
    move_base_.setSucceeded();
  }

  ros::NodeHandle nh_;
  std::vector<Intent> intents_;
  std::map<std::string, std::pair<double, double>> rooms_;
  std::set<std::string> fail_, stuck_;
  std::string table_text_;
  Server move_base_;
  ros::Publisher transcript_, pointed_, table_, result_;
  ros::Subscriber say_;
  std::vector<ros::Subscriber> requests_;
  size_t dialog_ = 0;
  int answers_ = 0;
  bool finished_ = false;
  std::string hold_at_, release_file_;
};

std::set<std::string> Split(const std::string& s, char sep) {
  std::set<std::string> out;
  std::stringstream ss(s);
  for (std::string item; std::getline(ss, item, sep);)
    if (!item.empty()) out.insert(item);
  return out;
}

}  // namespace

int main(int argc, char** argv) {
  ros::init(argc, argv, "robot_world");
  std::map<std::string, std::string> flags = {{"intents", "walk 3510|bring d|walk 3520"}, {"fail-rooms", ""},
                                              {"stuck-rooms", ""}, {"table", "3,7,18"},
                                              {"bridge", "/gda_robot_bridge"}, {"poses", ""},
                                              {"hold-at", ""}, {"release-file", ""}, {"first-dialog", "0"},
                                              {"prompt-first", "0"}};
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string name = argv[i];
    if (name.rfind("--", 0) != 0 || !flags.count(name.substr(2))) {
      std::cerr << "robot_world_node: unknown flag " << name << "\n";
      return 2;
    }
    flags[name.substr(2)] = argv[i + 1];
  }
  std::vector<Intent> intents;
  std::stringstream ss(flags["intents"]);
  for (std::string item; std::getline(ss, item, '|');) {
    std::istringstream f(item);
    Intent in;
    f >> in.action >> in.value;
    intents.push_back(in);
  }
  std::map<std::string, std::pair<double, double>> rooms;
  std::ifstream poses(flags["poses"]);
  for (std::string line; std::getline(poses, line);) {
    if (line.empty() || line[0] == '#') continue;
    std::istringstream f(line);
    std::string room;
    double x, y;
    if (f >> room >> x >> y) rooms[room] = {x, y};
  }
  if (rooms.empty()) {
    std::cerr << "robot_world_node: --poses FILE is needed\n";
    return 2;
  }
  World world(intents, rooms, Split(flags["fail-rooms"], ','), Split(flags["stuck-rooms"], ','), flags["table"],
              flags["bridge"]);
  world.HoldAt(flags["hold-at"], flags["release-file"]);
  world.StartAt(std::stoul(flags["first-dialog"]));
  ros::AsyncSpinner spinner(2);
  spinner.start();
  std::cout << "robot_world: ready" << std::endl;
  if (flags["prompt-first"] == "1") world.Prompt();
  while (ros::ok() && !world.finished()) ros::Duration(0.05).sleep();
  ros::Duration(0.2).sleep();
  std::cout << "robot_world: the bridge said the last task is over" << std::endl;
  return world.finished() ? 0 : 1;
}
