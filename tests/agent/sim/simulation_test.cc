// Whole dialogs of the Initial agent with simulated workers on 60 real study
// commands: every task gets done, no question is asked twice in a row, and the
// same seed gives the same figures.
#include "agent/sim/simulation.h"
#include "agent/sim/simulated_worker.h"

#include <gtest/gtest.h>

#include <fstream>

#include "agent/util/strings.h"
#include "tests/agent/dialog/seed_agent.h"

namespace gda::sim {
namespace {

std::vector<StudyCommand> Commands() {
  auto c = LoadStudyCommands(std::string(GDA_TEST_FIXTURES_DIR) + "/study/commands-sample.jsonl");
  EXPECT_TRUE(c.ok()) << c.status().message();
  return c.ok() ? *c : std::vector<StudyCommand>{};
}

TEST(Simulation, EveryTaskOfTheFixtureCommandsGetsDone) {
  SimulationReport r = Simulate(dialog::SeedAgent(), Commands(), {});
  ASSERT_EQ(r.dialogs.size(), 60u);
  for (const DialogOutcome& d : r.dialogs) {
    EXPECT_TRUE(d.success) << d.transcript;
    EXPECT_FALSE(d.gave_up) << d.transcript;
    EXPECT_LE(d.turns, SimulatedWorker::kPatienceTurns);
    EXPECT_EQ(d.perception_questions, 3) << d.transcript;  // the active-learning budget, used
  }
  nlohmann::json s = r.Summary();
  EXPECT_DOUBLE_EQ(s["all"]["success_rate"].get<double>(), 1.0);
  // Navigation needs far fewer questions than relocation.
  EXPECT_LT(s["walking"]["clarification_questions"].get<double>(), s["relocation"]["clarification_questions"].get<double>());
}

TEST(Simulation, NoQuestionIsAskedTwiceInARow) {
  SimulationReport r = Simulate(dialog::SeedAgent(), Commands(), {});
  for (const DialogOutcome& d : r.dialogs) {
    std::string previous;
    for (const std::string& line : Split(d.transcript, '\n')) {
      if (!StartsWith(line, "agent: ")) continue;
      EXPECT_NE(line, previous) << d.transcript;
      previous = line;
    }
  }
}

TEST(Simulation, SameSeedSameFigures) {
  auto commands = Commands();
  SimulationReport a = Simulate(dialog::SeedAgent(), commands, {{10, 3, 27, 7, 18, 2, 20, 17}, 5});
  SimulationReport b = Simulate(dialog::SeedAgent(), commands, {{10, 3, 27, 7, 18, 2, 20, 17}, 5});
  EXPECT_EQ(a.Summary(), b.Summary());
  for (size_t i = 0; i < a.dialogs.size(); ++i) EXPECT_EQ(a.dialogs[i].transcript, b.dialogs[i].transcript);
}

// Regression: one wrong "no" was a dead end (the denied value never came
// back) and dialogs ran to the 30-turn exit. A truthful worker who slips once
// per dialog still gets every task done.
TEST(Simulation, OneWrongNoPerDialogIsNoDeadEnd) {
  SimulationOptions options;
  options.wrong_noes = 1;
  SimulationReport r = Simulate(dialog::SeedAgent(), Commands(), options);
  int denied = 0;
  for (const DialogOutcome& d : r.dialogs) {
    EXPECT_TRUE(d.success) << d.transcript;
    EXPECT_FALSE(d.gave_up) << d.transcript;
    denied += d.transcript.find("\"kind\":\"no\"") != std::string::npos;
  }
  EXPECT_GT(denied, 50) << "most dialogs exercised a wrong no";
}

// Three slips in one dialog (every one of its first three right confirmations
// denied) still leave a way to the task: the value comes back by name or list.
TEST(Simulation, ThreeWrongNoesPerDialogAreNoDeadEnd) {
  SimulationOptions options;
  options.wrong_noes = 3;
  SimulationReport r = Simulate(dialog::SeedAgent(), Commands(), options);
  for (const DialogOutcome& d : r.dialogs) {
    EXPECT_TRUE(d.success) << d.transcript;
    EXPECT_FALSE(d.gave_up) << d.transcript;
  }
}

TEST(Simulation, MalformedCommandsFileNamesTheLine) {
  const std::string path = testing::TempDir() + "/bad_commands.jsonl";
  std::ofstream(path) << "{\"task\": {\"action\": \"walk\", \"goal\": \"3402\"}, \"command\": \"go\"}\n{\"task\": 3}\n";
  auto c = LoadStudyCommands(path);
  ASSERT_FALSE(c.ok());
  EXPECT_NE(c.status().message().find("bad_commands.jsonl:2:"), std::string::npos) << c.status().message();
}

}  // namespace
}  // namespace gda::sim
