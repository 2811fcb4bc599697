#include "agent/dialog/task_dialog.h"

#include <algorithm>

#include <gtest/gtest.h>

#include "tests/agent/dialog/seed_agent.h"
#include "tests/agent/dialog/transcript.h"

namespace gda::dialog {
namespace {

const std::vector<int> kFold0 = {10, 3, 27, 7, 18, 2, 20, 17};

DialogContext NoConceptQuestions() { return {{}, 7, {}, {}}; }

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

// An answer that fits several values is understood: asked again, the agent
// says it is unsure which one is meant; an answer it cannot read at all gets
// "Sorry, I didn't understand that."
TEST(TaskDialog, AReaskSaysWhetherTheAnswerFitSeveralOrNothing) {
  TaskDialog several(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(several, {"go to an office", "an office"});
  EXPECT_NE(t.find("I'm not sure which one you mean. Which room should I go to?"), std::string::npos) << t;
  TaskDialog nothing(&SeedAgent(), NoConceptQuestions());
  t = RunScript(nothing, {"go to an office", "zqxw vvk"});
  EXPECT_NE(t.find("Sorry, I didn't understand that. Which room should I go to?"), std::string::npos) << t;
  // The memory survives a save and restore (a resumed dialog phrases it the same).
  PolicyMemory m;
  m.ambiguous_open = {Role::kGoal};
  EXPECT_EQ(PolicyMemory::FromJson(m.ToJson()).ambiguous_open, m.ambiguous_open);
  EXPECT_FALSE(PolicyMemory().ToJson().contains("ambiguous_open"));
}

// A command read as two kinds of task ("move": go, or move something) was
// understood: the kinds it names come as a list at once, not "Could you tell
// me what to do in another way?"; a command read as no task still gets that.
TEST(TaskDialog, ACommandOfTwoKindsOfTaskGetsTheirListAtOnce) {
  TaskDialog bare(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(bare, {"move"});
  EXPECT_NE(t.find("Which of these do you mean? What kind of task is it"), std::string::npos) << t;
  EXPECT_EQ(t.find("in another way"), std::string::npos) << t;
  TaskDialog garbled(&SeedAgent(), NoConceptQuestions());
  t = RunScript(garbled, {"zqxw vvk"});
  EXPECT_NE(t.find("Could you tell me what to do in another way?"), std::string::npos) << t;
}

// "None of these" to a short list of kinds of task ("walk straight" for a
// relocation) is answered with the list of all three kinds, the others
// first, not with "Could you tell me what to do in another way?".
TEST(TaskDialog, NoneOfAShortListOfKindsGivesTheWholeList) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"walk straight", "none"});
  ASSERT_NE(t.find("Which of these do you mean? What kind of task is it"), std::string::npos) << t;
  const size_t after = t.rfind("AGENT:");
  const std::string last = t.substr(after);
  EXPECT_NE(last.find("Please pick one from this list. What kind of task is it"), std::string::npos) << t;
  EXPECT_NE(last.find("walk"), std::string::npos) << t;
  EXPECT_NE(last.find("bring"), std::string::npos) << t;
  EXPECT_NE(last.find("move"), std::string::npos) << t;
  EXPECT_EQ(t.find("in another way"), std::string::npos) << t;
}

TEST(TaskDialog, ShortListWhenTheBeliefSitsOnAFewValues) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"go to the lounge", "choice:3514", "yes"});
  ExpectGolden("short_list.txt", t);
  EXPECT_NE(t.find("Which of these do you mean?"), std::string::npos) << t;
  EXPECT_TRUE(d.done());
}

// The building's largest kind of room but the offices, the five pods: "the
// pod" is answered with the list of them, at the first question.
TEST(TaskDialog, EveryPodIsOnTheShortListOfThePod) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"go to the pod", "choice:3408", "yes"});
  EXPECT_NE(t.find("Which of these do you mean? Where should I go? [choice options="), std::string::npos) << t;
  for (const char* pod : {"3408", "3410", "3424", "3504", "3518"}) EXPECT_NE(t.find(pod), std::string::npos) << pod << t;
  EXPECT_TRUE(d.done()) << t;
  EXPECT_NE(t.find("I will go to this room. [nothing goal=3408"), std::string::npos) << t;
}

