#include "agent/dialog/dialog_io.h"

#include <gtest/gtest.h>

namespace gda::dialog {
namespace {

TEST(DialogIo, InputRoundTripsThroughJson) {
  for (const DialogInput& in : {DialogInput{InputKind::kText, "go to bob 's office", -1, ""},
                                DialogInput{InputKind::kObject, "", 17, ""}, DialogInput{InputKind::kChoice, "", -1, "3510"},
                                DialogInput{InputKind::kNoneOfThem, "", -1, ""}}) {
    auto back = InputFromJson(ToJson(in));
    ASSERT_TRUE(back.ok()) << back.status().message();
    EXPECT_EQ(back->kind, in.kind);
    EXPECT_EQ(back->text, in.text);
    EXPECT_EQ(back->oidx, in.oidx);
    EXPECT_EQ(back->choice, in.choice);
  }
}

TEST(DialogIo, MalformedInputSaysWhatIsWrong) {
  EXPECT_EQ(InputFromJson(nlohmann::json::array()).status().message(), "input must be a JSON object");
  EXPECT_EQ(InputFromJson({{"kind", "dance"}}).status().message(),
            "unknown input kind 'dance' (expected text, yes, no, object, none or choice)");
  EXPECT_EQ(InputFromJson({{"kind", "object"}, {"oidx", "three"}}).status().message(),
            "an object input needs an integer 'oidx'");
  // Beyond an int it is refused, not wrapped onto another object (2^32 + 6 read as 6).
  EXPECT_EQ(InputFromJson(nlohmann::json::parse(R"({"kind": "object", "oidx": 4294967302})")).status().message(),
            "'oidx' 4294967302 is no object index");
  EXPECT_FALSE(InputFromJson(nlohmann::json::parse(R"({"kind": "object", "oidx": 18446744073709551615})")).ok());
  EXPECT_FALSE(InputFromJson(nlohmann::json::parse(R"({"kind": "object", "oidx": -4294967290})")).ok());
  EXPECT_EQ(InputFromJson(nlohmann::json::parse(R"({"kind": "object", "oidx": 6})"))->oidx, 6);
  EXPECT_EQ(IntIfFits(nlohmann::json::parse("-2147483648")), -2147483648ll);
  EXPECT_EQ(IntIfFits(nlohmann::json::parse("2147483647")), 2147483647);
  EXPECT_EQ(IntIfFits(nlohmann::json::parse("2147483648")), std::nullopt);
  EXPECT_EQ(IntIfFits(nlohmann::json::parse("3.0")), std::nullopt);
  EXPECT_EQ(IntIfFits(nlohmann::json::parse("\"3\"")), std::nullopt);
  EXPECT_EQ(InputFromJson({{"kind", "text"}}).status().message(), "a text input needs a string 'text'");
}

TEST(DialogIo, OutputRoundTripsWithSpansAndAction) {
  DialogOutput out;
  out.text = "You want me to go to 3510?";
  out.spans.push_back({"goal", 21, 25, "3510"});
  out.expects = Expects::kYesNo;
  out.action = world::Task{"walk", {{"goal", "3510"}}};
  out.done = true;
  nlohmann::json j = ToJson(out);
  EXPECT_EQ(j["expects"], "yes_no");
  EXPECT_EQ(j["action"]["goal"], "3510");
  auto back = OutputFromJson(j);
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->spans[0].referent, "3510");
  EXPECT_EQ(back->action->ToString(), "action:walk;goal:3510");
  EXPECT_TRUE(back->done);
}

TEST(DialogIo, SpanOutsideTheTextIsRejected) {
  nlohmann::json j = {{"text", "hi"}, {"expects", "text"}, {"spans", {{{"role", "goal"}, {"begin", 0}, {"end", 9}, {"referent", "3510"}}}}};
  EXPECT_FALSE(OutputFromJson(j).ok());
}

}  // namespace
}  // namespace gda::dialog
