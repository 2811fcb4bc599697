#include "server/bridge/speech_text.h"

#include <gtest/gtest.h>

#include "tests/server/bridge/bridge_test_util.h"

namespace gda::bridge {
namespace {

AgentTurn Turn(const std::string& text, std::vector<RoleSpan> spans, const std::string& expects) {
  AgentTurn t;
  t.text = text;
  t.spans = std::move(spans);
  t.expects = expects;
  return t;
}

TEST(SpeechText, RoomNumbersAsWords) {
  EXPECT_EQ(RoomInWords("3510"), "thirty-five ten");
  EXPECT_EQ(RoomInWords("3506"), "thirty-five oh six");
  EXPECT_EQ(RoomInWords("3414a"), "thirty-four fourteen A");
  EXPECT_EQ(RoomInWords("3500"), "thirty-five hundred");
  EXPECT_EQ(RoomInWords("lab"), "lab");
  EXPECT_EQ(NumberInWords(42), "forty-two");
  EXPECT_EQ(OrdinalWord(2), "second");
  EXPECT_EQ(OrdinalWord(12), "number 12");
}

TEST(SpeechText, SpansBecomeNamesAndRooms) {
  const Directory dir = TestDirectory();
  // "You want me to go to here?" as the page shows it, with the goal span on "here".
  AgentTurn t = Turn("You want me to go to here (not manipulate any objects)?", {{"goal", 21, 25, "3510"}}, "yes_no");
  EXPECT_EQ(SpeakableText(t, dir, {}),
            "You want me to go to Bob's office, room thirty-five ten, not manipulate any objects?");
  AgentTurn deliver = Turn("You want me to deliver this to this person?",
                           {{"patient", 23, 27, "oidx_6"}, {"recipient", 31, 42, "h"}}, "yes_no");
  EXPECT_EQ(SpeakableText(deliver, dir, {3, 6}), "You want me to deliver the second object on the table to Heidi?");
  EXPECT_EQ(SpeakableText(deliver, dir, {}), "You want me to deliver object six to Heidi?");
}

TEST(SpeechText, NoMarkupOrQuotes) {
  AgentTurn t = Turn("Would you use the word 'rattling' when describing <b>this</b> object?",
                     {}, "yes_no");
  EXPECT_EQ(SpeakableText(t, TestDirectory(), {}), "Would you use the word rattling when describing this object?");
  AgentTurn s = Turn("Does 'can' mean the same thing as 'container'?", {}, "yes_no");
  EXPECT_EQ(SpeakableText(s, TestDirectory(), {}), "Does can mean the same thing as container?");
}

TEST(SpeechText, ObjectQuestionTableAndPointing) {
  const std::string text = "Would you use the word 'red' when describing this object?";
  const size_t at = text.find("this");
  AgentTurn t = Turn(text, {{"patient", at, at + 4, "oidx_12"}}, "yes_no");
  EXPECT_EQ(SpeakableText(t, TestDirectory(), {5, 9, 12}),
            "Would you use the word red when describing the third object on the table?");
  EXPECT_EQ(SpeakableText(t, TestDirectory(), {}), "Would you use the word red when describing object twelve?");
}

TEST(SpeechText, ListsSayNoneOfThemAloud) {
  AgentTurn choice = Turn("Which of these do you mean? Where should I go?", {}, "choice");
  choice.options = {"3510", "d"};
  EXPECT_EQ(SpeakableText(choice, TestDirectory(), {}),
            "Which of these do you mean? Where should I go? The choices are: first, Bob's office, room thirty-five "
            "ten; second, Dave. Say which one, or say none of them.");
  AgentTurn show = Turn("Among these nearby objects, could you show me one you would use the word 'heavy' when "
                        "describing, or say none of them?", {}, "object");
  show.objects = {1, 2, 3};
  const std::string spoken = SpeakableText(show, TestDirectory(), {});
  EXPECT_NE(spoken.find("There are three objects on the table."), std::string::npos) << spoken;
  EXPECT_EQ(spoken.find("none of them, or say none of them"), std::string::npos) << spoken;
  EXPECT_EQ(spoken.find('\''), std::string::npos) << spoken;
}

}  // namespace
}  // namespace gda::bridge
