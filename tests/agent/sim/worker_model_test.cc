// The worker calibration counted by hand on made-up dialogs, the model file's
// round trip and version check, and calibrated workers that err: a model that
// always says yes to wrong values makes the Initial agent fail where the
// oracle succeeds, and one fitted to nobody erring changes nothing.
#include "agent/sim/worker_model.h"

#include <gtest/gtest.h>

#include <fstream>

#include "agent/sim/simulation.h"
#include "tests/agent/dialog/seed_agent.h"

namespace gda::sim {
namespace {

using dialog::Role;

nlohmann::json Turn(const std::string& kind, nlohmann::json question, nlohmann::json input,
                    nlohmann::json labels = nlohmann::json::array()) {
  question["kind"] = kind;
  return {{"question", question}, {"input", input}, {"labels", labels}, {"output", {{"question", {{"kind", "x"}}}}}};
}

learning::RecordedDialog Walk(const std::string& status, std::vector<nlohmann::json> turns) {
  learning::RecordedDialog d;
  d.status = status;
  d.drawn = {{Role::kAction, "walk"}, {Role::kGoal, "3422"}};
  d.turns = std::move(turns);
  return d;
}

TEST(CalibrateWorkers, CountsConfirmationsChoicesAndQuittingByHand) {
  std::vector<learning::RecordedDialog> dialogs;
  dialogs.push_back(Walk("done", {Turn("open_task", {}, {{"kind", "text"}, {"text", "go to 3422"}}),
                                  Turn("confirm_role", {{"role", "goal"}, {"value", "3422"}}, {{"kind", "no"}}),
                                  Turn("confirm_role", {{"role", "goal"}, {"value", "3414"}}, {{"kind", "yes"}}),
                                  Turn("confirm_role", {{"role", "goal"}, {"value", "3414"}}, {{"kind", "no"}}),
                                  Turn("confirm_role", {{"role", "goal"}, {"value", "3414"}},
                                       {{"kind", "text"}, {"text", "go to 3422"}}),
                                  Turn("choose_role", {{"role", "goal"}}, {{"kind", "choice"}, {"choice", "3414"}}),
                                  Turn("choose_role", {{"role", "goal"}}, {{"kind", "choice"}, {"choice", "3422"}}),
                                  Turn("confirm_task", {{"known", {{"action", "walk"}, {"goal", "3422"}}}},
                                       {{"kind", "yes"}})}));
  dialogs.push_back(Walk("exited", {}));                                                        // left at turn 0
  dialogs.push_back(Walk("exited", {Turn("open_task", {}, {{"kind", "text"}, {"text", "hi"}})}));  // left at turn 1
  dialogs.push_back(Walk("answered", {Turn("open_task", {}, {{"kind", "text"}, {"text", "x"}})}));  // init: skipped
  WorkerModel m = CalibrateWorkers(dialogs);
  EXPECT_EQ(m.dialogs, 3);
  const AnswerRates& c = m.For("confirm_role");
  EXPECT_EQ(c.asked, 4);
  EXPECT_EQ(c.off_topic.k, 1);
  EXPECT_EQ(c.off_topic.n, 4);
  EXPECT_EQ(c.denied_right.k, 1);  // "no" to the drawn goal
  EXPECT_EQ(c.denied_right.n, 1);
  EXPECT_EQ(c.confirmed_wrong.k, 1);  // "yes" to 3414
  EXPECT_EQ(c.confirmed_wrong.n, 2);
  EXPECT_EQ(m.For("choose_role").wrong_entry.k, 1);
  EXPECT_EQ(m.For("choose_role").wrong_entry.n, 2);
  EXPECT_EQ(m.For("confirm_task").denied_right.n, 1);
  EXPECT_EQ(m.For("confirm_task").denied_right.k, 0);
  // Quitting: turn 0 reached by 3 dialogs, left by 1; turn 1 reached by 2 (one left there).
  EXPECT_DOUBLE_EQ(m.QuitChance(0), 1.0 / 3);
  EXPECT_DOUBLE_EQ(m.QuitChance(1), 1.0 / 2);
  EXPECT_DOUBLE_EQ(m.QuitChance(2), 0.0);
}

TEST(CalibrateWorkers, ConceptAnswersAreJudgedByTheOtherWorkersMajority) {
  auto label = [](bool yes) { return nlohmann::json::array({{{"predicate", "red"}, {"oidx", 3}, {"label", yes}}}); };
  auto yes_no = [&](bool yes) {
    return Turn("concept_yes_no", {{"word", "red"}, {"oidx", 3}}, {{"kind", yes ? "yes" : "no"}}, label(yes));
  };
  // Three say red, one says not: the dissenter disagrees with the other three; each
  // of the three agrees with a 2-1 majority of the others.
  std::vector<learning::RecordedDialog> dialogs = {Walk("done", {yes_no(true)}), Walk("done", {yes_no(true)}),
                                                   Walk("done", {yes_no(true)}), Walk("done", {yes_no(false)})};
  WorkerModel m = CalibrateWorkers(dialogs);
  EXPECT_EQ(m.For("concept_yes_no").disagree.n, 4);
  EXPECT_EQ(m.For("concept_yes_no").disagree.k, 1);
}

TEST(WorkerModel, RoundTripsThroughItsFileAndRefusesANewerVersion) {
  WorkerModel m;
  m.phases = {"icra-fold0"};
  m.rebuilt_by = "gda calibrate-workers ...";
  m.dialogs = 7;
  m.kinds["confirm_role"].asked = 5;
  m.kinds["confirm_role"].confirmed_wrong = {2, 4};
  m.quitting = {{0, 0, {1, 3}}, {1, 1000, {0, 9}}};
  const std::string path = testing::TempDir() + "/workers.json";
  ASSERT_TRUE(m.Save(path).ok());
  auto back = WorkerModel::Load(path);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->ToJson(), m.ToJson());
  nlohmann::json newer = m.ToJson();
  newer["version"] = WorkerModel::kVersion + 1;
  auto refused = WorkerModel::FromJson(newer);
  ASSERT_FALSE(refused.ok());
  EXPECT_EQ(refused.status().code(), StatusCode::kUnsupported);
  EXPECT_FALSE(WorkerModel::FromJson({{"magic", "something else"}, {"version", 1}}).ok());
  nlohmann::json bad = m.ToJson();
  bad["kinds"]["confirm_role"]["confirmed_wrong"] = {{"k", 5}, {"n", 4}};
  EXPECT_FALSE(WorkerModel::FromJson(bad).ok());
}

TEST(WorkerModel, TheCommittedCalibratedModelLoads) {
  auto m = WorkerModel::Load(std::string(GDA_TEST_DATA_DIR) + "/workers/calibrated.json");
  ASSERT_TRUE(m.ok()) << m.status().message();
  EXPECT_GT(m->dialogs, 1000);
  EXPECT_FALSE(m->rebuilt_by.empty());
  EXPECT_GT(m->For("confirm_role").confirmed_wrong.n, 100);
}

std::vector<StudyCommand> Commands() {
  auto c = LoadStudyCommands(std::string(GDA_TEST_FIXTURES_DIR) + "/study/commands-sample.jsonl");
  EXPECT_TRUE(c.ok());
  return c.ok() ? *c : std::vector<StudyCommand>{};
}

TEST(CalibratedWorkers, WorkersWhoConfirmEverythingMakeTheAgentFail) {
  WorkerModel yes_man;
  for (const char* kind : {"confirm_role", "confirm_task"}) yes_man.kinds[kind].confirmed_wrong = {1, 1};
  auto commands = Commands();
  SimulationOptions options;
  options.worker_model = &yes_man;
  SimulationReport r = Simulate(dialog::SeedAgent(), commands, options);
  nlohmann::json s = r.Summary();
  EXPECT_LT(s["all"]["success"].get<double>(), 0.9);
  EXPECT_EQ(s["all"]["abandoned"].get<int>(), 0);  // nobody quits in this model
}

TEST(CalibratedWorkers, WorkersWhoNeverErrAreTheOracle) {
  WorkerModel perfect;
  perfect.quitting = {{0, 1000, {0, 100}}};
  auto commands = Commands();
  SimulationOptions oracle, calibrated;
  calibrated.worker_model = &perfect;
  EXPECT_EQ(Simulate(dialog::SeedAgent(), commands, oracle).Summary(),
            Simulate(dialog::SeedAgent(), commands, calibrated).Summary());
}

TEST(CalibratedWorkers, WorkersWhoAlwaysQuitAbandonEveryDialog) {
  WorkerModel quitter;
  quitter.quitting = {{0, 1000, {1, 1}}};
  auto commands = Commands();
  SimulationOptions options;
  options.worker_model = &quitter;
  nlohmann::json s = Simulate(dialog::SeedAgent(), commands, options).Summary();
  EXPECT_EQ(s["all"]["abandoned"].get<int>(), static_cast<int>(commands.size()));
  EXPECT_EQ(s["all"]["acted"].get<int>(), 0);
}

}  // namespace
}  // namespace gda::sim
