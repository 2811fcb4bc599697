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

TEST(TaskView, DeliveryShowsObjectPhotoAndPersonPicture) {
  store::DialogRow d;
  d.task_type = "delivery";
  d.task = {{"action", "bring"}, {"patient", "oidx_6"}, {"recipient", "b"}};
  auto v = TaskView(TheWorld(), d);
  ASSERT_EQ(v["pictures"].size(), 2u);
  EXPECT_EQ(v["pictures"][0]["url"], "/objects/oidx_6.jpg");
  EXPECT_EQ(v["pictures"][1]["url"], "/people/B.png");
  EXPECT_EQ(v["pictures"][1]["caption"], "this person");  // no names handed to the worker
}

// Regression: relocation's two maps were both captioned "the room marked X".
TEST(TaskView, RelocationCaptionsItsMapsFromAndTo) {
  store::DialogRow d;
  d.task_type = "relocation";
  d.task = {{"action", "move"}, {"patient", "oidx_6"}, {"source", "3520"}, {"goal", "3510"}};
  auto v = TaskView(TheWorld(), d);
  ASSERT_EQ(v["pictures"].size(), 3u);
  EXPECT_EQ(v["pictures"][1]["caption"], "From: the room marked X");
  EXPECT_EQ(v["pictures"][2]["caption"], "To: the room marked X");
  d.task_type = "walking";
  d.task = {{"action", "walk"}, {"goal", "3510"}};
  EXPECT_EQ(TaskView(TheWorld(), d)["pictures"][0]["caption"], "the room marked X");
}

}  // namespace
}  // namespace gda::hit
