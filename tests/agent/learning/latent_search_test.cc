#include "agent/learning/latent_search.h"

#include <gtest/gtest.h>

#include "tests/agent/learning/learning_fixtures.h"

namespace gda::learning {
namespace {

SearchWorld InitialSearchWorld(const perception::ConceptStore* concepts) {
  dialog::AgentModel& m = InitialAgent();
  SearchWorld w;
  w.lexicon = &m.lexicon();
  w.weights = &m.weights();
  w.similarity = m.similarity();
  w.office = &m.world().office();
  w.grounding.items = m.config().items;
  w.concepts = [concepts](const std::string& p, int o) { return concepts->Confidence(p, o); };
  return w;
}

// Real commands of the 2017-18 workers, with the task they were shown.
TEST(SearchLatentForms, FindsTheParseThatGroundsToTheTask) {
  const perception::ConceptStore& concepts = InitialAgent().concepts();
  std::vector<GroundedPair> pairs = {
      {"go to walter 's office", "M", dialog::Role::kAction, "walk(3422)", "w", ""},
      {"you need to go to the lounge", "M", dialog::Role::kAction, "walk(3514)", "w", ""},
      {"walter 's office", "NP", dialog::Role::kGoal, "3422", "w", ""},
      {"kitchen", "NP", dialog::Role::kGoal, "3514", "w", ""},  // a wrong answer: the kitchen is not 3514
      {"go to the top left pod", "M", dialog::Role::kAction, "walk(3408)", "w", ""},
  };
  LatentSearchOptions options;
  options.threads = 2;
  LatentSearchStats stats;
  auto found = SearchLatentForms(InitialSearchWorld(&concepts), pairs, options, &stats);
  ASSERT_TRUE(found.ok()) << found.status().message();
  ASSERT_EQ(found->size(), 5u);
  ASSERT_TRUE((*found)[0]);
  EXPECT_EQ((*found)[0]->category, "M");
  EXPECT_EQ((*found)[0]->form, "walk(a_l(lambda x:l.(and(office(x), possesses(w, x)))))");
  // 3514 is one of two lounges: "the lounge" leaves the other as likely, so it
  // is no gold form for 3514 (nor is "the pod" for 3408, skipping "top left").
  EXPECT_FALSE((*found)[1]) << (*found)[1]->form;
  ASSERT_TRUE((*found)[2]);
  EXPECT_EQ((*found)[2]->category, "NP");
  EXPECT_FALSE((*found)[3]) << (*found)[3]->form;
  ASSERT_TRUE((*found)[4]);
  EXPECT_EQ((*found)[4]->form, "walk(a_l(lambda x:l.(and(north(x), and(west(x), pod(x))))))");
  EXPECT_EQ(stats.searched, 5);
  EXPECT_EQ(stats.found, 3);
}

// Workers answer role questions with whole commands. Read as the role's NP
// they would skip "go to" or "deliver", and one skip weight for every known
// word would teach the parser to drop the verbs of first commands too.
TEST(SearchLatentForms, AnAnswerThatIsACommandIsReadAsTheTaskOrNotAtAll) {
  const perception::ConceptStore& concepts = InitialAgent().concepts();
  std::vector<GroundedPair> pairs = {
      {"Go to Walter Ward's office.", "NP", dialog::Role::kGoal, "3422", "w", "walk(3422)"},
      {"walter 's office", "NP", dialog::Role::kGoal, "3422", "w", "walk(3422)"},
      // What should I deliver? Not the whole task, and as the patient's NP it
      // would leave out the verb: no pair. Without it, the NP.
      {"deliver the can", "NP", dialog::Role::kPatient, "oidx_26", "w", "bring(oidx_26, p)"},
      {"the can", "NP", dialog::Role::kPatient, "oidx_26", "w", "bring(oidx_26, p)"},
  };
  LatentSearchOptions options;
  auto found = SearchLatentForms(InitialSearchWorld(&concepts), pairs, options, nullptr);
  ASSERT_TRUE(found.ok()) << found.status().message();
  ASSERT_TRUE((*found)[0] && (*found)[1]);
  EXPECT_EQ((*found)[0]->category, "M");
  EXPECT_EQ((*found)[0]->form, "walk(a_l(lambda x:l.(and(office(x), possesses(w, x)))))");
  EXPECT_EQ((*found)[1]->category, "NP");  // a bare answer stays the role's value
  EXPECT_EQ((*found)[1]->form, "a_l(lambda x:l.(and(office(x), possesses(w, x))))");
  EXPECT_FALSE((*found)[2]) << (*found)[2]->form;
  ASSERT_TRUE((*found)[3]);
  EXPECT_EQ((*found)[3]->form, "a_i(lambda x:i.(can(x)))");
}

// The same answers on one thread and on three.
TEST(SearchLatentForms, ThreadsDoNotChangeTheResult) {
  const perception::ConceptStore& concepts = InitialAgent().concepts();
  Conversations c = SampleConversations();
  std::vector<GroundedPair> pairs = InducePairs(c.dialogs, nullptr);
  ASSERT_GT(pairs.size(), 20u);
  LatentSearchOptions one, three;
  one.threads = 1;
  three.threads = 3;
  auto a = SearchLatentForms(InitialSearchWorld(&concepts), pairs, one, nullptr);
  auto b = SearchLatentForms(InitialSearchWorld(&concepts), pairs, three, nullptr);
  ASSERT_TRUE(a.ok() && b.ok());
  int found = 0;
  for (size_t i = 0; i < pairs.size(); ++i) {
    ASSERT_EQ((*a)[i].has_value(), (*b)[i].has_value()) << pairs[i].utterance;
    if ((*a)[i]) {
      EXPECT_EQ((*a)[i]->form, (*b)[i]->form) << pairs[i].utterance;
    }
    found += (*a)[i].has_value();
  }
  EXPECT_GT(found, 5);
}

}  // namespace
}  // namespace gda::learning
