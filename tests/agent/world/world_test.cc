#include "agent/world/world.h"

#include <gtest/gtest.h>

namespace gda::world {
namespace {

WorldPaths TestPaths() { return {GDA_TEST_DATA_DIR, GDA_TEST_HITS_DIR}; }

TEST(World, LoadsTheBuiltInWorld) {
  auto world = World::Load(TestPaths());
  ASSERT_TRUE(world.ok()) << world.status().message();
  EXPECT_EQ(world->predicates().size(), 81u);
  EXPECT_EQ(world->annotations().size(), 1944u);
  nlohmann::json s = world->Summary();
  EXPECT_EQ(s["rooms"], 26);
  EXPECT_EQ(s["people"], 9);
  EXPECT_EQ(s["objects"], 32);
  EXPECT_EQ(s["contexts"].size(), 17u);
  EXPECT_EQ(s["annotated_objects"], 24);
  EXPECT_EQ(s["tasks"]["walking"]["train"], 18);
  EXPECT_EQ(s["tasks"]["delivery"]["test"], 15);
  EXPECT_EQ(s["tasks"]["relocation"]["init"], 520);
}

TEST(World, AnnotationsCoverOnlyNonTestObjects) {
  auto world = World::Load(TestPaths());
  ASSERT_TRUE(world.ok());
  for (const Annotation& a : world->annotations()) {
    EXPECT_NE(world->objects().Find(a.oidx)->split, "test") << a.oidx;
  }
}

TEST(World, TasksNameTheirRoles) {
  auto world = World::Load(TestPaths());
  ASSERT_TRUE(world.ok());
  const TaskSplit* walking = world->FindSplit("walking", "init");
  ASSERT_NE(walking, nullptr);
  EXPECT_EQ(walking->tasks[0].ToString(), "action:walk;goal:3508");
  const TaskSplit* moving = world->FindSplit("relocation", "init");
  EXPECT_EQ(moving->tasks[0].ToString(), "action:move;patient:oidx_11;source:3402;goal:3510");
}

}  // namespace
}  // namespace gda::world
