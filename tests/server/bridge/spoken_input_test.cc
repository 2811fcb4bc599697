#include "server/bridge/spoken_input.h"

#include <gtest/gtest.h>

#include "tests/server/bridge/bridge_test_util.h"

namespace gda::bridge {
namespace {

using Json = nlohmann::json;

struct Asked {
  AgentTurn turn;
  Directory dir = TestDirectory();
  std::vector<int> table;
  std::optional<int> pointed;
  Understood Hear(const std::string& text, double confidence = 1.0) {
    ListenContext c{turn, dir, table, pointed};
    return Interpret({text, confidence}, c);
  }
};

Asked Question(const std::string& expects) {
  Asked a;
  a.turn.expects = expects;
  a.turn.text = "?";
  return a;
}

TEST(SpokenInput, EmptyOrUnsureIsReasked) {
  Asked a = Question("text");
  EXPECT_FALSE(a.Hear("").input);
  EXPECT_FALSE(a.Hear("   ").input);
  EXPECT_FALSE(a.Hear("go to the kitchen", 0.2).input);
  EXPECT_EQ(a.Hear("go to the kitchen", 0.2).reask, "Sorry, I did not catch that.");
  EXPECT_EQ(*a.Hear(" go to the kitchen ").input, (Json{{"kind", "text"}, {"text", "go to the kitchen"}}));
}

TEST(SpokenInput, TranscriptWithConfidence) {
  Heard h = ParseTranscript(R"({"text": "yes", "confidence": 0.31})");
  EXPECT_EQ(h.text, "yes");
  EXPECT_DOUBLE_EQ(h.confidence, 0.31);
  EXPECT_EQ(ParseTranscript("{not json").text, "{not json");
  EXPECT_DOUBLE_EQ(ParseTranscript("no").confidence, 1.0);
}

TEST(SpokenInput, YesNo) {
  Asked a = Question("yes_no");
  EXPECT_EQ(*a.Hear("Yes, that's right.").input, (Json{{"kind", "yes"}}));
  EXPECT_EQ(*a.Hear("no").input, (Json{{"kind", "no"}}));
  EXPECT_EQ(*a.Hear("that is not right").input, (Json{{"kind", "no"}}));
  EXPECT_FALSE(a.Hear("banana").input);
  EXPECT_EQ(a.Hear("banana").reask, "Please answer yes or no.");
}

TEST(SpokenInput, ObjectsByPointingOrdinalOrNone) {
  Asked a = Question("object");
  a.turn.objects = {4, 7, 9};
  a.table = {4, 7, 9};
  EXPECT_EQ(*a.Hear("the second one").input, (Json{{"kind", "object"}, {"oidx", 7}}));
  EXPECT_EQ(*a.Hear("the last one").input, (Json{{"kind", "object"}, {"oidx", 9}}));
  EXPECT_EQ(*a.Hear("none of them").input, (Json{{"kind", "none"}}));
  EXPECT_FALSE(a.Hear("this one").input) << "no pointing seen";
  a.pointed = 4;
  EXPECT_EQ(*a.Hear("this one").input, (Json{{"kind", "object"}, {"oidx", 4}}));
  a.pointed = 30;
  EXPECT_FALSE(a.Hear("this one").input) << "not among the objects asked about";
  EXPECT_FALSE(a.Hear("the fifth one").input);
}

TEST(SpokenInput, ChoicesByNameNumberOrdinal) {
  Asked a = Question("choice");
  a.turn.options = {"3510", "3414a", "d"};
  EXPECT_EQ(*a.Hear("the second one").input, (Json{{"kind", "choice"}, {"choice", "3414a"}}));
  EXPECT_EQ(*a.Hear("Dave").input, (Json{{"kind", "choice"}, {"choice", "d"}}));
  EXPECT_EQ(*a.Hear("room thirty-five ten").input, (Json{{"kind", "choice"}, {"choice", "3510"}}));
  EXPECT_EQ(*a.Hear("3414a please").input, (Json{{"kind", "choice"}, {"choice", "3414a"}}));
  EXPECT_EQ(*a.Hear("bob's office").input, (Json{{"kind", "choice"}, {"choice", "3510"}}));
  EXPECT_EQ(*a.Hear("none of them").input, (Json{{"kind", "none"}}));
  EXPECT_FALSE(a.Hear("the kitchen").input);
}

TEST(SpokenInput, TooLongTextIsReasked) {
  Asked a = Question("text");
  EXPECT_FALSE(a.Hear(std::string(600, 'a')).input);
}

}  // namespace
}  // namespace gda::bridge
