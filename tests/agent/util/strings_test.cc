#include "agent/util/strings.h"

#include <gtest/gtest.h>

#include "agent/util/status.h"

namespace gda {

TEST(Strings, SplitKeepsEmptyFields) {
  EXPECT_EQ(Split("a,,b", ','), (std::vector<std::string>{"a", "", "b"}));
}

TEST(Strings, ParseIntRejectsTrailingJunk) {
  EXPECT_EQ(ParseInt("42"), 42);
  EXPECT_FALSE(ParseInt("42x").has_value());
  EXPECT_FALSE(ParseInt("").has_value());
}

TEST(Strings, ParseDoubleRejectsNonFinite) {
  EXPECT_DOUBLE_EQ(*ParseDouble("-1.5e3"), -1500.0);
  EXPECT_FALSE(ParseDouble("nan").has_value());
  EXPECT_FALSE(ParseDouble("1.0 ").has_value());
}

TEST(Status, AtLineNamesFileAndLine) {
  Status s = Status::AtLine("ont.lex", 7, "unknown type 'q'");
  EXPECT_FALSE(s.ok());
  EXPECT_EQ(s.message(), "ont.lex:7: unknown type 'q'");
}

TEST(Result, HoldsValueOrStatus) {
  Result<int> good(3);
  Result<int> bad(Status::NotFound("x"));
  EXPECT_TRUE(good.ok());
  EXPECT_EQ(*good, 3);
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(), "x");
}

}  // namespace gda
