#include "server/hit/hit_plan.h"

#include <gtest/gtest.h>

namespace gda::hit {
namespace {

const world::World& TheWorld() {
  static world::World w = *world::World::Load(world::WorldPaths::Default());
  return w;
}

TEST(DrawDialogs, PaperShapeIsWalkDeliverRelocateInOrder) {
  store::PhaseRow p;
  p.shape = "paper";
  p.split = "train";
  auto d = DrawDialogs(p, TheWorld(), 7);
  ASSERT_TRUE(d.ok()) << d.status().message();
  ASSERT_EQ(d->size(), 3u);
  EXPECT_EQ((*d)[0].task_type, "walking");
  EXPECT_EQ((*d)[1].task_type, "delivery");
  EXPECT_EQ((*d)[2].task_type, "relocation");
  EXPECT_EQ((*d)[1].task["action"], "bring");
  auto again = DrawDialogs(p, TheWorld(), 7);
  EXPECT_EQ((*again)[2].task, (*d)[2].task);  // the seed decides
}

TEST(DrawDialogs, RandomShapeDrawsOneTask) {
  store::PhaseRow p;
  p.shape = "random";
  p.split = "test";
  auto d = DrawDialogs(p, TheWorld(), 3);
  ASSERT_TRUE(d.ok());
  EXPECT_EQ(d->size(), 1u);
}

// The task's view as the state message carries it, read back.
nlohmann::json TaskViewJson(const store::DialogRow& d) {
  std::string text;
  WriteTaskView(TheWorld(), d, &text);
  return nlohmann::json::parse(text);  // throws (failing the test) on invalid JSON
}

TEST(TaskView, DeliveryShowsObjectPhotoAndPersonPicture) {
  store::DialogRow d;
  d.task_type = "delivery";
  d.task = {{"action", "bring"}, {"patient", "oidx_6"}, {"recipient", "b"}};
  d.position = 1;
  auto v = TaskViewJson(d);
  EXPECT_EQ(v["position"], 1);
  EXPECT_EQ(v["type"], "delivery");
  EXPECT_EQ(v["status"], "pending");
  EXPECT_EQ(v["text"], "Get the robot to bring the object shown to the person shown.");
  ASSERT_EQ(v["pictures"].size(), 2u);
  EXPECT_EQ(v["pictures"][0]["role"], "patient");
  EXPECT_EQ(v["pictures"][0]["kind"], "object");
  EXPECT_EQ(v["pictures"][1]["kind"], "person");
  EXPECT_EQ(v["pictures"][0]["url"], "/objects/oidx_6.jpg");
  EXPECT_EQ(v["pictures"][1]["url"], "/people/B.png");
  EXPECT_EQ(v["pictures"][1]["caption"], "this person");  // no names handed to the worker
}

// Regression: relocation's two maps were both captioned "the room marked X".
TEST(TaskView, RelocationCaptionsItsMapsFromAndTo) {
  store::DialogRow d;
  d.task_type = "relocation";
  d.task = {{"action", "move"}, {"patient", "oidx_6"}, {"source", "3520"}, {"goal", "3510"}};
  auto v = TaskViewJson(d);
  ASSERT_EQ(v["pictures"].size(), 3u);
  EXPECT_EQ(v["pictures"][1]["caption"], "From: the room marked X");
  EXPECT_EQ(v["pictures"][2]["caption"], "To: the room marked X");
  d.task_type = "walking";
  d.task = {{"action", "walk"}, {"goal", "3510"}};
  EXPECT_EQ(TaskViewJson(d)["pictures"][0]["caption"], "the room marked X");
}

}  // namespace
}  // namespace gda::hit