// On-topic concept questions come once the command has been tried (the first
// reply to it is a task question) and only while the object is what the agent
// cannot find.
TEST(TaskDialog, ActiveLearningSubDialog) {
  TaskDialog d(&SeedAgent(), {kFold0, 11, {}, {}});
  std::string t = RunScript(d, {"bring the yellow can to bob", "the yellow can", "object:2", "no", "yes", "a yellow can",
                                "choice:oidx_11", "yes"});
  ExpectGolden("active_learning.txt", t);
  EXPECT_NE(t.find("I'm still learning"), std::string::npos) << t;
  EXPECT_FALSE(d.concepts().Find("yellow")->labels().empty());
}

// A concept answer grounds again the readings that asked about that word, and
// only when some did: once "yellow" holds both classes (object 2 yes, 10 no),
// the patient's belief moves; an answer about a word no reading used leaves the
// belief as it was, exactly (what replaying every event would give, without
// the replay).
TEST(TaskDialog, AConceptAnswerMovesTheBeliefOnlyThroughTheWordsItsReadingsUsed) {
  TaskDialog d(&SeedAgent(), {kFold0, 11, {}, {}});
  d.Open();
  ASSERT_TRUE(d.Respond(Input("bring the yellow can to bob")).ok());
  ASSERT_TRUE(d.Respond(Input("the yellow can")).ok());
  DialogOutput out = *d.Respond(Input("object:2"));
  ASSERT_EQ(out.question.kind, "concept_yes_no") << out.text;
  ASSERT_EQ(out.question.word, "yellow");
  const nlohmann::json before = d.belief().ToJson();
  out = *d.Respond(Input("no"));
  EXPECT_NE(d.belief().ToJson()["patient"], before["patient"]) << "the readings of 'the yellow can' grounded again";

  TaskDialog walk(&SeedAgent(), {kFold0, 11, {}, {}});
  walk.Open();
  ASSERT_TRUE(walk.Respond(Input("go to walter 's office")).ok());
  out = *walk.Respond(Input("yes"));
  ASSERT_NE(out.question.kind.find("concept_"), std::string::npos) << out.text;
  const nlohmann::json walking = walk.belief().ToJson();
  out = *walk.Respond(Input(out.expects == Expects::kObject ? "object:3" : "yes"));
  EXPECT_EQ(walk.belief().ToJson(), walking) << "no reading of the walk asked about '" << out.question.word << "'";
  // Restored from its state, a dialog grounds its readings again: the same belief.
  auto restored = TaskDialog::Restore(&SeedAgent(), walk.SaveState());
  ASSERT_TRUE(restored.ok()) << restored.status().message();
  EXPECT_EQ((*restored)->belief().ToJson(), walking);
}

// "pass" met the concept word "clear" only as a verb, and has no adjective
// sense: a verb to borrow, not a property to ask about. "wet", an adjective,
// is still asked about.
TEST(TaskDialog, AVerbThatMetAConceptWordOnlyAsAVerbIsNotAskedAbout) {
  TaskDialog pass(&SeedAgent(), {kFold0, 11, {}, {}});
  pass.Open();
  DialogOutput out = *pass.Respond(Input("pass the yellow can to bob"));
  EXPECT_EQ(out.text.find("the word 'pass'"), std::string::npos) << out.text;
  TaskDialog wet(&SeedAgent(), {kFold0, 11, {}, {}});
  wet.Open();
  out = *wet.Respond(Input("bring the wet can to bob"));
  EXPECT_NE(out.text.find("the word 'wet'"), std::string::npos) << out.text;
}

