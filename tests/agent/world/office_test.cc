#include "agent/world/office.h"

#include <gtest/gtest.h>

namespace gda::world {
namespace {

const std::string kOfficeDir = std::string(GDA_TEST_DATA_DIR) + "/office";

TEST(Office, LoadsTheRealBuilding) {
  auto office = Office::Load(kOfficeDir);
  ASSERT_TRUE(office.ok()) << office.status().message();
  EXPECT_EQ(office->rooms().size(), 26u);
  EXPECT_EQ(office->people().size(), 9u);
  auto counts = office->FactCounts();
  EXPECT_EQ(counts["adjacent"], 43);
  EXPECT_EQ(counts["possesses"], 9);
  EXPECT_EQ(counts["northof"] + counts["southof"], 256);
}

TEST(Office, KnowsWhoOwnsWhichOffice) {
  auto office = Office::Load(kOfficeDir);
  ASSERT_TRUE(office.ok());
  // possesses(b, 3510): Bob's office.
  ASSERT_NE(office->FindRoom("3510"), nullptr);
  EXPECT_EQ(office->FindRoom("3510")->owner, "b");
  EXPECT_EQ(office->FindRoom("3422")->owner, "w");
  EXPECT_EQ(office->FindRoom("3514")->owner, "");
  EXPECT_EQ(office->FindRoom("3514")->types, std::vector<std::string>{"lounge"});
  EXPECT_TRUE(office->FindRoom("3418")->properties.count("unoccupied"));
}

TEST(Office, ReadsPeopleWithQuotedNames) {
  auto office = Office::Load(kOfficeDir);
  ASSERT_TRUE(office.ok());
  const Person* bob = office->FindPerson("b");
  ASSERT_NE(bob, nullptr);
  EXPECT_EQ(bob->display_name, "Robert \"Bob\" Brown");
  EXPECT_EQ(bob->first_name, "robert");
  EXPECT_EQ(office->FindPerson("h")->first_name, "heidi");
  EXPECT_EQ(office->FindPerson("p")->first_name, "peggy");
}

TEST(Office, ParseFactReadsArguments) {
  auto f = ParseFact("adjacent(3414a, 3510)");
  ASSERT_TRUE(f.has_value());
  EXPECT_EQ(f->predicate, "adjacent");
  EXPECT_EQ(f->args, (std::vector<std::string>{"3414a", "3510"}));
  EXPECT_FALSE(ParseFact("adjacent(3414a 3510").has_value());
  EXPECT_FALSE(ParseFact("adjacent(3414a, )").has_value());
}

}  // namespace
}  // namespace gda::world
