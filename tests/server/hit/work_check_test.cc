// CheckWork over hand-made stored rows: what counts as on task, when a task
// counts, and that one task that does not count withholds the code.
#include "server/hit/work_check.h"

#include <gtest/gtest.h>

namespace gda::hit {
namespace {

using nlohmann::json;

store::TurnRow Turn(int n, json input, json output, json record = json::object()) {
  store::TurnRow t;
  t.turn = n;
  t.input = std::move(input);
  t.output = std::move(output);
  t.record = std::move(record);
  return t;
}

json Text(const std::string& s) { return {{"kind", "text"}, {"text", s}}; }
json Asks(const std::string& expects) { return {{"text", "?"}, {"expects", expects}, {"action", nullptr}}; }
json Understood() { return {{"understanding", {{"bx", {{"goal", {{"3512", 0.9}}}}}, {"yes_no", nullptr}}}}; }
json NotUnderstood() { return {{"understanding", {{"bx", json::object()}, {"yes_no", nullptr}}}}; }

store::DialogRow Dialog(int position, const std::string& status) {
  store::DialogRow d;
  d.position = position;
  d.task_type = "walking";
  d.task = {{"action", "walk"}, {"goal", "3512"}};
  d.status = status;
  return d;
}

TEST(WorkCheck, WhatIsOnTask) {
  EXPECT_TRUE(IsOnTask({{"kind", "yes"}}, Asks("yes_no"), json::object()));
  EXPECT_FALSE(IsOnTask({{"kind", "yes"}}, Asks("text"), json::object()));
  EXPECT_TRUE(IsOnTask({{"kind", "object"}, {"oidx", 3}}, Asks("object"), json::object()));
  EXPECT_FALSE(IsOnTask({{"kind", "none"}}, Asks("object"), json::object()));
  EXPECT_FALSE(IsOnTask({{"kind", "none"}}, Asks("choice"), json::object()));
  EXPECT_TRUE(IsOnTask({{"kind", "choice"}, {"choice", "3512"}}, Asks("choice"), json::object()));
  EXPECT_TRUE(IsOnTask(Text("go to 3512"), Asks("text"), Understood()));
  EXPECT_FALSE(IsOnTask(Text("asdf"), Asks("text"), NotUnderstood()));
  EXPECT_FALSE(IsOnTask(Text("asdf"), Asks("text"), json::object()));  // an agent that reports nothing
  EXPECT_TRUE(IsOnTask(Text("yes"), Asks("yes_no"), {{"understanding", {{"bx", json::object()}, {"yes_no", true}}}}));
}

TEST(WorkCheck, AsdfThirtyTimesEarnsNothing) {
  std::vector<store::TurnRow> turns = {Turn(0, nullptr, Asks("text"))};
  for (int i = 1; i <= 30; ++i) turns.push_back(Turn(i, Text("asdf"), Asks("text"), NotUnderstood()));
  WorkRule rule;
  WorkReport r = CheckWork(rule, {Dialog(0, "exited")}, {turns});
  EXPECT_FALSE(r.earns_code);
  EXPECT_EQ(r.tasks[0].worker_turns, 30);
  EXPECT_EQ(r.tasks[0].on_task_turns, 0);
  EXPECT_TRUE(r.tasks[0].action.is_null());
}

TEST(WorkCheck, AnActionOrEnoughOnTaskTurnsCountAndEveryTaskMust) {
  json walk = {{"action", "walk"}, {"goal", "3512"}};
  json done_output = {{"text", "I will go"}, {"expects", "nothing"}, {"done", true}, {"action", walk}};
  std::vector<store::TurnRow> acted = {Turn(0, nullptr, Asks("text")), Turn(1, Text("go to 3512"), Asks("yes_no"), Understood()),
                                       Turn(2, {{"kind", "yes"}}, done_output)};
  std::vector<store::TurnRow> tried = {Turn(0, nullptr, Asks("text"))};
  for (int i = 1; i <= 4; ++i) tried.push_back(Turn(i, Text("the office"), Asks("text"), Understood()));
  WorkRule rule;
  rule.min_on_task_turns = 4;
  WorkReport r = CheckWork(rule, {Dialog(0, "done"), Dialog(1, "exited")}, {acted, tried});
  EXPECT_TRUE(r.earns_code);
  EXPECT_TRUE(r.tasks[0].action_matches);
  EXPECT_EQ(r.tasks[0].on_task_turns, 2);
  EXPECT_EQ(r.tasks[1].on_task_turns, 4);
  rule.min_on_task_turns = 5;
  r = CheckWork(rule, {Dialog(0, "done"), Dialog(1, "exited")}, {acted, tried});
  EXPECT_FALSE(r.earns_code);
  EXPECT_TRUE(r.tasks[0].counts);
  EXPECT_FALSE(r.tasks[1].counts);
  // A different action than the task shown still counts as reached, but says so.
  acted[2].output["action"]["goal"] = "3510";
  r = CheckWork(rule, {Dialog(0, "done")}, {acted});
  EXPECT_TRUE(r.earns_code);
  EXPECT_FALSE(r.tasks[0].action_matches);
  json j = r.ToJson(rule);
  EXPECT_EQ(j["tasks"][0]["action"]["goal"], "3510");
  EXPECT_EQ(j["rule"]["reached_action_or_on_task_turns"], 5);
}

TEST(WorkCheck, AnsweredInitTasksCountAndNoTasksEarnNothing) {
  WorkRule rule;
  EXPECT_TRUE(CheckWork(rule, {Dialog(0, "answered")}, {{}}).earns_code);
  EXPECT_FALSE(CheckWork(rule, {}, {}).earns_code);
}

}  // namespace
}  // namespace gda::hit