// Regression: concept questions came before the agent had tried the command.
TEST(TaskDialog, OffTopicConceptQuestionsWaitUntilTheTaskIsSettled) {
  TaskDialog d(&SeedAgent(), {kFold0, 11, {}, {}});
  d.Open();
  DialogOutput out = *d.Respond(Input("go to walter 's office"));
  EXPECT_EQ(out.question.kind, "confirm_task") << out.text;
  out = *d.Respond(Input("yes"));
  EXPECT_NE(out.question.kind.find("concept_"), std::string::npos) << out.text;
  EXPECT_NE(out.text.find("I'm still learning"), std::string::npos) << out.text;
  int concept_questions = 0;
  while (!out.done && concept_questions < 10) {
    ++concept_questions;
    out = *d.Respond(Input(out.expects == Expects::kObject ? "none" : "no"));
    if (!out.done) {
      EXPECT_EQ(out.text.find("I'm still learning"), std::string::npos) << "framed once: " << out.text;
    }
  }
  EXPECT_EQ(concept_questions, 3);  // the budget
  EXPECT_EQ(out.text, "Thanks! I will go to this room.");
  ASSERT_TRUE(out.action);
  EXPECT_EQ(out.action->ToString(), "action:walk;goal:3422");
}

TEST(TaskDialog, NewWordSubDialog) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"bring the translucent can to bob", "yes", "yes", "the translucent can", "a can",
                                "choice:oidx_11", "yes"});
  ExpectGolden("new_word.txt", t);
}

// Regression: "I haven't heard the word 'red'" (now a world word; "beige" here) was followed by "Does 'red' mean
// the same thing as 'yellow'?", then 'blue', then 'white': colour words are
// WordNet siblings, not synonyms. A word whose near words are all siblings is
// learnt as a new concept without synonym questions.
TEST(TaskDialog, NewWordSynonymQuestionsSkipSiblingsAndAntonyms) {
  for (const std::string command : {"bring the beige can to bob", "bring the golden can to bob"}) {
    TaskDialog d(&SeedAgent(), NoConceptQuestions());
    std::string t = RunScript(d, {command, "yes"});
    EXPECT_NE(t.find("I haven't heard the word"), std::string::npos) << t;
    EXPECT_EQ(t.find("mean the same thing as"), std::string::npos) << t;
    nlohmann::json words = d.SaveState()["learned_words"];
    ASSERT_EQ(words.size(), 1u) << t;
    EXPECT_EQ(words[0][1], "") << "a new concept, not a synonym: " << t;
  }
}

// Words workers use for the robot's doing, not the things' being (v2 walks:
// "find dr sybil smalt", "go directly to the kitchen") are not asked about as
// properties; a new adjective still is.
TEST(TaskDialog, AVerbOrAnAdverbIsNotAskedAboutAsAProperty) {
  for (const std::string command : {"find dr sybil smalt", "go directly to the kitchen", "identify the kitchen"}) {
    TaskDialog d(&SeedAgent(), NoConceptQuestions());
    std::string t = RunScript(d, {command});
    EXPECT_EQ(t.find("I haven't heard the word"), std::string::npos) << t;
  }
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"bring the beige can to bob"});
  EXPECT_NE(t.find("I haven't heard the word 'beige'"), std::string::npos) << t;
}

// A hurried worker types more than "yes": the confirmation the reply begins
// with counts, though the rest does not parse ("it is") or reads as a place
// ("thats right": right -> east).
TEST(TaskDialog, AConfirmationTypedWithMoreWordsIsRead) {
  for (const std::string yes : {"yes, it is", "yes thats right", "Yes it"}) {
    TaskDialog d(&SeedAgent(), NoConceptQuestions());
    std::string t = RunScript(d, {"go to the kitchen", yes});
    EXPECT_TRUE(d.done()) << t;
    EXPECT_NE(t.find("action=action:walk;goal:3520]"), std::string::npos) << t;
  }
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"go to the kitchen", "no it is not"});
  EXPECT_FALSE(d.done()) << t;
  EXPECT_EQ(t.find("Please answer yes or no"), std::string::npos) << t;
}

TEST(TaskDialog, ThePropertyQuestionIsInPlainWords) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  d.Open();
  DialogOutput out = *d.Respond(Input("bring the jar to bob"));
  ASSERT_EQ(out.question.kind, "new_word_is_perceptual");
  EXPECT_EQ(out.text, "I haven't heard the word 'jar' before. Can it describe an object, the way 'can', 'yellow' or "
                      "'heavy' do?");
}

