// Reading the original studies' files: real sessions from tests/fixtures/study
// (icra2019 fold0 and init, v2 fold2 with an enumeration answer, one with a
// chmod error spliced into a line, and a deliberately broken copy).
#include "agent/learning/study_log.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>

#include "agent/learning/conversation.h"
#include "agent/learning/python_literal.h"

namespace gda::learning {
namespace {

using dialog::InputKind;
using dialog::QuestionKind;

const std::string kStudy = std::string(GDA_TEST_FIXTURES_DIR) + "/study";

StudyFiles FilesOf(const std::string& folder, const std::string& uid) {
  auto all = ListStudyFiles(kStudy + "/" + folder);
  EXPECT_TRUE(all.ok()) << all.status().message();
  if (all.ok())
    for (const StudyFiles& f : *all)
      if (f.uid == uid) return f;
  ADD_FAILURE() << "no " << uid << " in " << folder;
  return {};
}

StudySession Read(const std::string& folder, const std::string& uid) {
  auto s = ReadStudySession(FilesOf(folder, uid), GuessStudyShape(kStudy + "/" + folder));
  EXPECT_TRUE(s.ok()) << s.status().message();
  return s.ok() ? *s : StudySession{};
}

std::vector<std::string> Kinds(const StudyDialog& d) {
  std::vector<std::string> out;
  for (const StudyTurn& t : d.turns) out.push_back(dialog::ToString(t.question.kind));
  return out;
}

size_t LabelCount(const StudySession& s) {
  size_t n = 0;
  for (const StudyDialog& d : s.dialogs)
    for (const StudyTurn& t : d.turns) n += t.labels.size();
  return n;
}

TEST(PythonLiteral, ReadsDictsTuplesNoneAndEscapes) {
  auto v = ParseWholePythonLiteral(
      R"({'action': 'walk', 'goal': None, 'n': -3, 'x': 2.5, 'ok': True, 'l': [('can', 10, 0)], 's': 'it\'s \"\x41\u00e9'})");
  ASSERT_TRUE(v.ok()) << v.status().message();
  EXPECT_EQ((*v)["action"], "walk");
  EXPECT_TRUE((*v)["goal"].is_null());
  EXPECT_EQ((*v)["n"], -3);
  EXPECT_DOUBLE_EQ((*v)["x"].get<double>(), 2.5);
  EXPECT_EQ((*v)["ok"], true);
  EXPECT_EQ((*v)["l"][0][0], "can");
  EXPECT_EQ((*v)["l"][0][1], 10);
  EXPECT_EQ((*v)["s"], "it's \"A\xc3\xa9");
  EXPECT_TRUE(ParseWholePythonLiteral(R"(u"a'b")").ok());
}

TEST(PythonLiteral, RefusesBrokenLiterals) {
  for (const char* bad : {"{'a': 1", "{'a' 1}", "'open", "[1, 2", "{'a': Nope}", "{'a': 1} extra", "'\\q'"})
    EXPECT_FALSE(ParseWholePythonLiteral(bad).ok()) << bad;
}

TEST(ClassifyQuestion, MapsTheOriginalTemplatesToQuestionKinds) {
  struct Case {
    const char* text;
    const char* referents;
    const char* kind;
    const char* role;
  };
  const Case cases[] = {
      {"What should I do?", "{}", "open_task", "action"},
      {"What's another way you could phrase that command?", "{}", "rephrase_task", "action"},
      {"Where should I go?", "{'action': 'walk'}", "open_role", "goal"},
      {"What should I find to deliver?", "{'action': 'bring'}", "open_role", "patient"},
      {"What should I deliver to <r>this person</r>?", "{'action': 'bring', 'recipient': 'n'}", "open_role", "patient"},
      {"What should I move from <s>here</s> to <g>there</g>?", "{'action': 'move'}", "open_role", "patient"},
      {"To whom should I deliver <p>this</p>?", "{'action': 'bring', 'patient': 'oidx_6'}", "open_role", "recipient"},
      {"Who should receive what I deliver?", "{'action': 'bring'}", "open_role", "recipient"},
      {"Where should I move something from on its way somewhere else?", "{'action': 'move'}", "open_role", "source"},
      {"To where should I move <p>this</p> from <s>here</s>?", "{'action': 'move'}", "open_role", "goal"},
      {"You want me to go somewhere? (not manipulate any objects)", "{'action': 'walk'}", "confirm_role", "action"},
      {"You want me to go to <g>here</g> (not manipulate any objects)?", "{'action': 'walk', 'goal': '3422'}",
       "confirm_task", "action"},
      {"You want me to deliver <p>this</p> to someone?", "{'action': 'bring', 'patient': 'oidx_6'}", "confirm_role",
       "patient"},
      {"I should move something from <s>here</s> somewhere else?", "{'action': 'move', 'source': '3504'}",
       "confirm_role", "source"},
      {"I should move <p>this</p> from <s>here</s> to <g>there</g>?",
       "{'action': 'move', 'source': '3504', 'patient': 'oidx_22', 'goal': '3430'}", "confirm_task", "action"},
      {"Does 'plastic' mean the same thing as 'container'?", "{}", "new_word_synonym", "action"},
  };
  for (const Case& c : cases) {
    bool negative = true;
    auto refs = ParseWholePythonLiteral(c.referents);
    ASSERT_TRUE(refs.ok());
    auto q = ClassifyQuestion(c.text, *refs, &negative);
    ASSERT_TRUE(q.has_value()) << c.text;
    EXPECT_EQ(dialog::ToString(q->kind), std::string(c.kind)) << c.text;
    EXPECT_EQ(dialog::RoleName(q->role), std::string(c.role)) << c.text;
    EXPECT_FALSE(negative);
  }
  bool negative = false;
  auto q = ClassifyQuestion("Among these nearby objects, could you show me one you could not use the word 'can' when "
                            "describing, or shake your head if you could use 'can' when describing all of them?",
                            nlohmann::json::object(), &negative);
  ASSERT_TRUE(q);
  EXPECT_EQ(q->kind, QuestionKind::kConceptShow);
  EXPECT_EQ(q->word, "can");
  EXPECT_TRUE(negative);
  EXPECT_FALSE(ClassifyQuestion("Thanks. Now, back to business.", nlohmann::json::object(), &negative));
}

TEST(StudyLog, SplicedNoiseIsCutOutAndTheLineRejoined) {
  const std::string log =
      "No handlers could be found for logger \"gensim.models.doc2vec\"\n"
      "main: running command dialog...\n"
      "say_to_user_with_referents: What should I do? {}\n"
      "get_from_user (raw): 'Go to Bob's office'\n"
      "get_from_uschmod: cannot access 'www/client/x.rmsgs.txt': No such file or directory\n"
      "er (processed): 'go to bob s office'\n"
      "say_to_user: Sorry, I didn't understand that./home/jesse/.local/lib/python3.5/site-packages/gensim/x.py:7: "
      "FutureWarning: no\n"
      "  if np.issubdtype(vec.dtype, np.int):\n"
      "\n"
      "say_to_user_with_referents: Where should I go? {'action': 'walk'}\n"
      "get_from_user (raw): '3512'\n"
      "get_from_user (processed): '3512'\n"
      "perform_action: {'action': 'walk', 'goal': '3512', 'patient': None}\n"
      "say_to_user_with_referents: You want me to";  // cut off when the process was killed
  auto parsed = ParseStudyLog(log, "x.log");
  ASSERT_TRUE(parsed.ok()) << parsed.status().message();
  ASSERT_EQ(parsed->dialogs.size(), 1u);
  const LogDialog& d = parsed->dialogs[0];
  ASSERT_EQ(d.turns.size(), 2u);
  EXPECT_EQ(d.turns[0].input.text, "Go to Bob's office");  // '%s', not a repr: the quote stays
  EXPECT_EQ(d.turns[0].processed, "go to bob s office");
  EXPECT_EQ(d.turns[0].line, 5);
  EXPECT_EQ(d.turns[0].output.text, "Sorry, I didn't understand that. Where should I go?");
  EXPECT_EQ(d.turns[1].question.kind, QuestionKind::kOpenRole);
  ASSERT_TRUE(d.turns[1].output.action);
  EXPECT_EQ(d.turns[1].output.action->roles.at("goal"), "3512");
  EXPECT_EQ(d.turns[1].output.action->roles.count("patient"), 0u);
}

TEST(StudyLog, ACutOffInputOnTheLastLineIsDropped) {
  auto parsed = ParseStudyLog(
      "main: running command dialog...\n"
      "say_to_user_with_referents: Among these nearby objects, could you show me one you would use the word 'red' "
      "when describing, or shake your head if there are none? {}\n"
      "get_oidx_from_user: 1",
      "c.log");
  ASSERT_TRUE(parsed.ok()) << parsed.status().message();
  ASSERT_EQ(parsed->dialogs.size(), 1u);
  EXPECT_TRUE(parsed->dialogs[0].turns.empty());
  ASSERT_TRUE(parsed->dialogs[0].opening);
  EXPECT_EQ(parsed->dialogs[0].opening->expects, dialog::Expects::kObject);
}

TEST(StudyLog, ABrokenLineIsReportedWithFileAndLine) {
  const std::string log =
      "main: running command dialog...\n"
      "say_to_user_with_referents: What should I do? {}\n"
      "get_oidx_from_user: two\n"
      "say_to_user: x\n";
  auto parsed = ParseStudyLog(log, "w.log");
  ASSERT_FALSE(parsed.ok());
  EXPECT_NE(parsed.status().message().find("w.log:3: "), std::string::npos) << parsed.status().message();
}

TEST(StudySession, Icra2019SessionGivesItsDialogsTurnsAndLabels) {
  StudySession s = Read("icra2019/fold0/train", "5a347408316cd");
  EXPECT_EQ(s.shape, StudyShape::kPaper);
  ASSERT_EQ(s.dialogs.size(), 2u);
  const StudyDialog& walk = s.dialogs[0];
  EXPECT_EQ(walk.position, 0);
  EXPECT_EQ(walk.task_type, "walking");
  EXPECT_EQ(walk.task, (RoleValues{{"action", "walk"}, {"goal", "3432"}}));
  ASSERT_TRUE(walk.chosen);
  EXPECT_EQ(*walk.chosen, (RoleValues{{"action", "walk"}, {"goal", "3430"}}));
  EXPECT_EQ(walk.status, "done");
  ASSERT_TRUE(walk.opening);
  EXPECT_EQ(walk.opening->text, "What should I do?");
  EXPECT_EQ(Kinds(walk), (std::vector<std::string>{"open_task", "concept_show", "concept_show", "concept_show",
                                                    "concept_show", "concept_show", "confirm_role", "confirm_role",
                                                    "open_role", "confirm_task", "open_role", "open_role",
                                                    "confirm_task"}));
  EXPECT_EQ(walk.turns[0].input.kind, InputKind::kText);
  EXPECT_EQ(walk.turns[0].input.text, "go to the office");
  EXPECT_EQ(walk.turns[1].input.kind, InputKind::kNoneOfThem);  // no 'white' object: 8 labels of 0
  EXPECT_EQ(walk.turns[1].labels.size(), 8u);
  EXPECT_EQ(walk.turns[2].input.kind, InputKind::kObject);
  EXPECT_EQ(walk.turns[2].input.oidx, 2);
  ASSERT_EQ(walk.turns[2].labels.size(), 1u);
  EXPECT_EQ(walk.turns[2].labels[0].predicate, "container");
  EXPECT_TRUE(walk.turns[2].labels[0].label);
  EXPECT_EQ(walk.turns[6].input.kind, InputKind::kText);  // "go to office p" to a yes/no question
  EXPECT_EQ(walk.turns[7].input.kind, InputKind::kYes);
  EXPECT_EQ(dialog::RoleName(walk.turns[8].question.role), std::string("goal"));
  EXPECT_EQ(walk.turns[9].question.known.at(dialog::Role::kGoal), "3402");
  ASSERT_TRUE(walk.turns.back().output.action);
  EXPECT_EQ(walk.turns.back().output.action->roles.at("goal"), "3430");
  const StudyDialog& deliver = s.dialogs[1];
  EXPECT_EQ(deliver.status, "exited");
  EXPECT_FALSE(deliver.chosen);
  EXPECT_EQ(deliver.turns.size(), 17u);
  EXPECT_EQ(deliver.turns[3].question.kind, QuestionKind::kNewWordSynonym);
  EXPECT_EQ(deliver.turns[3].question.neighbour, "container");
  EXPECT_EQ(LabelCount(s), 19u);  // all of <uid>.json's, on the turns that asked
  EXPECT_TRUE(s.labels_unattached.empty());
  ASSERT_TRUE(s.survey);
  EXPECT_EQ(s.survey->answers[0], 1);
  EXPECT_EQ(s.survey->answers[2], 5);
  EXPECT_EQ(s.survey->answers[6], 0);
}

TEST(StudySession, DrawnTasksWithoutADialogAreExited) {
  StudySession s = Read("icra2019/fold0/train", "5a346f101ed71");
  ASSERT_EQ(s.dialogs.size(), 3u);
  EXPECT_EQ(s.dialogs[2].task_type, "relocation");
  EXPECT_EQ(s.dialogs[2].status, "exited");
  EXPECT_TRUE(s.dialogs[2].turns.empty());
  EXPECT_EQ(s.dialogs[1].status, "done");  // chosen.txt, though the log was cut before the action
  ASSERT_TRUE(s.survey);
  EXPECT_NE(s.survey->comment.find("images didn't load"), std::string::npos);
}

TEST(StudySession, V2SessionWithEnumerationSynonymsAndYesNoConcepts) {
  StudySession s = Read("v2/fold2/train", "5c1bfaec9cc69");
  EXPECT_EQ(s.shape, StudyShape::kRandom);
  ASSERT_EQ(s.dialogs.size(), 1u);
  const StudyDialog& d = s.dialogs[0];
  EXPECT_EQ(d.position, 0);
  EXPECT_EQ(d.task_number, 2);
  EXPECT_EQ(d.task_type, "delivery");
  EXPECT_EQ(d.status, "done");
  ASSERT_EQ(d.turns.size(), 14u);
  const StudyTurn& pick = d.turns[11];
  EXPECT_EQ(pick.question.kind, QuestionKind::kChooseRole);
  EXPECT_EQ(pick.question.role, dialog::Role::kPatient);
  EXPECT_EQ(pick.input.kind, InputKind::kChoice);
  EXPECT_EQ(pick.input.choice, "oidx_6");  // what the agent went on with
  EXPECT_EQ(pick.enum_index, 6);
  // The output before it asked for the pick: it shows as a choice, not as the open question its words repeat.
  EXPECT_EQ(d.turns[10].output.expects, dialog::Expects::kChoice);
  EXPECT_EQ(d.turns[10].output.question.kind, "choose_role");
  EXPECT_EQ(d.turns[10].output.text, "Sorry, I didn't understand that. What should I find to deliver?");
  ASSERT_EQ(d.turns[2].synonymy.size(), 1u);
  EXPECT_EQ(d.turns[2].synonymy[0].neighbor, "spices");
  EXPECT_TRUE(d.turns[2].synonymy[0].answer);
  ASSERT_EQ(d.turns[6].synonymy.size(), 1u);
  EXPECT_EQ(d.turns[6].synonymy[0].new_word, "pill");
  // 'beans' shown, 'box' and 'beans' asked yes/no: the agent labelled its predicates bean, container, bean.
  ASSERT_EQ(d.turns[7].labels.size(), 1u);
  EXPECT_EQ(d.turns[7].labels[0].predicate, "bean");
  EXPECT_EQ(d.turns[7].labels[0].oidx, 9);
  ASSERT_EQ(d.turns[8].labels.size(), 1u);
  EXPECT_EQ(d.turns[8].question.kind, QuestionKind::kConceptYesNo);
  EXPECT_EQ(d.turns[8].question.oidx, 9);
  EXPECT_EQ(d.turns[8].labels[0].predicate, "container");
  EXPECT_FALSE(d.turns[8].labels[0].label);
  ASSERT_EQ(d.turns[9].labels.size(), 1u);
  EXPECT_EQ(d.turns[9].labels[0].oidx, 21);
  EXPECT_EQ(d.turns[12].question.known.at(dialog::Role::kPatient), "oidx_6");
  ASSERT_TRUE(s.survey);
  EXPECT_FALSE(s.survey->answers[4]);  // use_navigation: not asked in a delivery HIT
  EXPECT_EQ(s.survey->answers[5], 0);
}

TEST(StudySession, InitSessionGivesCommandsAndRephrasings) {
  StudySession s = Read("icra2019/init", "5a149584b5ec0");
  EXPECT_EQ(s.shape, StudyShape::kInit);
  ASSERT_EQ(s.dialogs.size(), 3u);
  EXPECT_EQ(s.dialogs[0].task_type, "walking");
  EXPECT_EQ(s.dialogs[0].task, (RoleValues{{"action", "walk"}}));
  EXPECT_EQ(s.dialogs[0].status, "answered");
  EXPECT_EQ(s.dialogs[0].command, "Go to the pod.");
  EXPECT_EQ(s.dialogs[0].rephrasing, "You should be in the pod room.");
  EXPECT_EQ(s.dialogs[2].command, "Get the spice in the southwest pod and bring it to the northwest pod");
  EXPECT_EQ(Kinds(s.dialogs[1]), (std::vector<std::string>{"open_task", "rephrase_task"}));
  EXPECT_FALSE(s.dialogs[1].chosen);
}

TEST(StudySession, ChmodSplicedIntoAnInputLineKeepsTheInput) {
  StudySession s = Read("icra2019/fold0/train", "5a34773b68b48");
  bool found = false;
  for (const StudyTurn& t : s.dialogs[0].turns)
    if (t.processed == "lab across from dr sybil smalt") {
      found = true;
      EXPECT_EQ(t.input.text, "lab across from Dr. Sybil Smalt");
      EXPECT_EQ(t.line, 71);
    }
  EXPECT_TRUE(found);
}

TEST(StudySession, BrokenLogIsReportedByFileAndLine) {
  auto s = ReadStudySession(FilesOf("broken/fold0/train", "5a347408316cd"), StudyShape::kPaper);
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.status().message().find("logs/5a347408316cd.log:60: bad action"), std::string::npos)
      << s.status().message();
}

// The worker's texts as commands-train.jsonl (built from the original's own
// extraction) has them: the first command and every role answer.
TEST(StudySession, OpenTaskAndRoleAnswersMatchCommandsTrain) {
  std::ifstream in(kStudy + "/commands-fixtures.jsonl");
  int checked = 0;
  for (std::string line; std::getline(in, line);) {
    nlohmann::json c = nlohmann::json::parse(line);
    StudySession s = Read(c["source"], c["uid"]);
    const StudyDialog* dialog = nullptr;
    for (const StudyDialog& d : s.dialogs)
      if (TaskJson(d.task) == c["task"]) dialog = &d;
    ASSERT_NE(dialog, nullptr) << line;
    ASSERT_FALSE(dialog->turns.empty());
    EXPECT_EQ(dialog->turns[0].question.kind, QuestionKind::kOpenTask);
    EXPECT_EQ(dialog->turns[0].processed, c["command"].get<std::string>());
    std::vector<std::pair<std::string, std::string>> mine, theirs;
    for (const StudyTurn& t : dialog->turns)
      if (t.question.kind == QuestionKind::kOpenRole) mine.push_back({dialog::RoleName(t.question.role), t.processed});
    for (const auto& a : c["role_answers"]) theirs.push_back({a["role"], a["utterance"]});
    std::sort(mine.begin(), mine.end());
    std::sort(theirs.begin(), theirs.end());
    const bool log_complete = dialog->turns.back().output.action.has_value();
    if (log_complete) EXPECT_EQ(mine, theirs) << line;
    else EXPECT_TRUE(std::includes(theirs.begin(), theirs.end(), mine.begin(), mine.end())) << line;
    ++checked;
  }
  EXPECT_EQ(checked, 5);
}

}  // namespace
}  // namespace gda::learning

namespace gda::learning {
namespace {

// A real ICRA session: asked whether 'you' and 'need' are properties of
// things, the worker said no (and first typed a command, which is no answer).
TEST(WordKinds, ARealWorkersNoToTheNewWordQuestionIsKept) {
  StudySession s = Read("icra2019/fold0/train", "5a34773b68b48");
  FinishedDialog d;
  for (const StudyDialog& sd : s.dialogs)
    for (size_t i = 0; i < sd.turns.size(); ++i) AddTurn(TurnRecord(sd.turns[i], static_cast<int>(i) + 1), &d);
  ASSERT_GE(d.word_kinds.size(), 2u);
  EXPECT_EQ(d.word_kinds[0], (std::pair<std::string, bool>{"you", false}));
  EXPECT_EQ(d.word_kinds[1], (std::pair<std::string, bool>{"need", false}));
  for (const auto& [word, yes] : d.word_kinds) EXPECT_NE(word, "") << "every answer names its word";
}

}  // namespace
}  // namespace gda::learning
