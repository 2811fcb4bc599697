// The report's figures counted by hand: success among dialogs that acted with
// abandoned ones apart, clarification questions, Likert items, the baseline,
// Welch's t-test against a value integrated independently, workers' agreement
// and flags; and the approval decisions with their reasons.
#include "server/report/report_figures.h"

#include <gtest/gtest.h>

#include "server/report/approval.h"

namespace gda::report {
namespace {

using dialog::Role;

TEST(WelchTest, MatchesAnIndependentlyIntegratedStudentsT) {
  // t = -1.8974, df = 5.882; p by Simpson integration of the t density: 0.107531.
  Welch w = WelchTest({1, 2, 3, 4, 5}, {2, 4, 6, 8, 10});
  ASSERT_TRUE(w.valid);
  EXPECT_NEAR(w.t, -1.8973665961, 1e-9);
  EXPECT_NEAR(w.df, 5.8823529412, 1e-9);
  EXPECT_NEAR(w.p, 0.1075312, 1e-6);
  EXPECT_FALSE(WelchTest({1}, {1, 2}).valid);
  EXPECT_FALSE(WelchTest({1, 1}, {1, 1}).valid);  // no variance
}

nlohmann::json Asked(const std::string& kind) { return {{"output", {{"question", {{"kind", kind}}}}}}; }

learning::RecordedDialog Dialog(int64_t assignment, const std::string& worker, const std::string& action,
                                const std::string& status, std::optional<bool> right, int questions) {
  learning::RecordedDialog d;
  d.assignment = assignment;
  d.worker = worker;
  d.phase = "p";
  d.condition = "initial";
  d.status = status;
  d.drawn = {{Role::kAction, action}, {Role::kGoal, "3422"}};
  if (right) d.performed = *right ? d.drawn : dialog::TaskValues{{Role::kAction, action}, {Role::kGoal, "3414"}};
  for (int i = 0; i < questions; ++i) d.turns.push_back(Asked("confirm_role"));
  d.turns.push_back(Asked("concept_yes_no"));  // not a clarification question
  if (right) d.turns.push_back(Asked("done"));
  return d;
}

store::ResearchData Data() {
  store::ResearchData data;
  data.assignments = {{1, "A1", "", "w1", "p", "mturk", "initial", "s", "submitted", "CODE1", ""},
                      {2, "A2", "", "w2", "p", "mturk", "initial", "s", "submitted", "CODE2", ""},
                      {3, "A3", "", "w3", "p", "mturk", "initial", "s", "tasks", "", ""}};
  data.dialogs = {Dialog(1, "w1", "walk", "done", true, 2), Dialog(1, "w1", "walk", "done", true, 4),
                  Dialog(2, "w2", "walk", "done", false, 1), Dialog(3, "w3", "walk", "exited", std::nullopt, 0)};
  store::StoredSurvey s1{1, "w1", "p", "initial", {}, ""}, s2{2, "w2", "p", "initial", {}, ""};
  s1.likert[0] = 7;
  s2.likert[0] = 4;
  data.surveys = {s1, s2};
  return data;
}

TEST(ComputeFigures, SuccessAmongDialogsThatActedAbandonedApart) {
  ReportFigures f = ComputeFigures(Data(), {"p"}, {});
  const ConditionFigures* c = f.Find("p", "initial");
  ASSERT_NE(c, nullptr);
  const SuccessCell& walk = c->cells.at("walk");
  EXPECT_EQ(walk.dialogs, 4);
  EXPECT_EQ(walk.acted, 3);
  EXPECT_EQ(walk.abandoned, 1);
  EXPECT_EQ(walk.succeeded, 2);
  EXPECT_DOUBLE_EQ(walk.Success(), 2.0 / 3);
  EXPECT_DOUBLE_EQ(walk.MeanClarification(), 3.0);  // (2 + 4) / 2, concept questions and the end left out
  EXPECT_EQ(c->likert[0], (std::vector<double>{7, 4}));
  EXPECT_EQ(f.baseline, "p/initial");
  nlohmann::json j = f.PhasesJson();
  EXPECT_EQ(j["phases"]["p"]["walk"]["dialogs"], 4);
  EXPECT_DOUBLE_EQ(j["phases"]["p"]["all"]["success"].get<double>(), 2.0 / 3);
  EXPECT_EQ(j["phases"]["p"]["bring"]["dialogs"], 0);
}

TEST(ComputeFigures, WorkersBelowTheAgreementThresholdAreFlagged) {
  store::ResearchData data = Data();
  auto label = [](const std::string& p, int o, bool yes) {
    return nlohmann::json{{"labels", {{{"predicate", p}, {"oidx", o}, {"label", yes}}}}};
  };
  // w1 and w2 agree on five objects; w3 says the opposite every time.
  for (int o = 0; o < 5; ++o) {
    data.dialogs[0].turns.push_back(label("red", o, true));
    data.dialogs[2].turns.push_back(label("red", o, true));
    data.dialogs[3].turns.push_back(label("red", o, false));
  }
  ReportFigures f = ComputeFigures(data, {"p"}, {"", 0.6, 5});
  ASSERT_EQ(f.workers.size(), 3u);
  EXPECT_FALSE(f.workers[0].flagged);
  EXPECT_EQ(f.workers[2].worker, "w3");
  EXPECT_TRUE(f.workers[2].flagged);
  EXPECT_EQ(f.workers[2].decided, 5);
  EXPECT_DOUBLE_EQ(f.workers[2].Agreement(), 0.0);
}

TEST(Approval, EveryRowHasADecisionAndItsReason) {
  store::ResearchData data = Data();
  ReportFigures f = ComputeFigures(data, {"p"}, {});
  std::vector<BatchRow> batch = {
      {{"AssignmentId", "A1"}, {"WorkerId", "w1"}, {"AssignmentStatus", "Submitted"}, {"Answer.completionCode", "CODE1"}},
      {{"AssignmentId", "A2"}, {"WorkerId", "w2"}, {"AssignmentStatus", "Submitted"}, {"Answer.completionCode", "nope"}},
      {{"AssignmentId", "A3"}, {"WorkerId", "w3"}, {"AssignmentStatus", "Submitted"}, {"Answer.completionCode", ""}},
      {{"AssignmentId", "A9"}, {"WorkerId", "w9"}, {"AssignmentStatus", "Submitted"}, {"Answer.completionCode", "X"}},
      {{"AssignmentId", "A1"}, {"WorkerId", "w1"}, {"AssignmentStatus", "Approved"}, {"Answer.completionCode", "CODE1"}}};
  Approval a = Decide(batch, data, f, {});
  ASSERT_EQ(a.decisions.size(), 5u);
  EXPECT_TRUE(a.decisions[0].approve);
  EXPECT_NE(a.decisions[0].reason.find("code matches"), std::string::npos);
  EXPECT_FALSE(a.decisions[1].approve);
  EXPECT_NE(a.decisions[1].reason.find("wrong completion code"), std::string::npos);
  EXPECT_NE(a.decisions[2].reason.find("missing completion code"), std::string::npos);
  EXPECT_NE(a.decisions[3].reason.find("never served"), std::string::npos);
  EXPECT_FALSE(a.decisions[4].decided);
  for (const Decision& d : a.decisions) EXPECT_FALSE(d.reason.empty());
  ASSERT_EQ(a.bonus.size(), 1u);  // w1: both tasks done right
  EXPECT_EQ(a.bonus[0].worker, "w1");
}

TEST(Approval, NoFinishedDialogAndTheAttentionRuleReject) {
  store::ResearchData data = Data();
  data.assignments[2].completion_code = "CODE3";  // issued, but its one dialog has no worker turn
  data.dialogs[3].turns.clear();
  for (int o = 0; o < 5; ++o) {
    data.dialogs[0].turns.push_back({{"labels", {{{"predicate", "red"}, {"oidx", o}, {"label", true}}}}});
    data.dialogs[1].turns.push_back({{"labels", {{{"predicate", "red"}, {"oidx", o}, {"label", true}}}}});
    data.dialogs[2].turns.push_back({{"labels", {{{"predicate", "red"}, {"oidx", o}, {"label", false}}}}});
  }
  ReportFigures f = ComputeFigures(data, {"p"}, {"", 0.6, 5});
  ApprovalOptions options;
  options.reject_below_agreement = 0.5;
  std::vector<BatchRow> batch = {
      {{"AssignmentId", "A2"}, {"WorkerId", "w2"}, {"Answer.completionCode", "CODE2"}},
      {{"AssignmentId", "A3"}, {"WorkerId", "w3"}, {"Answer.completionCode", "CODE3"}}};
  Approval a = Decide(batch, data, f, options);
  EXPECT_NE(a.decisions[0].reason.find("failed attention rule"), std::string::npos) << a.decisions[0].reason;
  EXPECT_NE(a.decisions[1].reason.find("no finished dialog"), std::string::npos) << a.decisions[1].reason;
  ASSERT_EQ(a.block.size(), 1u);
  EXPECT_EQ(a.block[0].worker, "w2");
}

}  // namespace
}  // namespace gda::report
