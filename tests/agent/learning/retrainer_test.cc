#include "agent/learning/retrainer.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "agent/dialog/command_eval.h"
#include "agent/dialog/understanding.h"
#include "tests/agent/learning/learning_fixtures.h"

namespace gda::learning {
namespace {

using dialog::Role;

// The top grounded action of `utterance` under `m`, as eval-parser scores it.
dialog::TaskValues TopTask(const dialog::AgentModel& m, const std::string& utterance) {
  std::lock_guard<std::mutex> lock(m.parse_mutex());
  grounding::Grounder grounder(&m.kb(), &m.lexicon().ontology(), grounding::GroundingOptions{m.config().items},
                               [&m](const std::string& p, int o) { return m.concepts().Confidence(p, o); });
  return dialog::TopAction(dialog::Understand(m.parser(), grounder, m.kb(), utterance, {}));
}

// Real votes of the fold0 workers (user_data/5a346f101ed71.json and others):
// 'yellow' for 2 (yes) and 10, 3, 27 (no); 'can' likewise; a careless synonym. Their 'shiny'
// is 'glossy' here: the world's vocabulary (data/ispy32/predicates.txt) has 'shiny' from the start.
void AddRealVotes(Conversations* c) {
  const std::vector<std::tuple<const char*, int, bool, const char*>> votes = {
      {"yellow", 2, true, "a"},    {"yellow", 2, true, "b"},  {"yellow", 10, false, "a"}, {"yellow", 3, false, "b"},
      {"yellow", 27, false, "a"},  {"can", 2, true, "a"},     {"can", 10, true, "b"},     {"can", 3, false, "a"},
      {"can", 27, false, "b"},     {"glossy", 2, true, "a"},   {"glossy", 3, false, "a"},   {"glossy", 10, true, "b"},
      {"glossy", 27, false, "b"}};
  for (const auto& [p, o, y, w] : votes) c->labels.push_back({p, o, y, w, "fold0"});
  c->synonymy.push_back({"tin", "metallic", true, "a", "fold0"});
  c->synonymy.push_back({"tin", "metallic", true, "b", "fold0"});
  c->synonymy.push_back({"your", "can", true, "a", "fold0"});  // closed-class: never a concept word
  c->synonymy.push_back({"your", "can", true, "b", "fold0"});
}

RetrainOptions QuickOptions() {
  RetrainOptions o;
  o.epochs = 2;
  o.validation_share = 0;  // the sample is small; every worker is learnt from
  o.search.threads = 2;
  return o;
}

TEST(Retrain, LearnsToParseRealCommandsTheInitialAgentMissed) {
  Conversations c = SampleConversations();
  AddRealVotes(&c);
  RetrainReport report;
  auto trained = Retrain(InitialAgent(), TestWorld(), c, QuickOptions(), &report);
  ASSERT_TRUE(trained.ok()) << trained.status().message();
  EXPECT_EQ(report.chosen_round, 2);
  EXPECT_GT(report.pairs_found, 20);
  EXPECT_GT(report.lexical_entries_after, report.lexical_entries_before);

  int initial_right = 0, trained_right = 0;
  std::vector<std::string> learnt;
  for (const FinishedDialog& d : c.dialogs) {
    if (!d.Succeeded()) continue;
    const bool before = TopTask(InitialAgent(), d.commands.front()) == d.drawn;
    const bool after = TopTask(**trained, d.commands.front()) == d.drawn;
    initial_right += before;
    trained_right += after;
    if (after && !before) learnt.push_back(d.commands.front());
  }
  EXPECT_GT(trained_right, initial_right);
  // A worker's delivery said with 'take', which the seed lexicon has only for relocations.
  EXPECT_NE(std::find(learnt.begin(), learnt.end(), "take this can to david daniel please"), learnt.end())
      << "learnt " << learnt.size() << " commands: " << testing::PrintToString(learnt)
      << "; the Initial agent got " << initial_right << ", the trained one " << trained_right;
  // The base agent is untouched.
  EXPECT_EQ(InitialAgent().lexicon().entries().size(), static_cast<size_t>(report.lexical_entries_before));
}

// Each round's entries for words the base lacks are also scored alone on the
// base parser; whichever candidate is chosen, the held-out workers chose it.
TEST(Retrain, EachRoundsNewWordsAreACandidateOfTheirOwn) {
  Conversations c = SampleConversations();
  AddRealVotes(&c);
  RetrainOptions o = QuickOptions();
  o.validation_share = 0.4;
  RetrainReport report;
  auto trained = Retrain(InitialAgent(), TestWorld(), c, o, &report);
  ASSERT_TRUE(trained.ok()) << trained.status().message();
  ASSERT_GT(report.rounds.size(), 1u);
  ASSERT_GT(report.rounds[0].validation.commands, 0);
  const RoundFigures& chosen = report.rounds.at(report.chosen_round);
  const double score =
      report.chosen_new_words_only ? chosen.new_words_validation.Score() : chosen.validation.Score();
  // A round's new words win by any margin; a whole retrained parser must win
  // with more held-out items better than worse beyond chance (sign test).
  for (size_t i = 1; i < report.rounds.size(); ++i) {
    EXPECT_GT(report.rounds[i].new_words_validation.commands, 0) << "round " << i;
    EXPECT_LE(report.rounds[i].new_words_validation.Score(), score + 1e-12) << "round " << i;
  }
  if (report.chosen_round > 0 && !report.chosen_new_words_only) {
    EXPECT_LE(PairedSignTest(chosen.validation, report.rounds[0].validation).p, 0.05);
  }
  EXPECT_GE(score, report.rounds[0].validation.Score());
  nlohmann::json j = report.ToJson();
  EXPECT_TRUE(j.contains("chosen_new_words_only"));
  EXPECT_TRUE(j["rounds"][1].contains("new_words_validation"));
}

TEST(Retrain, VotesBecomeConceptsAndCarelessSynonymsAreRefused) {
  Conversations c = SampleConversations();
  AddRealVotes(&c);
  RetrainOptions o = QuickOptions();
  o.parser = false;  // Trained*: concepts only
  RetrainReport report;
  auto trained = Retrain(InitialAgent(), TestWorld(), c, o, &report);
  ASSERT_TRUE(trained.ok()) << trained.status().message();
  const perception::ConceptStore& concepts = (*trained)->concepts();
  // A labelled object takes its votes: two yes votes for 2, one no for 10.
  EXPECT_GT(concepts.Confidence("yellow", 2), 0.6);
  EXPECT_LT(concepts.Confidence("yellow", 10), 0.4);
  ASSERT_TRUE(concepts.Has("glossy")) << "a new word becomes a predicate";
  EXPECT_EQ(report.new_words, std::vector<std::string>{"glossy"});
  EXPECT_TRUE((*trained)->lexicon().HasWord("glossy"));
  EXPECT_EQ(concepts.Canonical("tin"), "metallic");
  EXPECT_FALSE(concepts.Has("your"));
  EXPECT_FALSE((*trained)->lexicon().HasWord("your"));
  EXPECT_EQ(report.chosen_round, 0);
  EXPECT_TRUE(report.rounds.empty()) << "perception only: no parser rounds";
}

int VotesHeld(const perception::ConceptStore& concepts) {
  int n = 0;
  for (const std::string& p : concepts.Predicates())
    if (const perception::ConceptModel* m = concepts.Find(p))
      for (const auto& [oidx, v] : m->labels()) n += v.total();
  return n;
}

// The validation workers choose the parser; their votes are more evidence for
// the concept models, whose method they choose nothing of.
TEST(Retrain, TheConceptModelsLearnFromTheValidationWorkersToo) {
  Conversations c = SampleConversations();
  AddRealVotes(&c);
  RetrainOptions o = QuickOptions();
  o.parser = false;
  o.validation_share = 0.5;
  RetrainReport every, validated;
  auto all = Retrain(InitialAgent(), TestWorld(), c, o, &every);
  ASSERT_TRUE(all.ok()) << all.status().message();
  o.concepts_from_every_worker = false;
  auto held_out = Retrain(InitialAgent(), TestWorld(), c, o, &validated);
  ASSERT_TRUE(held_out.ok()) << held_out.status().message();
  EXPECT_EQ(VotesHeld((*all)->concepts()), 13) << "both workers' votes";
  EXPECT_EQ(every.label_votes, 13);
  EXPECT_LT(VotesHeld((*held_out)->concepts()), 13) << "the training workers' only";
  EXPECT_EQ(VotesHeld((*held_out)->concepts()), validated.label_votes);
  // The gate's figures are the validated agent's either way.
  EXPECT_EQ(every.validation.ToJson(), validated.validation.ToJson());
}

TEST(Retrain, VotesFromPhasesTheBaseLearntAreNotCountedTwice) {
  Conversations c;
  AddRealVotes(&c);
  RetrainOptions o = QuickOptions();
  o.parser = false;
  o.labels_already_learnt = {"fold0"};
  RetrainReport report;
  auto trained = Retrain(InitialAgent(), TestWorld(), c, o, &report);
  ASSERT_TRUE(trained.ok()) << trained.status().message();
  EXPECT_EQ(report.label_votes, 0);
  EXPECT_FALSE((*trained)->concepts().Has("glossy"));
}

TEST(ValidationFigures, TheSignTestCountsItemsBetterAndWorseNotTies) {
  ValidationFigures a, b;
  a.items = {1, 1, 1, 1, 1, 1, 1, 1, 1, 1, 2};
  b.items = {0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 2};
  const SignTest ten = PairedSignTest(a, b);
  EXPECT_EQ(ten.better, 10);
  EXPECT_EQ(ten.worse, 0);
  EXPECT_NEAR(ten.p, 1.0 / 1024, 1e-12) << "10 better, none worse, one tie";
  EXPECT_NEAR(PairedSignTest(b, a).p, 1.0, 1e-12);
  // One command's worth on 25 items that differ: chance.
  a.items.assign(25, 0), b.items.assign(25, 0);
  for (int i = 0; i < 13; ++i) a.items[i] = 1;
  for (int i = 13; i < 25; ++i) b.items[i] = 1;
  EXPECT_NEAR(PairedSignTest(a, b).p, 0.5, 1e-12);
  b.items.pop_back();
  EXPECT_EQ(PairedSignTest(a, b).p, 1.0) << "not the same items";
}

TEST(BinomialUpperTail, IsTheChanceOfAtLeastThatMany) {
  EXPECT_NEAR(BinomialUpperTail(2, 2, 0.3), 0.09, 1e-12);
  EXPECT_NEAR(BinomialUpperTail(3, 4, 0.5), 5.0 / 16, 1e-12);
  EXPECT_DOUBLE_EQ(BinomialUpperTail(0, 5, 0.3), 1.0);
  EXPECT_DOUBLE_EQ(BinomialUpperTail(6, 5, 0.3), 0.0);
  EXPECT_DOUBLE_EQ(BinomialUpperTail(5, 5, 1.0), 1.0);  // certain, not NaN
  EXPECT_DOUBLE_EQ(BinomialUpperTail(1, 5, 0.0), 0.0);
}

TEST(ValidationFigures, WorseOnAnyFigureIsNotPromotable) {
  ValidationFigures parent, better, worse_task, worse_concepts;
  parent.commands = better.commands = worse_task.commands = worse_concepts.commands = 100;
  parent.full_task = 0.08, parent.action = 0.40, parent.concept_predicates = 10, parent.concept_auc = 0.60;
  better = parent;
  better.full_task = 0.10;
  worse_task = better;
  worse_task.action = 0.39;
  worse_concepts = better;
  worse_concepts.concept_auc = 0.55;
  EXPECT_TRUE(better.NoWorseThan(parent));
  EXPECT_TRUE(parent.NoWorseThan(parent));
  EXPECT_FALSE(worse_task.NoWorseThan(parent));
  EXPECT_FALSE(worse_concepts.NoWorseThan(parent));
  ValidationFigures unmeasured;  // nobody held out: nothing to be worse on
  EXPECT_TRUE(unmeasured.NoWorseThan(parent));
}

// The held-out workers' answers to open role questions are scored too (each
// misread one is a question asked again): "bob 's office" answers where to go,
// "the lounge" names two rooms and picks neither, and an answer about a role
// the task lacks is left out.
TEST(ValidationFigures, RoleAnswersAreScoredAgainstTheTask) {
  Conversations c;
  FinishedDialog d;
  d.worker = "w1";
  d.drawn = {{Role::kAction, "walk"}, {Role::kGoal, "3510"}};
  d.performed = d.drawn;
  d.commands = {"go to the lab"};
  d.role_answers = {{Role::kGoal, "bob 's office"}, {Role::kGoal, "the lounge"}, {Role::kPatient, "the can"}};
  c.dialogs.push_back(d);
  const ValidationFigures f = Validate(InitialAgent(), c);
  EXPECT_EQ(f.commands, 1);
  EXPECT_EQ(f.answers, 2);
  EXPECT_DOUBLE_EQ(f.answer_accuracy, 0.5);
  EXPECT_DOUBLE_EQ(f.Score(), (f.full_task + f.action + f.role_f1 + 0.5) / 4);
}

TEST(SplitByWorker, AWorkersDialogsAndVotesStayTogether) {
  Conversations c = SampleConversations();
  AddRealVotes(&c);
  Conversations train, validation;
  SplitByWorker(c, 0.3, 1, &train, &validation);
  EXPECT_FALSE(train.dialogs.empty());
  EXPECT_FALSE(validation.dialogs.empty());
  EXPECT_EQ(train.dialogs.size() + validation.dialogs.size(), c.dialogs.size());
  for (const FinishedDialog& d : validation.dialogs)
    for (const FinishedDialog& t : train.dialogs) ASSERT_NE(d.worker, t.worker);
  for (const ConceptVote& v : validation.labels) EXPECT_TRUE(IsValidationWorker(v.worker, 0.3, 1));
}

}  // namespace
}  // namespace gda::learning