// A word earlier workers said describes no object is not asked about again:
// the command goes on to its question at once.
TEST(TaskDialog, AWordWorkersSaidIsNoPropertyIsNotAskedAbout) {
  AgentModel& agent = SeedAgent();
  const AgentConfig before = agent.config();
  AgentConfig config = before;
  config.not_property_words = {"jar"};
  agent.set_config(config);
  TaskDialog d(&agent, NoConceptQuestions());
  d.Open();
  DialogOutput out = *d.Respond(Input("bring the jar to bob"));
  agent.set_config(before);
  EXPECT_NE(out.question.kind, "new_word_is_perceptual") << out.text;
  EXPECT_EQ(out.text.find("jar"), std::string::npos) << out.text;
}

// One wrong "no" is never a dead end: for each role, the worker denies the
// right value once (a slip), then names it again or picks it, and the dialog
// ends with the right task. Regression: a denied value was zero for the rest
// of the dialog, missing from every list, and naming it again did nothing.
void ExpectAction(const std::string& transcript, const std::string& action) {
  EXPECT_NE(transcript.find("action=" + action + "]"), std::string::npos) << transcript;
}

TEST(TaskDialog, AWronglyDeniedGoalNamedAgainComesBack) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"go to walter 's office", "no", "yes", "walter 's office", "yes"});
  ExpectGolden("denied_goal_named_again.txt", t);
  EXPECT_TRUE(d.done()) << t;
  ExpectAction(t, "action:walk;goal:3422");
}

TEST(TaskDialog, AWronglyDeniedGoalNamedInAWholeCommandComesBack) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"go to walter 's office", "no", "yes", "go to walter 's office", "yes"});
  EXPECT_TRUE(d.done()) << t;
  ExpectAction(t, "action:walk;goal:3422");
}

// A v2 worker with a relocation typed "go to d" and truthfully said no to the
// walk, twice; asked "What should I do?", they typed the same words again. The
// agent read them as before: the "no" stands, and the walk is not asked again
// (it was, three times, until the task list).
TEST(TaskDialog, TheSameCommandAgainDoesNotTakeBackANoToTheAction) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  // Said again after the no, the command names only the denied walk: the kinds of task, as a list.
  std::string t = RunScript(d, {"go to d", "no", "no", "go to d", "choice:move"});
  ExpectGolden("same_command_after_action_no.txt", t);
  size_t asks = 0;
  for (size_t at = t.find("go somewhere?"); at != std::string::npos; at = t.find("go somewhere?", at + 1)) ++asks;
  EXPECT_EQ(asks, 1u) << t;
  EXPECT_NE(t.find("move something"), std::string::npos) << t;
}

TEST(TaskDialog, AWronglyDeniedRecipientNamedAgainComesBack) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  std::string t = RunScript(d, {"bring the yellow can to bob", "the yellow can", "the can", "choice:oidx_11", "no",
                                "yes", "bob", "yes"});
  ExpectGolden("denied_recipient_named_again.txt", t);
  EXPECT_TRUE(d.done()) << t;
  ExpectAction(t, "action:bring;patient:oidx_11;recipient:b");
}

TEST(TaskDialog, AWronglyDeniedActionNamedAgainComesBack) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  // "None of these" to the full list of objects says the action is wrong: the slip here.
  std::string t = RunScript(d, {"bring the yellow can to bob", "the yellow can", "the can", "none",
                                "bring the can to bob", "the can", "a can", "choice:oidx_11", "yes"});
  ExpectGolden("denied_action_named_again.txt", t);
  EXPECT_TRUE(d.done()) << t;
  ExpectAction(t, "action:bring;patient:oidx_11;recipient:b");
}

