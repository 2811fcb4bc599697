#include "agent/learning/word_concepts.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "agent/dialog/command_eval.h"
#include "agent/dialog/understanding.h"
#include "tests/agent/learning/learning_fixtures.h"

namespace gda::learning {
namespace {

TEST(SpellingVariants, PluralsAndOneLetterInLongerWords) {
  EXPECT_TRUE(SpellingVariants("can", "cans"));
  EXPECT_TRUE(SpellingVariants("boxes", "box"));
  EXPECT_TRUE(SpellingVariants("chip", "chips"));
  EXPECT_TRUE(SpellingVariants("grey", "gray"));
  EXPECT_TRUE(SpellingVariants("printetr", "printer"));
  EXPECT_TRUE(SpellingVariants("botle", "bottle"));
  EXPECT_FALSE(SpellingVariants("can", "cap"));  // short words: two words
  EXPECT_FALSE(SpellingVariants("aspirin", "bean"));
  EXPECT_FALSE(SpellingVariants("pill", "pink"));  // two letters
  EXPECT_FALSE(SpellingVariants("potato", "pot"));
}

// The Initial parser plus induced entries like those a round learnt from the
// ICRA workers' deliveries (aspirin :- N : bean for the zinc pill jar).
parser::ParserModel WithInduced(const std::vector<std::string>& lines) {
  std::lock_guard<std::mutex> lock(InitialAgent().parse_mutex());
  auto model = InitialAgent().CopyParserModel();
  EXPECT_TRUE(model.ok()) << model.status().message();
  for (const std::string& line : lines) {
    auto e = model->lexicon->ParseLine(line);
    EXPECT_TRUE(e.ok()) << line << ": " << e.status().message();
    e->source = parser::EntrySource::kInduced;
    model->lexicon->Add(std::move(*e));
  }
  return std::move(*model);
}

const std::vector<std::string> kInduced = {
    "aspirin :- N : lambda x:i.(thin(x))",
    "chip :- NP/N : lambda P:<i,t>.(a_i(lambda x:i.(and(P(x), hollow(x)))))",
    "grey :- NP : a_i(lambda x:i.(gray(x)))",
    "medicine :- N : lambda x:i.(object(x))",
    "medicine :- NP : a_i(lambda x:i.(plastic(x)))",
    "got :- M/PP : lambda x:l.(walk(x))",
    "can :- N : lambda x:i.(thin(x))",  // a word the base reads already
    "your :- N : lambda x:i.(thin(x))"};

bool MayName(const std::string& w) { return w != "your"; }

TEST(WordConcepts, WordsInducedAsAPropertyOfThingsAreListedWithWhatTheyMean) {
  const parser::ParserModel model = WithInduced(kInduced);
  const std::vector<WordConcept> words =
      InducedPropertyWords(InitialAgent().lexicon(), model, InitialAgent().concepts(), MayName);
  ASSERT_EQ(words.size(), 3u) << testing::PrintToString(words.size());
  EXPECT_EQ(words[0].word, "aspirin");
  EXPECT_EQ(words[0].induced, "thin");
  EXPECT_EQ(words[0].concept, "aspirin");
  EXPECT_EQ(words[1].word, "chip");
  EXPECT_EQ(words[1].concept, "chips");  // what it spells, not the hollow induction found
  EXPECT_EQ(words[2].word, "medicine");
  EXPECT_EQ(words[2].induced, "object,plastic");
  EXPECT_EQ(words[2].concept, "medicine");
}

TEST(WordConcepts, AnInducedWordGroundsThroughItsOwnDescriptions) {
  const parser::ParserModel model = WithInduced(kInduced);
  perception::ConceptStore concepts = InitialAgent().concepts();
  std::vector<WordConcept> words = InducedPropertyWords(InitialAgent().lexicon(), model, concepts, MayName);
  auto rewritten = WithWordConcepts(model, &words, &concepts);
  ASSERT_TRUE(rewritten.ok()) << rewritten.status().message();
  ASSERT_EQ(words.size(), 3u);
  EXPECT_TRUE(concepts.Has("aspirin"));
  EXPECT_TRUE(concepts.Has("medicine"));
  EXPECT_FALSE(concepts.Has("chip"));
  std::vector<std::string> lines;
  for (size_t i = 0; i < rewritten->lexicon->entries().size(); ++i)
    if (rewritten->lexicon->entry(i).source == parser::EntrySource::kInduced)
      lines.push_back(rewritten->lexicon->EntryLine(i));
  auto has = [&lines](const std::string& l) { return std::find(lines.begin(), lines.end(), l) != lines.end(); };
  EXPECT_TRUE(has("aspirin :- N : aspirin")) << testing::PrintToString(lines);
  EXPECT_TRUE(has("chip :- N : chips"));
  EXPECT_FALSE(has(kInduced[0]));
  EXPECT_FALSE(has(kInduced[1]));
  EXPECT_TRUE(has(kInduced[2]));  // grey :- gray: a spelling of what it was explained by
  EXPECT_TRUE(has(kInduced[5]));  // got: not a property word

  // Three of five workers who described the pepper container called it
  // aspirin (so this test's descriptions say); the zinc pill jar and the
  // pringles were described without the word. The Initial agent's concepts
  // have no labels: 'thin' holds of every object alike.
  ASSERT_TRUE(concepts.SetDescriptions({{"aspirin", {{25, 3}}}}, std::map<int, int>{{25, 5}, {6, 6}, {13, 8}}).ok());
  auto agent = dialog::AgentModel::FromParts(TestWorld(), std::move(*rewritten), std::move(concepts),
                                             InitialAgent().config(), false);
  ASSERT_TRUE(agent.ok()) << agent.status().message();
  std::lock_guard<std::mutex> lock((*agent)->parse_mutex());
  const dialog::AgentModel& m = **agent;
  grounding::Grounder grounder(&m.kb(), &m.lexicon().ontology(), grounding::GroundingOptions{m.config().items},
                               [&m](const std::string& p, int o) { return m.concepts().Confidence(p, o); });
  const dialog::TaskValues task =
      dialog::TopAction(dialog::Understand(m.parser(), grounder, m.kb(), "bring the aspirin to walter", {}));
  EXPECT_EQ(task.at(dialog::Role::kAction), "bring");
  EXPECT_EQ(task.at(dialog::Role::kPatient), "oidx_25");
  EXPECT_EQ(task.at(dialog::Role::kRecipient), "w");
}

// Patient answers of done tasks, as GroundedPairs of InducePairs: every one of
// the 8 task objects described by 6 workers ("the object"), and then the words.
std::vector<GroundedPair> DescribedObjects() {
  std::vector<GroundedPair> pairs;
  auto answer = [&pairs](const std::string& utterance, int oidx, const std::string& worker) {
    pairs.push_back({utterance, "NP", dialog::Role::kPatient, "oidx_" + std::to_string(oidx), worker, ""});
  };
  for (int oidx : {6, 11, 12, 13, 22, 25, 26, 28})
    for (int w = 0; w < 6; ++w) answer("the object", oidx, "o" + std::to_string(oidx) + "-" + std::to_string(w));
  for (int w = 0; w < 3; ++w) answer("the wipes", 12, "wipes" + std::to_string(w));
  for (int w = 0; w < 5; ++w) answer("some pills", 6, "pills" + std::to_string(w));
  for (int w = 0; w < 4; ++w) answer("the pill", 6, "pill" + std::to_string(w));
  for (int w = 0; w < 4; ++w) answer("the can on the table", 25, "table" + std::to_string(w));  // a landmark
  for (int w = 0; w < 4; ++w) answer("the botle", 22, "botle" + std::to_string(w));  // spells a concept
  for (int w = 0; w < 4; ++w) answer("the offic", 22, "offic" + std::to_string(w));    // spells a word: read so
  for (int w = 0; w < 3; ++w) answer("grab it", 11 + w, "grab" + std::to_string(w));  // one object each
  for (int w = 0; w < 2; ++w) answer("tylenol", 6, "tylenol" + std::to_string(w));  // 2 of many for the jar
  return pairs;
}

TEST(WordConcepts, UnknownWordsWorkersUsedForOneObjectBecomeItsConcepts) {
  const std::vector<WordConcept> words = DescribedNewWords(
      DescribedObjects(), InitialAgent().lexicon(), InitialAgent().concepts(),
      [](const std::string& w) { return w != "some"; });  // the retrainer leaves out closed-class words
  std::vector<std::string> got;
  for (const WordConcept& w : words) got.push_back(w.word + ":" + w.concept + "@" + std::to_string(w.object));
  EXPECT_EQ(got, (std::vector<std::string>{"botle:bottle@22", "pill:pills@6", "pills:pills@6", "wipes:wipes@12"}));
  ASSERT_EQ(words.size(), 4u);
  EXPECT_EQ(words[3].workers, 3);
  EXPECT_EQ(words[3].uses, 3);
}

// With one object described, every word falls on it: no evidence of what it means.
TEST(WordConcepts, AWordForTheOnlyObjectDescribedIsNotTaken) {
  std::vector<GroundedPair> pairs;
  for (int w = 0; w < 5; ++w)
    pairs.push_back({"the wipes", "NP", dialog::Role::kPatient, "oidx_12", "w" + std::to_string(w), ""});
  EXPECT_TRUE(DescribedNewWords(pairs, InitialAgent().lexicon(), InitialAgent().concepts(),
                                [](const std::string&) { return true; })
                  .empty());
}

// Workers' words become ontology constants: one the term notation reserves is
// left unknown, and the rest are learnt all the same.
TEST(WordConcepts, AWordTheTermNotationReservesStaysUnknown) {
  std::vector<GroundedPair> pairs = DescribedObjects();
  for (int w = 0; w < 4; ++w)
    pairs.push_back({"the lambda", "NP", dialog::Role::kPatient, "oidx_28", "lambda" + std::to_string(w), ""});
  perception::ConceptStore concepts = InitialAgent().concepts();
  std::vector<WordConcept> words =
      DescribedNewWords(pairs, InitialAgent().lexicon(), concepts, [](const std::string& w) { return w != "some"; });
  ASSERT_EQ(words.size(), 5u);
  std::lock_guard<std::mutex> lock(InitialAgent().parse_mutex());
  auto model = InitialAgent().CopyParserModel();
  ASSERT_TRUE(model.ok());
  auto learnt = WithWordConcepts(*model, &words, &concepts);
  ASSERT_TRUE(learnt.ok()) << learnt.status().message();
  EXPECT_EQ(words.size(), 4u);
  EXPECT_FALSE(concepts.Has("lambda"));
  EXPECT_FALSE(learnt->lexicon->HasWord("lambda"));
  EXPECT_TRUE(learnt->lexicon->HasWord("wipes"));
  EXPECT_TRUE(concepts.Has("pills"));
}

}  // namespace
}  // namespace gda::learning
