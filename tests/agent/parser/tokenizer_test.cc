#include "agent/parser/tokenizer.h"

#include <gtest/gtest.h>

namespace gda::parser {
namespace {

using V = std::vector<std::string>;

TEST(Tokenizer, LowercasesSplitsPossessiveAndStripsPunctuation) {
  EXPECT_EQ(Tokenize("Bring Bob's mug, please!"), (V{"bring", "bob", "'s", "mug", "please"}));
  EXPECT_EQ(Tokenize("go to peggy 's office."), (V{"go", "to", "peggy", "'s", "office"}));
  EXPECT_EQ(Tokenize("walter\xE2\x80\x99s office"), (V{"walter", "'s", "office"}));
  EXPECT_EQ(Tokenize("don't stop"), (V{"dont", "stop"}));
}

TEST(Tokenizer, KeepsRoomNamesAndNumbers) {
  EXPECT_EQ(Tokenize("Go to room 3414a, then 3502."), (V{"go", "to", "room", "3414a", "then", "3502"}));
  EXPECT_EQ(Tokenize("dr.sybil smalt"), (V{"dr", "sybil", "smalt"}));
  EXPECT_EQ(Tokenize("blood-red can"), (V{"blood", "red", "can"}));
}

TEST(Tokenizer, BadInputGivesTokensOrNothing) {
  EXPECT_TRUE(Tokenize("").empty());
  EXPECT_TRUE(Tokenize("  \t\n\r\x01\x02 ?!").empty());
  EXPECT_EQ(Tokenize("caf\xC3\xA9 now"), (V{"caf\xC3\xA9", "now"}));
  EXPECT_EQ(Tokenize("\x80\x80go"), (V{"go"}));
  EXPECT_EQ(Tokenize(std::string(10000, 'a')).size(), 1u);
  EXPECT_EQ(Tokenize("'s"), (V{"'s"}));
}

}  // namespace
}  // namespace gda::parser