// The worker of the relocation below: knows the task, says "no" once to the
// whole task (a slip), then answers truthfully; an open question about a room
// gets that room's name; a list gets the right pick.
TEST(TaskDialog, AWronglyDeniedRelocationRoomNamedAgainComesBack) {
  const std::map<std::string, std::string> truth = {
      {"action", "move"}, {"patient", "oidx_11"}, {"source", "3520"}, {"goal", "3510"}};
  const std::map<std::string, std::string> names = {{"source", "the kitchen"}, {"goal", "bob 's office"},
                                                    {"patient", "a can"}};
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  DialogOutput out = d.Open();
  std::string t = Describe(out) + "\n";
  bool slipped = false;
  for (int turn = 0; turn < 20 && !out.done; ++turn) {
    const QuestionInfo& q = out.question;
    std::string in;
    if (q.kind == "open_task") in = "move the yellow can from the kitchen to bob 's office";
    else if (q.kind == "open_role") in = names.count(q.role) ? names.at(q.role) : "a can";
    else if (q.kind == "choose_role") in = "choice:" + truth.at(q.role);
    else if (q.kind == "confirm_task") in = slipped ? "yes" : "no", slipped = true;
    else if (q.kind == "confirm_role") in = truth.at(q.role) == q.value ? "yes" : "no";
    else in = "no";
    t += "WORKER: " + in + "\n";
    auto next = d.Respond(Input(in));
    ASSERT_TRUE(next.ok()) << next.status().message() << "\n" << t;
    out = *next;
    t += Describe(out) + "\n";
  }
  EXPECT_TRUE(slipped) << t;
  EXPECT_TRUE(d.done()) << t;
  ExpectAction(t, "action:move;patient:oidx_11;source:3520;goal:3510");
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

// Whole commands, a bare verb and a relocation without its source (readings
// whose roles come from more groundings than a saved state keeps).
class SaveAndRestore : public testing::TestWithParam<std::vector<std::string>> {};

INSTANTIATE_TEST_SUITE_P(TaskDialog, SaveAndRestore,
                         testing::Values(std::vector<std::string>{"bring the yellow can to bob", "object:2"},
                                         std::vector<std::string>{"deliver", "bob"},
                                         std::vector<std::string>{"move the pringles can to the kitchen", "object:2"}));

TEST_P(SaveAndRestore, MidDialogContinuesIdentically) {
  const std::vector<std::string> first = GetParam();
  const std::vector<std::string> rest = {"none", "no", "yes", "yes", "yes"};
  TaskDialog a(&SeedAgent(), {kFold0, 11, {}, {}});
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

// Fresh from Open(), a dialog saves only what opened it (every dialog stores
// this with its opening turn) and restores by opening again: the same opening,
// then the same answers to the same inputs, the earlier dialogs' and the
// worker's other HITs' concept questions still not asked again.
TEST(TaskDialog, AnOpenedDialogSavesItsContextAndOpensAgainIdentically) {
  TaskDialog probe(&SeedAgent(), {kFold0, 23, {}, {}});
  probe.Open();
  ASSERT_TRUE(probe.Respond(Input("bring the yellow can to bob")).ok());
  ASSERT_TRUE(probe.Respond(Input("the yellow can")).ok());
  ASSERT_TRUE(probe.Respond(Input("object:2")).ok());
  const std::vector<std::string> asked = ConceptQuestionsAsked(probe.SaveState());
  ASSERT_FALSE(asked.empty());
  const DialogContext context{kFold0, 23, {asked.front()}, {asked.begin() + 1, asked.end()}};
  TaskDialog a(&SeedAgent(), context);
  const DialogOutput opening = a.Open();
  const nlohmann::json saved = a.SaveState();
  ASSERT_TRUE(saved.contains("opening")) << saved.dump();
  EXPECT_FALSE(saved.contains("belief"));
  EXPECT_LT(saved.dump().size(), 1000u);
  EXPECT_TRUE(ConceptQuestionsAsked(saved).empty()) << "an opening asks no concept question";
  auto b = TaskDialog::Restore(&SeedAgent(), nlohmann::json::parse(saved.dump()));
  ASSERT_TRUE(b.ok()) << b.status().message();
  EXPECT_EQ((*b)->SaveState(), saved);
  TaskDialog fresh(&SeedAgent(), context);
  EXPECT_EQ(ToJson(fresh.Open()), ToJson(opening));
  for (const char* in : {"bring the yellow can to bob", "the yellow can", "object:2", "none", "yes", "yes"}) {
    auto oa = a.Respond(Input(in));
    auto ob = (*b)->Respond(Input(in));
    ASSERT_EQ(oa.ok(), ob.ok()) << in;
    if (oa.ok()) {
      EXPECT_EQ(ToJson(*oa), ToJson(*ob)) << "after " << in;
    }
    EXPECT_EQ(a.TurnRecord(), (*b)->TurnRecord()) << "after " << in;
  }
  EXPECT_EQ(a.SaveState(), (*b)->SaveState());
  EXPECT_TRUE(a.SaveState().contains("belief")) << "past the opening, the whole state";
  // A broken opening state (an operator's edit, a truncated row) is refused with a reason.
  for (const char* broken : {R"({"version":1,"opening":{"nearby":[1],"asked_before":[],"asked_of_worker":[]}})",
                             R"({"version":1,"opening":{"nearby":"x","seed":1,"asked_before":[],"asked_of_worker":[]}})",
                             R"({"version":1,"opening":[]})"}) {
    auto r = TaskDialog::Restore(&SeedAgent(), nlohmann::json::parse(broken));
    EXPECT_FALSE(r.ok()) << broken;
    if (!r.ok()) {
      EXPECT_NE(r.status().message().find("dialog state"), std::string::npos) << r.status().message();
    }
  }
  // An input the agent refuses changes nothing, so the state stays the opening's.
  TaskDialog c(&SeedAgent(), context);
  c.Open();
  EXPECT_FALSE(c.Respond(Input("object:2")).ok());
  EXPECT_TRUE(c.SaveState().contains("opening"));
}

// Regression: a worker was asked the same word about the same object in task 1
// and task 3 of a HIT, and the "I'm still learning" framing came in every task.
TEST(TaskDialog, ConceptQuestionsOfEarlierDialogsAreNotAskedAgain) {
  TaskDialog first(&SeedAgent(), {kFold0, 11, {}, {}});
  first.Open();
  ASSERT_TRUE(first.Respond(Input("bring the yellow can to bob")).ok());
  DialogOutput out = *first.Respond(Input("the yellow can"));
  ASSERT_EQ(out.question.kind, "concept_show") << out.text;
  ASSERT_EQ(out.question.word, "yellow");
  ASSERT_TRUE(first.Respond(Input("object:2")).ok());  // yellow: object 2
  std::vector<std::string> asked = ConceptQuestionsAsked(first.SaveState());
  ASSERT_FALSE(asked.empty());
  TaskDialog second(&SeedAgent(), {kFold0, 11, asked, {}});
  std::string t = RunScript(second, {"bring the yellow can to bob", "the yellow can", "none", "no", "no", "no"});
  EXPECT_EQ(t.find("I'm still learning"), std::string::npos) << "framed once per HIT:\n" << t;
  EXPECT_EQ(t.find("show me one you would use the word 'yellow'"), std::string::npos) << t;
  EXPECT_EQ(t.find("'yellow' when describing this object? [yes_no patient=oidx_2]"), std::string::npos) << t;
  EXPECT_EQ(t.find("'yellow' when describing this object? [yes_no patient=oidx_10]"), std::string::npos)
      << "asked in the first dialog:\n" << t;
}

// The keys follow the worker into their next HIT: nothing asked there is asked
// again, but this HIT still frames its concept questions once.
TEST(TaskDialog, ConceptQuestionsOfTheWorkersOtherHitsAreNotAskedAgain) {
  TaskDialog first(&SeedAgent(), {kFold0, 11, {}, {}});
  RunScript(first, {"bring the yellow can to bob", "the yellow can", "object:2"});
  std::vector<std::string> asked = ConceptQuestionsAsked(first.SaveState());
  ASSERT_FALSE(asked.empty());
  DialogContext next_hit{kFold0, 11, {}, {}};
  next_hit.asked_of_worker = asked;
  TaskDialog again(&SeedAgent(), next_hit);
  std::string t = RunScript(again, {"bring the yellow can to bob", "the yellow can", "none", "no", "no", "no"});
  EXPECT_EQ(t.find("show me one you would use the word 'yellow'"), std::string::npos) << t;
  EXPECT_EQ(t.find("'yellow' when describing this object? [yes_no patient=oidx_10]"), std::string::npos) << t;
  EXPECT_NE(t.find("I'm still learning"), std::string::npos) << "a new HIT frames its questions:\n" << t;
}

// A finished dialog keeps only the concept questions it asked itself (the
// ones its context gave it are the earlier dialogs' to list), and a dialog
// restored mid-way still knows both.
TEST(TaskDialog, AClosedStateListsTheDialogsOwnConceptQuestions) {
  TaskDialog first(&SeedAgent(), {kFold0, 11, {}, {}});
  RunScript(first, {"bring the yellow can to bob", "the yellow can", "object:2"});
  std::vector<std::string> before = ConceptQuestionsAsked(first.SaveState());
  ASSERT_FALSE(before.empty());
  EXPECT_EQ(ConceptQuestionsAsked(first.ClosedState()), before);
  EXPECT_TRUE(IsClosedState(first.ClosedState()));
  EXPECT_FALSE(IsClosedState(first.SaveState()));
  EXPECT_LT(first.ClosedState().dump().size() * 4, first.SaveState().dump().size());
  EXPECT_FALSE(TaskDialog::Restore(&SeedAgent(), first.ClosedState()).ok()) << "nothing to go on from";

  TaskDialog second(&SeedAgent(), {kFold0, 11, before, {}});
  RunScript(second, {"bring the yellow can to bob", "the yellow can", "none"});
  std::vector<std::string> own = ConceptQuestionsAsked(second.ClosedState());
  ASSERT_FALSE(own.empty()) << "the second dialog asks other words";
  for (const std::string& k : before) EXPECT_EQ(std::count(own.begin(), own.end(), k), 0) << k;
  auto restored = TaskDialog::Restore(&SeedAgent(), second.SaveState());
  ASSERT_TRUE(restored.ok()) << restored.status().message();
  EXPECT_EQ((*restored)->SaveState(), second.SaveState());
  EXPECT_EQ(ConceptQuestionsAsked((*restored)->ClosedState()), own);
}

TEST(TaskDialog, TurnRecordsCarryWhatLearningNeeds) {
  TaskDialog d(&SeedAgent(), {kFold0, 3, {}, {}});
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

namespace gda::dialog {
namespace {

// Regression (a calibrated simulated worker, held-out command "walk to 3430"):
// the worker picked "move" from the action list, then "none of these" for the
// object again and again, and the dialog ran to the 30-turn exit. Nothing in
// the full list fits the object: the picked action is what was wrong, and the
// agent asks for the action again.
TEST(TaskDialog, NoneOfTheObjectsAfterAWrongActionPickAsksTheActionAgain) {
  TaskDialog d(&SeedAgent(), NoConceptQuestions());
  DialogOutput out = d.Open();
  bool picked_move = false, asked_action_again = false;
  for (int turn = 0; turn < 24 && !out.done && !asked_action_again; ++turn) {
    DialogInput in = Input("yes");  // not a command: the agent offers lists
    if (out.expects == Expects::kChoice && out.question.role == "action") {
      if (picked_move) asked_action_again = true;
      in = Input("choice:move");
      picked_move = true;
    } else if (out.expects == Expects::kChoice && out.question.role == "patient") {
      in = Input("none");
    } else if (out.expects == Expects::kChoice && !out.options.empty()) {
      in = Input("choice:" + out.options.front());
    } else if (out.expects == Expects::kYesNo) {
      in = Input("no");
    }
    auto next = d.Respond(in);
    ASSERT_TRUE(next.ok()) << next.status().message();
    out = *next;
  }
  EXPECT_TRUE(picked_move);
  EXPECT_TRUE(asked_action_again) << "the object was asked for until the turn limit";
}

}  // namespace
}  // namespace gda::dialog
