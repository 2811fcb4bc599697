#include "agent/dialog/task_dialog.h"

#include <gtest/gtest.h>

#include "tests/agent/dialog/seed_agent.h"
#include "tests/agent/dialog/transcript.h"

namespace gda::dialog {
namespace {

const std::vector<int> kFold0 = {10, 3, 27, 7, 18, 2, 20, 17};

DialogContext NoConceptQuestions() { return {{}, 7, {}}; }

TEST(TaskDialog, OpensWithTheOpenQuestion) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  DialogOutput out = d.Open();
  EXPECT_EQ(out.text, "What should I do?");
  EXPECT_EQ(out.expects, Expects::kText);
  EXPECT_FALSE(d.done());
}

TEST(TaskDialog, NavigationTranscript) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"go to walter 's office", "yes"});
  ExpectGolden("navigation.txt", t);
  EXPECT_TRUE(d.done());
}

TEST(TaskDialog, DeliveryWithADenialTranscript) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"bring the yellow can to bob", "the yellow can", "the can", "choice:oidx_11", "no",
                                "yes", "mallory", "yes"});
  ExpectGolden("delivery_denial.txt", t);
}

TEST(TaskDialog, RelocationTranscript) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"move the yellow can from the kitchen to bob 's office", "the yellow can", "a can",
                                "choice:oidx_11", "yes"});
  ExpectGolden("relocation.txt", t);
}

TEST(TaskDialog, ChoiceListAfterTwoFailedOpenQuestions) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"go to an office", "an office", "the office", "choice:3510", "yes"});
  ExpectGolden("choice_list.txt", t);
  EXPECT_NE(t.find("[choice"), std::string::npos) << t;
}

TEST(TaskDialog, ShortListWhenTheBeliefSitsOnAFewValues) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"go to the lounge", "choice:3514", "yes"});
  ExpectGolden("short_list.txt", t);
  EXPECT_NE(t.find("Which of these do you mean?"), std::string::npos) << t;
  EXPECT_TRUE(d.done());
}

TEST(TaskDialog, ActiveLearningSubDialog) {
  TaskDialog d(&SeedAgent(), {kFold0, 11, {}});
  std::string t = RunScript(d, {"bring the yellow can to bob", "object:2", "no", "yes", "the yellow can", "a yellow can", "choice:oidx_11",
                                "yes"});
  ExpectGolden("active_learning.txt", t);
  EXPECT_NE(t.find("I'm still learning"), std::string::npos) << t;
  EXPECT_FALSE(d.concepts().Find("yellow")->labels().empty());
}

TEST(TaskDialog, NewWordSubDialog) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"bring the golden can to bob", "yes", "yes", "the golden can", "a can", "choice:oidx_11",
                                "yes"});
  ExpectGolden("new_word.txt", t);
}

TEST(TaskDialog, InputThatDoesNotFitIsRefusedAndChangesNothing) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  d.Open();
  auto r = d.Respond(Input("choice:3510"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.status().message(), "the agent asked for text, not 'choice'");
  auto ok = d.Respond(Input("go to walter 's office"));
  ASSERT_TRUE(ok.ok());
}

TEST(TaskDialog, SaveAndRestoreMidDialogContinuesIdentically) {
  const std::vector<std::string> first = {"bring the yellow can to bob", "object:2"};
  const std::vector<std::string> rest = {"none", "no", "yes", "yes", "yes"};
  TaskDialog a(&SeedAgent(), {kFold0, 11, {}});
  RunScript(a, first);
  auto b = TaskDialog::Restore(&SeedAgent(), nlohmann::json::parse(a.SaveState().dump()));
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ((*b)->SaveState(), a.SaveState());
  for (const std::string& in : rest) {
    auto oa = a.Respond(Input(in));
    auto ob = (*b)->Respond(Input(in));
    ASSERT_EQ(oa.ok(), ob.ok());
    if (oa.ok()) {
      EXPECT_EQ(ToJson(*oa), ToJson(*ob)) << "after " << in;
    }
  }
  EXPECT_EQ(a.SaveState(), (*b)->SaveState());
}

TEST(TaskDialog, ConceptQuestionsOfEarlierDialogsAreNotAskedAgain) {
  TaskDialog first(&SeedAgent(), {kFold0, 11, {}});
  DialogOutput out = first.Open();
  out = *first.Respond(Input("bring the yellow can to bob"));
  ASSERT_EQ(out.question.kind, "concept_show");
  std::vector<std::string> asked = ConceptQuestionsAsked(first.SaveState());
  ASSERT_FALSE(asked.empty());
  TaskDialog second(&SeedAgent(), {kFold0, 11, asked});
  second.Open();
  DialogOutput next = *second.Respond(Input("bring the yellow can to bob"));
  EXPECT_FALSE(next.question.kind == "concept_show" && next.question.word == "yellow") << next.text;
}

TEST(TaskDialog, TurnRecordsCarryWhatLearningNeeds) {
  TaskDialog d(&SeedAgent(), {kFold0, 3, {}});
  d.Open();
  ASSERT_TRUE(d.Respond(Input("go to walter 's office")).ok());
  nlohmann::json r = d.TurnRecord();
  EXPECT_EQ(r["input"]["text"], "go to walter 's office");
  EXPECT_EQ(r["question"]["kind"], "open_task");
  EXPECT_FALSE(r["understanding"]["readings"].empty());
  EXPECT_TRUE(r.contains("belief"));
}

}  // namespace
}  // namespace gda::dialog
