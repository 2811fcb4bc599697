#include "agent/dialog/belief_state.h"

#include <gtest/gtest.h>

namespace gda::dialog {
namespace {

RoleCandidates Small() {
  RoleCandidates c;
  c.items = {"oidx_6", "oidx_11"};
  c.people = {"b", "m"};
  c.rooms = {"3402", "3510", "3520"};
  return c;
}

TEST(BeliefState, StartsWithHalfTheMassOnUnknown) {
  BeliefState b(Small(), BeliefConfig{});
  EXPECT_DOUBLE_EQ(b.UnknownMass(Role::kPatient), 0.5);
  EXPECT_DOUBLE_EQ(b.Mass(Role::kPatient, "oidx_6"), 0.25);
  EXPECT_DOUBLE_EQ(b.Mass(Role::kGoal, "3510"), 0.5 / 3);
  EXPECT_DOUBLE_EQ(b.Mass(Role::kAction, "walk"), 0.5 / 3);
}

TEST(BeliefState, UpdateInterpolatesWithRho) {
  BeliefState b(Small(), BeliefConfig{});
  b.Update({{Role::kPatient, {{"oidx_6", 0.8}, {"oidx_11", 0.2}}}}, 0.5);
  // (1 - 0.5) * 0.25 + 0.5 * 0.8 = 0.525; (0.5)(0.25) + 0.5(0.2) = 0.225; unknown 0.25.
  EXPECT_DOUBLE_EQ(b.Mass(Role::kPatient, "oidx_6"), 0.525);
  EXPECT_DOUBLE_EQ(b.Mass(Role::kPatient, "oidx_11"), 0.225);
  EXPECT_DOUBLE_EQ(b.UnknownMass(Role::kPatient), 0.25);
  // Roles that the utterance did not mention stay where they were.
  EXPECT_DOUBLE_EQ(b.Mass(Role::kRecipient, "b"), 0.25);
  EXPECT_EQ(b.Top(Role::kPatient).first, "oidx_6");
}

// Readings silent on a role (its ∅ share of B_x) are no evidence about it: an
// answer "robert 's office" with a one-in-a-thousand command reading leaves a
// settled walk where it was, and what is said moves by rho times its share.
TEST(BeliefState, SilentReadingsLeaveTheRoleWhereItWas) {
  BeliefState b(Small(), BeliefConfig{});
  b.Update({{Role::kAction, {{"walk", 1.0}}}}, 0.5);
  const double walk = b.Mass(Role::kAction, "walk");
  b.Update({{Role::kAction, {{"walk", 0.001}, {kUnknownValue, 0.999}}}}, 0.5);
  EXPECT_NEAR(b.Mass(Role::kAction, "walk"), walk, 1e-3);
  b.Update({{Role::kGoal, {{"3510", 0.6}, {kUnknownValue, 0.4}}}}, 0.5);
  // 3510: (1 - 0.5 * 0.6) / 6 + 0.5 * 0.6; the unknown share only shrinks.
  EXPECT_NEAR(b.Mass(Role::kGoal, "3510"), 0.7 * 0.5 / 3 + 0.3, 1e-12);
  EXPECT_NEAR(b.UnknownMass(Role::kGoal), 0.7 * 0.5, 1e-12);
}

TEST(BeliefState, DenialZeroesAndRenormalises) {
  BeliefState b(Small(), BeliefConfig{});
  b.Update({{Role::kRecipient, {{"b", 1.0}}}}, 0.5);  // b 0.625, m 0.125, unknown 0.25
  b.Deny(Role::kRecipient, "b");
  EXPECT_DOUBLE_EQ(b.Mass(Role::kRecipient, "b"), 0.0);
  EXPECT_DOUBLE_EQ(b.Mass(Role::kRecipient, "m"), 0.125 / 0.375);
  EXPECT_DOUBLE_EQ(b.UnknownMass(Role::kRecipient), 0.25 / 0.375);
  EXPECT_EQ(b.Top(Role::kRecipient).first, "m");
  EXPECT_EQ(b.Ranked(Role::kRecipient).size(), 1u);
  // Lists still offer it, last.
  auto all = b.Ranked(Role::kRecipient, /*with_denied=*/true);
  ASSERT_EQ(all.size(), 2u);
  EXPECT_EQ(all.back().first, "b");
}

// Regression: one wrong "no" buried the right value for the rest of the dialog;
// naming it again (even in a whole command) never brought it back.
TEST(BeliefState, NamingADeniedValueAgainBringsItBack) {
  BeliefState b(Small(), BeliefConfig{});
  b.Update({{Role::kRecipient, {{"b", 1.0}}}}, 0.5);
  b.Deny(Role::kRecipient, "b");
  b.Update({{Role::kRecipient, {{"b", 0.9}, {kUnknownValue, 0.1}}}}, 0.5);
  EXPECT_FALSE(b.denied(Role::kRecipient, "b"));
  EXPECT_EQ(b.Top(Role::kRecipient).first, "b");
  EXPECT_GE(b.Mass(Role::kRecipient, "b"), 0.45);
  EXPECT_EQ(b.named(Role::kRecipient), std::vector<std::string>{"b"});
}

TEST(BeliefState, AVagueUtteranceDoesNotLiftADenial) {
  BeliefState b(Small(), BeliefConfig{});
  b.Deny(Role::kGoal, "3402");
  b.Update({{Role::kGoal, {{"3402", 0.5}, {"3510", 0.5}}}}, 0.5);  // "the room" over two rooms
  EXPECT_TRUE(b.denied(Role::kGoal, "3402"));
  EXPECT_EQ(b.Top(Role::kGoal).first, "3510");
  EXPECT_TRUE(b.named(Role::kGoal).empty());
}

TEST(BeliefState, PickingADeniedValueConfirmsIt) {
  BeliefState b(Small(), BeliefConfig{});
  b.Deny(Role::kPatient, "oidx_6");
  b.Confirm(Role::kPatient, "oidx_6");
  EXPECT_FALSE(b.denied(Role::kPatient, "oidx_6"));
  EXPECT_EQ(b.Top(Role::kPatient).first, "oidx_6");
  EXPECT_TRUE(b.confirmed(Role::kPatient));
}

TEST(BeliefState, ADenialKeepsTheConfiguredShare) {
  BeliefConfig config;
  config.denial_keep = 0.5;
  BeliefState b(Small(), config);
  b.Update({{Role::kRecipient, {{"b", 1.0}}}}, 0.5);  // b 0.625, m 0.125, unknown 0.25
  b.Deny(Role::kRecipient, "b");
  EXPECT_DOUBLE_EQ(b.Mass(Role::kRecipient, "b"), 0.3125 / 0.6875);
  EXPECT_EQ(b.Top(Role::kRecipient).first, "m");  // lowered, and not offered for confirmation again
}

TEST(BeliefState, ConfirmationTakesAllTheMassAndHolds) {
  BeliefState b(Small(), BeliefConfig{});
  b.Confirm(Role::kGoal, "3520");
  EXPECT_DOUBLE_EQ(b.Mass(Role::kGoal, "3520"), 1.0);
  EXPECT_DOUBLE_EQ(b.UnknownMass(Role::kGoal), 0.0);
  EXPECT_TRUE(b.confirmed(Role::kGoal));
  b.Update({{Role::kGoal, {{"3402", 1.0}}}}, 0.5);
  EXPECT_DOUBLE_EQ(b.Mass(Role::kGoal, "3520"), 1.0);
}

TEST(BeliefState, RoundTripsThroughJsonExactly) {
  BeliefState b(Small(), BeliefConfig{0.4, 0.3, 0.5, 0.7});
  b.Update({{Role::kPatient, {{"oidx_6", 1.0 / 3}, {"oidx_11", 2.0 / 3}}}}, 0.7);
  b.Deny(Role::kGoal, "3402");
  b.Confirm(Role::kAction, "move");
  auto back = BeliefState::FromJson(nlohmann::json::parse(b.ToJson().dump()));
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->ToJson(), b.ToJson());
  EXPECT_EQ(back->Mass(Role::kPatient, "oidx_11"), b.Mass(Role::kPatient, "oidx_11"));
  EXPECT_TRUE(back->denied(Role::kGoal, "3402"));
  EXPECT_EQ(back->named(Role::kPatient), std::vector<std::string>{"oidx_11"});
  EXPECT_TRUE(back->confirmed(Role::kAction));
}

}  // namespace
}  // namespace gda::dialog
