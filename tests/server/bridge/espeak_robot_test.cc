#include "server/bridge/espeak_robot.h"

#include <gtest/gtest.h>
#include <sys/stat.h>

#include <fstream>
#include <sstream>

namespace gda::bridge {
namespace {

class Quiet : public Robot {
 public:
  std::vector<std::string> said;
  void Say(const std::string& text) override { said.push_back(text); }
  std::optional<RobotEvent> Listen(Millis) override { return std::nullopt; }
  std::vector<int> TableObjects() override { return {}; }
  StepOutcome Execute(const Step&, const RoomPoses&) override { return {}; }
};

// A stand-in espeak-ng that writes its arguments, one per line, to a file.
std::string FakeEspeak(const std::string& out) {
  const std::string path = ::testing::TempDir() + "/fake-espeak.sh";
  std::ofstream(path) << "#!/bin/sh\nfor a in \"$@\"; do echo \"$a\"; done >> " << out << "\n";
  chmod(path.c_str(), 0755);
  return path;
}

TEST(EspeakRobot, SpeaksTheTextAsOneArgumentWithoutAShell) {
  const std::string out = ::testing::TempDir() + "/espeak-args.txt";
  std::remove(out.c_str());
  Quiet inner;
  EspeakRobot robot(inner, FakeEspeak(out));
  robot.Say("-v is not a flag; $(rm -rf /) is not run");
  ASSERT_EQ(inner.said.size(), 1u) << "the robot inside still gets the words";
  std::ifstream in(out);
  std::stringstream args;
  args << in.rdbuf();
  EXPECT_EQ(args.str(), "--\n-v is not a flag; $(rm -rf /) is not run\n");
}

TEST(EspeakRobot, AMissingProgramIsLoggedNotFatal) {
  Quiet inner;
  EspeakRobot robot(inner, "/nonexistent/espeak-ng");
  robot.Say("hello");
  EXPECT_EQ(inner.said.size(), 1u);
}

}  // namespace
}  // namespace gda::bridge
