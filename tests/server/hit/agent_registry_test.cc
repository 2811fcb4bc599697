// The registry's loads against a real world and the Initial agent: a snapshot
// that takes long to read must not hold up workers whose agent is loaded.
#include "server/hit/agent_registry.h"

#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <future>
#include <thread>

namespace gda::hit {
namespace {

using namespace std::chrono_literals;

TEST(AgentRegistry, ASnapshotBeingLoadedDoesNotHoldUpALoadedAgent) {
  auto world = world::World::Load(world::WorldPaths::Default());
  ASSERT_TRUE(world.ok()) << world.status().message();
  const auto dir = std::filesystem::temp_directory_path() / "agent_registry_slow_snapshot";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir / "slow");
  // The snapshot's manifest is a pipe: its load blocks reading it until the test writes.
  const std::string manifest = (dir / "slow" / "manifest.json").string();
  ASSERT_EQ(mkfifo(manifest.c_str(), 0600), 0);
  AgentRegistry registry(std::make_shared<const world::World>(std::move(*world)), dir.string());
  ASSERT_TRUE(registry.Preload("seed").ok());

  auto slow = std::async(std::launch::async, [&] { return registry.Preload("slow"); });
  // The load has opened the pipe once a writer can open it without waiting.
  int fd = -1;
  for (int i = 0; i < 500 && fd < 0; ++i) {
    fd = open(manifest.c_str(), O_WRONLY | O_NONBLOCK);
    if (fd < 0) std::this_thread::sleep_for(10ms);
  }
  ASSERT_GE(fd, 0) << "the snapshot's load never opened its manifest";
  // Now reading it: a worker of the loaded agent gets it meanwhile.
  auto seed = std::async(std::launch::async, [&] { return registry.Get("seed"); });
  const bool served = seed.wait_for(10s) == std::future_status::ready;
  EXPECT_TRUE(served) << "Get of a loaded agent waited for another snapshot's load";
  EXPECT_EQ(slow.wait_for(0s), std::future_status::timeout) << "the slow load ended before its manifest was written";

  ASSERT_EQ(write(fd, "cut", 3), 3);
  close(fd);
  const Status s = slow.get();
  EXPECT_FALSE(s.ok());
  EXPECT_NE(s.message().find("manifest.json"), std::string::npos) << s.message();
  if (served) {
    EXPECT_NE(seed.get(), nullptr);
  }
  // The failure is not remembered past the files' repair: a later load tries again.
  std::filesystem::remove(manifest);
  EXPECT_NE(registry.Preload("slow").message().find("no manifest.json"), std::string::npos);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace gda::hit
