#include "agent/dialog/policy.h"

#include <gtest/gtest.h>

namespace gda::dialog {
namespace {

RoleCandidates Small() {
  RoleCandidates c;
  c.items = {"oidx_6", "oidx_11"};
  c.people = {"b", "m"};
  c.rooms = {"3402", "3404", "3406", "3408", "3410", "3412", "3414", "3416", "3418", "3502"};  // too many for a short list
  return c;
}

// Move known with confidence, its source unknown.
BeliefState MoveWithoutSource() {
  BeliefState b(Small(), BeliefConfig{});
  b.Confirm(Role::kAction, "move");
  b.Confirm(Role::kPatient, "oidx_6");
  b.Confirm(Role::kGoal, "3408");
  return b;
}

TEST(NextQuestion, OpenQuestionWhileAnswersSettleTheRole) {
  PolicyMemory m;
  m.open_asked[Role::kSource] = 2;  // asked twice, each answer settled it for a while
  Question q = NextQuestion(MoveWithoutSource(), PolicyConfig{}, m);
  EXPECT_EQ(q.kind, QuestionKind::kOpenRole);
  EXPECT_EQ(q.role, Role::kSource);
}

// Regression: a trained agent read "mallory 's office" (the source) as a new
// walking command, the command undid the source, and the simulated worker went
// round source -> task -> goal until the 30-turn exit. No question failed, so
// no list was offered; counting every open question of the dialog ends it.
TEST(NextQuestion, ACycleOfOpenQuestionsEndsInAChoiceList) {
  PolicyMemory m;
  m.open_asked[Role::kSource] = 4;
  Question q = NextQuestion(MoveWithoutSource(), PolicyConfig{}, m);
  EXPECT_EQ(q.kind, QuestionKind::kChooseRole);
  EXPECT_EQ(q.role, Role::kSource);
  EXPECT_FALSE(q.options.empty());
}

TEST(NextQuestion, TheTaskIsAskedOpenlyAtMostThreeTimes) {
  BeliefState b(Small(), BeliefConfig{});
  PolicyMemory m;
  EXPECT_EQ(NextQuestion(b, PolicyConfig{}, m).kind, QuestionKind::kOpenTask);
  m.open_asked[Role::kAction] = 3;  // answered each time, undone each time
  Question q = NextQuestion(b, PolicyConfig{}, m);
  EXPECT_NE(q.kind, QuestionKind::kOpenTask);
  EXPECT_NE(q.kind, QuestionKind::kRephraseTask);
}

// Regression: after one wrong "no" the right value was missing from every list.
TEST(NextQuestion, AChoiceListStillOffersADeniedValueLast) {
  BeliefState b(Small(), BeliefConfig{});
  b.Confirm(Role::kAction, "bring");
  b.Confirm(Role::kRecipient, "m");
  b.Update({{Role::kPatient, {{"oidx_6", 1.0}}}}, 0.5);
  b.Deny(Role::kPatient, "oidx_6");
  PolicyMemory m;
  m.failed_open[Role::kPatient] = 2;
  Question q = NextQuestion(b, PolicyConfig{}, m);
  ASSERT_EQ(q.kind, QuestionKind::kChooseRole);
  EXPECT_EQ(q.options, (std::vector<std::string>{"oidx_11", "oidx_6"}));
  b.Confirm(Role::kPatient, "oidx_6");  // the worker picks it
  EXPECT_EQ(NextQuestion(b, PolicyConfig{}, m).kind, QuestionKind::kDone);
}

TEST(NextQuestion, AShortListOffersTheValuesTheWorkerNamed) {
  BeliefState b(Small(), BeliefConfig{});
  b.Confirm(Role::kAction, "walk");
  b.Update({{Role::kGoal, {{"3402", 1.0}}}}, 0.5);  // named
  b.Deny(Role::kGoal, "3402");                      // a slip
  b.Update({{Role::kGoal, {{"3404", 0.5}, {"3406", 0.5}}}}, 0.5);  // "the lounge"
  Question q = NextQuestion(b, PolicyConfig{}, PolicyMemory{});
  ASSERT_EQ(q.kind, QuestionKind::kChooseRole);
  EXPECT_EQ(q.variant, 1);
  EXPECT_EQ(q.options, (std::vector<std::string>{"3404", "3406", "3402"}));
}

TEST(PolicyMemory, RoundTripsAndReadsStatesSavedBeforeTheCount) {
  PolicyMemory m;
  m.failed_open[Role::kGoal] = 1;
  m.open_asked[Role::kGoal] = 3;
  PolicyMemory back = PolicyMemory::FromJson(m.ToJson());
  EXPECT_EQ(back.open_asked, m.open_asked);
  EXPECT_EQ(back.failed_open, m.failed_open);
  nlohmann::json old = m.ToJson();
  old.erase("open_asked");
  EXPECT_TRUE(PolicyMemory::FromJson(old).open_asked.empty());
}

}  // namespace
}  // namespace gda::dialog
