#include "agent/world/world_lexicon.h"

#include <gtest/gtest.h>

namespace gda::world {
namespace {

const Office& RealOffice() {
  static Office* office = [] {
    auto o = Office::Load(std::string(GDA_TEST_DATA_DIR) + "/office");
    EXPECT_TRUE(o.ok()) << o.status().message();
    return new Office(std::move(*o));
  }();
  return *office;
}

TEST(WorldLexicon, EveryNameOfAPerson) {
  const Person* bob = RealOffice().FindPerson("b");
  ASSERT_NE(bob, nullptr);
  EXPECT_EQ(PersonNames(*bob),
            (std::vector<std::string>{"robert", "bob", "brown", "robert brown", "bob brown", "b"}));
  const Person* heidi = RealOffice().FindPerson("h");
  ASSERT_NE(heidi, nullptr);
  EXPECT_EQ(PersonNames(*heidi), (std::vector<std::string>{"heidi", "hughes", "heidi hughes", "dr hughes", "h"}));
  const Person* peggy = RealOffice().FindPerson("p");  // "Peggy Parker, Intern": the role is no name
  ASSERT_NE(peggy, nullptr);
  EXPECT_EQ(PersonNames(*peggy), (std::vector<std::string>{"peggy", "parker", "peggy parker", "p"}));
}

TEST(WorldLexicon, NamesAndPossessivesOfOwners) {
  const std::string text = WorldLexiconText(RealOffice());
  EXPECT_NE(text.find("dave :- NP : d\n"), std::string::npos);
  EXPECT_NE(text.find("mal :- NP : m\n"), std::string::npos);
  EXPECT_NE(text.find("daves :- NP/N : lambda P:<l,t>.(a_l(lambda y:l.(and(P(y), possesses(d, y)))))\n"),
            std::string::npos);
  EXPECT_NE(text.find("dave daniel :- NP/N : "), std::string::npos);
  // A picture's letter before "office" is its owner's (v2 workers: "Go to D office.",
  // "You need to go to W office"), but "bs" is no word.
  EXPECT_NE(text.find("\nb :- NP/N : lambda P:<l,t>.(a_l(lambda y:l.(and(P(y), possesses(b, y)))))\n"),
            std::string::npos);
  EXPECT_EQ(text.find("\nbs :- "), std::string::npos);
}

}  // namespace
}  // namespace gda::world
