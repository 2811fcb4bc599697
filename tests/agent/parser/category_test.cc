#include "agent/parser/category.h"

#include <gtest/gtest.h>

namespace gda::parser {
namespace {

TEST(Category, SlashesAssociateLeft) {
  CategoryTable cats;
  Result<CategoryId> c = cats.Parse("N/NP\\N");
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(cats.slash(*c), Slash::kBackward);
  EXPECT_EQ(cats.ToString(cats.result(*c)), "N/NP");
  EXPECT_EQ(cats.ToString(cats.arg(*c)), "N");
  EXPECT_EQ(cats.ToString(*c), "N/NP\\N");
  EXPECT_EQ(*cats.Parse("(N/NP)\\N"), *c);
}

TEST(Category, ParenthesisedArgumentsRoundTrip) {
  CategoryTable cats;
  // (N\\N)/(N\\N) is written without the redundant left parentheses.
  EXPECT_EQ(cats.ToString(*cats.Parse("(N\\N)/(N\\N)")), "N\\N/(N\\N)");
  for (const char* text : {"M/PP/NP", "N\\N/(N\\N)", "M/(M/NP)", "NP", "M/M/PP/NP"}) {
    Result<CategoryId> c = cats.Parse(text);
    ASSERT_TRUE(c.ok()) << text;
    EXPECT_EQ(cats.ToString(*c), text);
  }
  EXPECT_EQ(cats.StableHash(*cats.Parse("M/PP")), StableStringHash("M/PP"));
}

TEST(Category, RejectsMalformed) {
  CategoryTable cats;
  for (const char* bad : {"", "/", "N/", "(N", "N)", "N//N", "N N", "N/é"}) {
    EXPECT_FALSE(cats.Parse(bad).ok()) << bad;
  }
  EXPECT_FALSE(cats.Parse(std::string(100, '(') + "N" + std::string(100, ')')).ok());
}

}  // namespace
}  // namespace gda::parser
