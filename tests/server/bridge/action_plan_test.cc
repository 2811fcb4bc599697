#include "server/bridge/action_plan.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>

#include "tests/server/bridge/bridge_test_util.h"

namespace gda::bridge {
namespace {

TEST(ActionPlan, WalkBringMove) {
  const Directory dir = TestDirectory();
  auto walk = PlanTask({{"action", "walk"}, {"goal", "3510"}}, dir);
  ASSERT_TRUE(walk.ok());
  ASSERT_EQ(walk->size(), 1u);
  EXPECT_EQ((*walk)[0].room, "3510");
  auto bring = PlanTask({{"action", "bring"}, {"patient", "oidx_6"}, {"recipient", "d"}}, dir);
  ASSERT_TRUE(bring.ok());
  ASSERT_EQ(bring->size(), 3u);
  EXPECT_EQ((*bring)[0].kind, StepKind::kGrasp);
  EXPECT_EQ((*bring)[1].room, "3420") << "Dave's office";
  EXPECT_EQ((*bring)[2].kind, StepKind::kHandOver);
  EXPECT_EQ((*bring)[2].person, "d");
  auto move = PlanTask({{"action", "move"}, {"patient", "oidx_1"}, {"source", "3520"}, {"goal", "3508"}}, dir);
  ASSERT_TRUE(move.ok());
  ASSERT_EQ(move->size(), 4u);
  EXPECT_EQ((*move)[0].room, "3520");
  EXPECT_EQ((*move)[3].kind, StepKind::kPlace);
}

TEST(ActionPlan, IncompleteTasksAreErrors) {
  const Directory dir = TestDirectory();
  EXPECT_FALSE(PlanTask({{"action", "walk"}}, dir).ok());
  EXPECT_FALSE(PlanTask({{"action", "bring"}, {"patient", "oidx_6"}, {"recipient", "zz"}}, dir).ok());
  EXPECT_FALSE(PlanTask({{"action", "dance"}}, dir).ok());
}

TEST(ActionPlan, FailureWords) {
  const Directory dir = TestDirectory();
  Step nav{StepKind::kNavigate, "3420", "", ""};
  EXPECT_EQ(StepFailureText(nav, "failed", dir, {}), "I could not reach Dave's office, room thirty-four twenty.");
  EXPECT_EQ(StepFailureText(nav, "timed_out", dir, {}),
            "I could not reach Dave's office, room thirty-four twenty in time, so I stopped.");
}

TEST(RoomPoses, TheShippedFileHasEveryRoom) {
  const std::string path = std::string(GDA_TEST_DATA_DIR) + "/office/room_poses.txt";
  std::vector<std::string> rooms;
  std::ifstream facts(std::string(GDA_TEST_DATA_DIR) + "/office/static_facts.txt");
  for (std::string line; std::getline(facts, line);) {
    // "office(3510)" style type facts list every room of the map.
    const size_t open = line.find('('), close = line.find(')');
    if (line.empty() || line[0] == '#' || open == std::string::npos || line.find(',') != std::string::npos) continue;
    const std::string type = line.substr(0, open);
    if (type == "office" || type == "lab" || type == "lounge" || type == "pod" || type == "kitchen" ||
        type == "conference" || type == "printer")
      rooms.push_back(line.substr(open + 1, close - open - 1));
  }
  ASSERT_EQ(rooms.size(), 26u);
  auto poses = RoomPoses::Load(path, rooms);
  ASSERT_TRUE(poses.ok()) << poses.status().message();
  EXPECT_EQ(poses->size(), 26u);
}

TEST(RoomPoses, BadLinesAndMissingRoomsAreNamed) {
  const std::string path = ::testing::TempDir() + "/poses.txt";
  std::ofstream(path) << "# room x y yaw\n3510 1 2 0\n3420 1 two 0\n";
  auto bad = RoomPoses::Load(path, {});
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(), path + ":3: expected 'room x y yaw' (metres, metres, radians)");
  std::ofstream(path) << "3510 1 2 0\n";
  auto missing = RoomPoses::Load(path, {"3510", "3420"});
  ASSERT_FALSE(missing.ok());
  EXPECT_NE(missing.status().message().find("3420"), std::string::npos);
  EXPECT_FALSE(RoomPoses::Load(path + ".none", {}).ok());
  std::remove(path.c_str());
}

}  // namespace
}  // namespace gda::bridge
