#include "agent/dialog/command_eval.h"

#include <gtest/gtest.h>

#include "agent/semantics/ontology.h"

namespace gda::dialog {
namespace {

Reading Grounded(std::vector<std::pair<std::string, double>> groundings, double weight = 1) {
  Reading r;
  r.weight = weight;
  r.groundings = std::move(groundings);
  return r;
}

const semantics::Ontology& RealOntology() {
  static semantics::Ontology* ont = [] {
    auto o = semantics::Ontology::Load(std::string(GDA_TEST_DATA_DIR) + "/parsing/ont.lex");
    EXPECT_TRUE(o.ok()) << o.status().message();
    return new semantics::Ontology(std::move(*o));
  }();
  return *ont;
}

TEST(CommandPair, ParsesAStudyLine) {
  auto p = ParseCommandPair(
      R"({"task": {"action": "bring", "recipient": "p", "patient": "oidx_11"}, "command": "give the yellow can to peggy",)"
      R"( "rephrasings": [], "role_answers": [{"role": "patient", "utterance": "yellow can"}]})");
  ASSERT_TRUE(p.ok()) << p.status().message();
  EXPECT_EQ(p->command, "give the yellow can to peggy");
  EXPECT_EQ(p->task, (TaskValues{{Role::kAction, "bring"}, {Role::kPatient, "oidx_11"}, {Role::kRecipient, "p"}}));
  ASSERT_EQ(p->role_answers.size(), 1u);
  EXPECT_EQ(p->role_answers[0].role, Role::kPatient);
  EXPECT_EQ(p->role_answers[0].utterance, "yellow can");
}

TEST(CommandPair, RejectsBadLines) {
  EXPECT_FALSE(ParseCommandPair("{not json").ok());
  EXPECT_FALSE(ParseCommandPair(R"({"command": "go"})").ok());
  EXPECT_FALSE(ParseCommandPair(R"({"task": {"action": "walk", "colour": "red"}, "command": "go"})").ok());
  EXPECT_FALSE(ParseCommandPair(R"({"task": {"goal": "3422"}, "command": "go"})").ok());
}

TEST(CommandPair, LoadReportsTheLine) {
  auto pairs = LoadCommandPairs(std::string(GDA_TEST_FIXTURES_DIR) + "/study/commands-sample.jsonl");
  ASSERT_TRUE(pairs.ok()) << pairs.status().message();
  EXPECT_EQ(pairs->size(), 60u);
  auto missing = LoadCommandPairs("/nonexistent/pairs.jsonl");
  EXPECT_FALSE(missing.ok());
}

TEST(TopAction, TakesTheFirstActionOfTheBestReading) {
  Understanding u;
  u.readings = {Grounded({{"3414", 0.9}}, 0.6), Grounded({{"move(oidx_11, 3510, 3416)", 0.7}, {"walk(3414)", 0.3}}, 0.4)};
  EXPECT_EQ(TopAction(u), (TaskValues{{Role::kAction, "move"}, {Role::kPatient, "oidx_11"}, {Role::kSource, "3510"},
                                      {Role::kGoal, "3416"}}));
  EXPECT_TRUE(TopAction(Understanding{}).empty());
}

TEST(TopAnswer, FirstAtomOfAFittingType) {
  Understanding u;
  u.readings = {Grounded({{"b", 0.8}, {"3414", 0.2}}), Grounded({{"walk(3512)", 1.0}})};
  EXPECT_EQ(TopAnswer(u, Role::kRecipient, RealOntology()), "b");
  EXPECT_EQ(TopAnswer(u, Role::kGoal, RealOntology()), "3414");
  EXPECT_EQ(TopAnswer(u, Role::kPatient, RealOntology()), "");
  EXPECT_EQ(TopAnswer(u, Role::kAction, RealOntology()), "walk");
  Understanding go;  // "go to the lounge" answering a goal question
  go.readings = {Grounded({{"walk(3514)", 1.0}})};
  EXPECT_EQ(TopAnswer(go, Role::kGoal, RealOntology()), "3514");
}

TEST(TopAction, TiedGroundingsKeepOnlyWhatTheyAgreeOn) {
  Understanding u;  // "give the yellow can to peggy" with untrained concept models
  u.readings = {Grounded({{"bring(oidx_6, p)", 0.25}, {"bring(oidx_11, p)", 0.25}, {"bring(oidx_12, b)", 0.2}})};
  EXPECT_EQ(TopAction(u), (TaskValues{{Role::kAction, "bring"}, {Role::kRecipient, "p"}}));
  Understanding office;  // "go to the office": eleven rooms tie
  office.readings = {Grounded({{"walk(3402)", 0.5}, {"walk(3404)", 0.5}})};
  EXPECT_EQ(TopAction(office), (TaskValues{{Role::kAction, "walk"}}));
  Understanding ans;
  ans.readings = {Grounded({{"3402", 0.5}, {"3404", 0.5}})};
  EXPECT_EQ(TopAnswer(ans, Role::kGoal, RealOntology()), "");
}

TEST(BeliefArgmax, UnknownIsNotAValue) {
  Understanding u;
  u.bx[Role::kAction] = {{"walk", 0.7}, {kUnknownValue, 0.3}};
  u.bx[Role::kGoal] = {{"3414", 0.2}, {"3416", 0.2}, {kUnknownValue, 0.6}};
  EXPECT_EQ(BeliefArgmax(u), (TaskValues{{Role::kAction, "walk"}}));
  u.bx[Role::kGoal] = {{"3414", 0.4}, {"3416", 0.4}, {kUnknownValue, 0.2}};  // tied: not named
  EXPECT_EQ(BeliefArgmax(u), (TaskValues{{Role::kAction, "walk"}}));
  u.bx[Role::kGoal] = {{"3414", 0.3}, {"3416", 0.5}, {kUnknownValue, 0.2}};
  EXPECT_EQ(BeliefArgmax(u), (TaskValues{{Role::kAction, "walk"}, {Role::kGoal, "3416"}}));
}

TEST(CommandEvaluation, ARightActionWithAWrongGoalEarnsNoRole) {
  CommandEvaluation e;
  TaskValues walk{{Role::kAction, "walk"}, {Role::kGoal, "3422"}};
  e.AddCommand(walk, {{Role::kAction, "walk"}, {Role::kGoal, "3414"}}, {}, true);
  EXPECT_EQ(e.Commands("all").roles.correct, 0);
  EXPECT_DOUBLE_EQ(e.Commands("all").roles.F1(), 0.0);
  EXPECT_EQ(e.Commands("all").action_right, 1);
}

TEST(CommandEvaluation, BeliefWithAnExtraRoleIsNotExact) {
  CommandEvaluation e;
  TaskValues walk{{Role::kAction, "walk"}, {Role::kGoal, "3422"}};
  e.AddCommand(walk, {}, {{Role::kAction, "walk"}, {Role::kGoal, "3422"}, {Role::kPatient, "oidx_6"}}, false);
  e.AddCommand(walk, {}, walk, false);
  EXPECT_EQ(e.Commands("all").belief_exact, 1);
}

TEST(CommandEvaluation, CountsByHand) {
  CommandEvaluation e;
  TaskValues walk{{Role::kAction, "walk"}, {Role::kGoal, "3422"}};
  TaskValues bring{{Role::kAction, "bring"}, {Role::kPatient, "oidx_6"}, {Role::kRecipient, "b"}};
  e.AddCommand(walk, walk, walk, true);                                             // right: 2/2
  e.AddCommand(walk, {{Role::kAction, "walk"}, {Role::kGoal, "3414"}}, {}, true);  // action only: 1 of 2
  e.AddCommand(bring, {{Role::kAction, "walk"}, {Role::kGoal, "3414"}}, {}, true); // nothing right: 0 of 2, gold 3
  e.AddCommand(bring, {}, {}, false);                                               // no parse: gold 3
  const Tally& all = e.Commands("all");
  EXPECT_EQ(all.n, 4);
  EXPECT_EQ(all.exact, 1);
  EXPECT_EQ(all.belief_exact, 1);
  EXPECT_EQ(all.parsed, 3);
  // Roles without the action: gold 1 + 1 + 2 + 2, predicted one goal in each of the three parsed.
  EXPECT_EQ(all.roles.gold, 6);
  EXPECT_EQ(all.roles.predicted, 3);
  EXPECT_EQ(all.roles.correct, 1);
  EXPECT_DOUBLE_EQ(all.roles.Precision(), 1.0 / 3);
  EXPECT_DOUBLE_EQ(all.roles.Recall(), 1.0 / 6);
  EXPECT_DOUBLE_EQ(all.roles.F1(), 2 * (1.0 / 3) * (1.0 / 6) / (1.0 / 3 + 1.0 / 6));
  EXPECT_EQ(all.action_right, 2);
  EXPECT_EQ(e.Commands("walk").n, 2);
  EXPECT_EQ(e.Commands("walk").exact, 1);
  EXPECT_EQ(e.Commands("bring").roles.correct, 0);
  EXPECT_EQ(e.Commands("move").n, 0);

  e.AddAnswer(Role::kGoal, "3422", "3422", true);
  e.AddAnswer(Role::kGoal, "3422", "", false);
  e.AddAnswer(Role::kPatient, "oidx_6", "oidx_11", true);
  EXPECT_EQ(e.Answers("all").n, 3);
  EXPECT_EQ(e.Answers("all").exact, 1);
  EXPECT_EQ(e.Answers("goal").roles.predicted, 1);
  EXPECT_EQ(e.Answers("goal").roles.gold, 2);

  nlohmann::json j = e.ToJson();
  EXPECT_DOUBLE_EQ(j["commands"]["all"]["exact"].get<double>(), 0.25);
  EXPECT_DOUBLE_EQ(j["commands"]["walk"]["role_f1"].get<double>(), 0.5);  // the goal right once of twice
  EXPECT_DOUBLE_EQ(j["commands"]["all"]["no_parse"].get<double>(), 0.25);
  EXPECT_TRUE(j["answers"].contains("patient"));
}

TEST(CommandEvaluation, LatencyPercentilesByNearestRank) {
  CommandEvaluation e;
  EXPECT_EQ(e.LatencyPercentile(0.5), 0);
  for (int i = 1; i <= 100; ++i) e.AddLatency(i);
  EXPECT_EQ(e.LatencyPercentile(0.5), 50);
  EXPECT_EQ(e.LatencyPercentile(0.99), 99);
  EXPECT_EQ(e.LatencyPercentile(1.0), 100);
}

}  // namespace
}  // namespace gda::dialog
