#include "agent/learning/pair_induction.h"

#include <gtest/gtest.h>

#include "tests/agent/learning/learning_fixtures.h"

namespace gda::learning {
namespace {

using dialog::Role;

TEST(TaskDenotation, ArgumentsInTheActionsOrder) {
  EXPECT_EQ(TaskDenotation({{Role::kAction, "walk"}, {Role::kGoal, "3422"}}), "walk(3422)");
  EXPECT_EQ(TaskDenotation({{Role::kAction, "bring"}, {Role::kRecipient, "p"}, {Role::kPatient, "oidx_11"}}),
            "bring(oidx_11, p)");
  EXPECT_EQ(TaskDenotation({{Role::kAction, "move"},
                            {Role::kGoal, "3520"},
                            {Role::kSource, "3508"},
                            {Role::kPatient, "oidx_25"}}),
            "move(oidx_25, 3508, 3520)");
  EXPECT_EQ(TaskDenotation({{Role::kAction, "bring"}, {Role::kPatient, "oidx_11"}}), "") << "recipient missing";
}

// The first dialog of the sample: a worker sent to the lounge 3514 who said
// "you need to go to the lounge" and answered the goal question seven times.
TEST(InducePairs, RealDialogGivesItsCommandAndRoleAnswers) {
  Conversations c = SampleConversations();
  ASSERT_FALSE(c.dialogs.empty());
  FinishedDialog d = c.dialogs.front();
  ASSERT_EQ(d.commands.front(), "you need to go to the lounge");
  ASSERT_TRUE(d.Succeeded());
  d.role_answers.push_back({Role::kGoal, "Yes"});  // a confirmation typed into an open question
  PairInductionStats stats;
  std::vector<GroundedPair> pairs = InducePairs({d}, &stats);
  ASSERT_EQ(pairs.size(), 8u);  // the command and seven answers; "Yes" skipped
  EXPECT_EQ(stats.confirmations, 1);
  EXPECT_EQ(pairs[0].utterance, "you need to go to the lounge");
  EXPECT_EQ(pairs[0].category, "M");
  EXPECT_EQ(pairs[0].denotation, "walk(3514)");
  EXPECT_EQ(pairs[1].utterance, "lounge");
  EXPECT_EQ(pairs[1].category, "NP");
  EXPECT_EQ(pairs[1].role, Role::kGoal);
  EXPECT_EQ(pairs[1].denotation, "3514");
  // Every answer is paired with the confirmed goal; "kitchen" is wrong, and the
  // latent search (no parse of it grounds to 3514) is what leaves it out.
  EXPECT_EQ(pairs[4].utterance, "kitchen");
  EXPECT_EQ(pairs[4].denotation, "3514");
}

TEST(InducePairs, DialogsThatFailedTeachNothing) {
  Conversations c = SampleConversations();
  int failed = 0;
  for (const FinishedDialog& d : c.dialogs) {
    if (d.Succeeded()) continue;
    ++failed;
    EXPECT_TRUE(InducePairs({d}, nullptr).empty()) << d.commands.front();
  }
  EXPECT_GT(failed, 10);
}

TEST(InducePairs, ContradictingPairsAreDropped) {
  FinishedDialog a, b;
  a.worker = "w1";
  b.worker = "w2";
  a.drawn = a.performed.emplace(dialog::TaskValues{{Role::kAction, "walk"}, {Role::kGoal, "3514"}});
  b.drawn = b.performed.emplace(dialog::TaskValues{{Role::kAction, "walk"}, {Role::kGoal, "3512"}});
  a.commands = {"Go to the lounge."};
  b.commands = {"go to the lounge", "walk to the lounge by the kitchen"};
  PairInductionStats stats;
  std::vector<GroundedPair> pairs = InducePairs({a, b}, &stats);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].utterance, "walk to the lounge by the kitchen");
  EXPECT_EQ(stats.contradictions, 2);
}

}  // namespace
}  // namespace gda::learning
