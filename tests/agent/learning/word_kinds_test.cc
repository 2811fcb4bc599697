#include "agent/learning/word_kinds.h"

#include <gtest/gtest.h>

#include "tests/agent/learning/learning_fixtures.h"

namespace gda::learning {
namespace {

FinishedDialog Said(const std::string& worker, std::vector<std::pair<std::string, bool>> kinds) {
  FinishedDialog d;
  d.worker = worker;
  d.word_kinds = std::move(kinds);
  return d;
}

// Two workers' no makes a word no property of things; one worker's, or as
// many yes as no, does not; a word the agent knows is never listed.
TEST(WordKinds, WordsTwoWorkersSaidDescribeNoObject) {
  Conversations c;
  c.dialogs = {Said("w1", {{"map", false}, {"glossy", false}, {"need", false}, {"can", false}}),
               Said("w2", {{"map", false}, {"need", false}, {"can", false}}),
               Said("w2", {{"map", false}}),  // the same worker again counts once
               Said("w3", {{"need", true}}), Said("w4", {{"need", true}}), Said("w5", {{"tiny", true}})};
  const dialog::AgentModel& agent = InitialAgent();
  std::lock_guard<std::mutex> lock(agent.parse_mutex());
  EXPECT_EQ(NotPropertyWords(c, agent.lexicon(), agent.concepts()), std::vector<std::string>{"map"});
}

// What the service stores: the button, or a typed answer; anything else is no answer.
TEST(WordKinds, AButtonOrATypedYesOrNoIsAnAnswer) {
  auto turn = [](const nlohmann::json& input) {
    return nlohmann::json{{"question", {{"kind", "new_word_is_perceptual"}, {"word", "map"}}}, {"input", input}};
  };
  FinishedDialog d;
  AddTurn(turn({{"kind", "no"}}), &d);
  AddTurn(turn({{"kind", "text"}, {"text", "Nope."}}), &d);
  AddTurn(turn({{"kind", "yes"}}), &d);
  AddTurn(turn({{"kind", "text"}, {"text", "it is a material"}}), &d);
  AddTurn(turn({{"kind", "object"}, {"oidx", 3}}), &d);
  // A damaged record (the word not a string) is no answer, not an exception.
  AddTurn({{"question", {{"kind", "new_word_is_perceptual"}, {"word", 5}}}, {"input", {{"kind", "no"}}}}, &d);
  EXPECT_EQ(d.word_kinds, (std::vector<std::pair<std::string, bool>>{{"map", false}, {"map", false}, {"map", true}}));
  EXPECT_TRUE(d.commands.empty());
  EXPECT_TRUE(d.role_answers.empty());
}

}  // namespace
}  // namespace gda::learning
