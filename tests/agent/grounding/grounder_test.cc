#include "agent/grounding/grounder.h"

#include <map>

#include "tests/agent/grounding/grounding_fixture.h"

namespace gda::grounding {
namespace {

class GrounderTest : public ::testing::Test {
 protected:
  GrounderTest() : w_(RealWorld::Get()), pool_(&w_.ontology), grounder_(&w_.kb, &w_.ontology, {}) {}

  std::vector<Grounding> Ground(const std::string& form) {
    auto term = semantics::ReadTerm(&pool_, form);
    EXPECT_TRUE(term.ok()) << form << ": " << term.status().message();
    if (!term.ok()) return {};
    auto g = grounder_.Ground(&pool_, *term);
    EXPECT_TRUE(g.ok()) << form << ": " << g.status().message();
    return g.ok() ? *g : std::vector<Grounding>{};
  }
  std::string Top(const std::string& form) {
    auto g = Ground(form);
    return g.empty() ? "" : g[0].denotation.ToString(w_.ontology);
  }
  std::map<std::string, double> All(const std::string& form) {
    std::map<std::string, double> out;
    for (const Grounding& g : Ground(form)) out[g.denotation.ToString(w_.ontology)] = g.confidence;
    return out;
  }

  RealWorld& w_;
  semantics::TermPool pool_;
  Grounder grounder_;
};

TEST_F(GrounderTest, WaltersOffice) {
  // "go to walter 's office"
  auto g = Ground("walk(a_l(lambda x:l.(and(office(x), possesses(w, x)))))");
  ASSERT_EQ(g.size(), 1u);
  EXPECT_EQ(g[0].denotation.ToString(w_.ontology), "walk(3422)");
  EXPECT_DOUBLE_EQ(g[0].confidence, 1.0);
}

TEST_F(GrounderTest, TheLabByTheKitchen) {
  // 3414 is the only lab adjacent to the kitchen 3520.
  EXPECT_EQ(All("a_l(lambda x:l.(and(lab(x), adjacent(x, a_l(lambda y:l.(kitchen(y)))))))"),
            (std::map<std::string, double>{{"3414", 1.0}}));
}

TEST_F(GrounderTest, AmbiguitySpreadsOverEveryFittingRoom) {
  auto offices = All("walk(a_l(lambda x:l.(office(x))))");
  EXPECT_EQ(offices.size(), 11u);
  for (const auto& [d, c] : offices) EXPECT_NEAR(c, 1.0 / 11, 1e-12) << d;
  auto lounges = All("a_l(lambda x:l.(lounge(x)))");
  EXPECT_EQ(lounges, (std::map<std::string, double>{{"3406", 0.5}, {"3514", 0.5}}));
}

TEST_F(GrounderTest, AHalfOfTheMapPrefersTheRoomFarthestThatWay) {
  // "the lab on the right": east holds of 3414, 3414b and 3436; the long lab
  // down the right edge is the one a listener picks, the others stay possible.
  auto right = All("walk(a_l(lambda x:l.(and(lab(x), east(x)))))");
  EXPECT_EQ(Top("walk(a_l(lambda x:l.(and(lab(x), east(x)))))"), "walk(3436)");
  EXPECT_NEAR(right["walk(3436)"], 0.6, 1e-12);
  EXPECT_NEAR(right["walk(3414)"], 0.2, 1e-12);
  // "the top right lab": farthest both ways.
  EXPECT_NEAR(All("a_l(lambda x:l.(and(north(x), and(east(x), lab(x)))))")["3436"], 0.9, 1e-12);
  // "the pod at the top": the two top pods are as far north as each other, so it stays a tie.
  EXPECT_EQ(All("a_l(lambda x:l.(and(pod(x), north(x))))"),
            (std::map<std::string, double>{{"3408", 0.5}, {"3424", 0.5}}));
  // A yes/no about a room is a fact, not a choice: unchanged.
  EXPECT_EQ(All("east(3414)"), (std::map<std::string, double>{{"true", 1.0}}));
}

TEST_F(GrounderTest, ConfidencesAreNormalised) {
  double total = 0;
  for (const Grounding& g : Ground("move(a_i(lambda x:i.(can(x))), a_l(lambda y:l.(pod(y))), a_l(lambda z:l.(lounge(z))))"))
    total += g.confidence;
  EXPECT_NEAR(total, 1.0, 1e-9);
}

TEST_F(GrounderTest, NothingFitsGivesNoGrounding) {
  // No kitchen is owned by anybody.
  EXPECT_TRUE(Ground("walk(a_l(lambda x:l.(and(kitchen(x), possesses(b, x)))))").empty());
}

TEST_F(GrounderTest, PeopleAndRelocation) {
  EXPECT_EQ(Top("bring(oidx_6, m)"), "bring(oidx_6, m)");
  auto moves = Ground("move(oidx_11, a_l(lambda x:l.(kitchen(x))), a_l(lambda y:l.(and(office(y), possesses(b, y)))))");
  ASSERT_EQ(moves.size(), 1u);
  EXPECT_EQ(moves[0].denotation.ToString(w_.ontology), "move(oidx_11, 3520, 3510)");
}

TEST_F(GrounderTest, PerceptualPredicatesAskTheConceptModels) {
  // Untrained: every candidate item is equally likely.
  auto untrained = All("a_i(lambda x:i.(and(yellow(x), can(x))))");
  EXPECT_EQ(untrained.size(), 8u);
  for (const auto& [d, c] : untrained) EXPECT_NEAR(c, 1.0 / 8, 1e-12);
  // A concept source that believes object 11 is a yellow can.
  grounder_.set_concepts([](const std::string& pred, int oidx) {
    if (oidx == 11) return 0.9;
    return pred == "can" ? 0.5 : 0.1;
  });
  auto trained = Ground("bring(a_i(lambda x:i.(and(yellow(x), can(x)))), p)");
  ASSERT_FALSE(trained.empty());
  EXPECT_EQ(trained[0].denotation.ToString(w_.ontology), "bring(oidx_11, p)");
  // 0.81 against seven objects at 0.05 each.
  EXPECT_NEAR(trained[0].confidence, 0.81 / (0.81 + 7 * 0.05), 1e-9);
}

TEST_F(GrounderTest, TruthValuedForms) {
  auto g = All("office(3422)");
  EXPECT_EQ(g, (std::map<std::string, double>{{"true", 1.0}}));
  EXPECT_EQ(Top("yes"), "yes");
}

TEST_F(GrounderTest, ItemsRangeOverTheConfiguredObjects) {
  Grounder nearby(&w_.kb, &w_.ontology, GroundingOptions{{10, 3, 27}, 1e-9});
  auto term = semantics::ReadTerm(&pool_, "a_i(lambda x:i.(can(x)))");
  ASSERT_TRUE(term.ok());
  auto g = nearby.Ground(&pool_, *term);
  ASSERT_TRUE(g.ok());
  std::vector<std::string> names;
  for (const Grounding& gr : *g) names.push_back(gr.denotation.ToString(w_.ontology));
  EXPECT_EQ(names, (std::vector<std::string>{"oidx_10", "oidx_3", "oidx_27"}));
}

TEST_F(GrounderTest, FreeVariablesAreRefused) {
  auto x = pool_.Var(pool_.InternVar("x"), pool_.types().Atomic("l"));
  auto office = pool_.Const(w_.C("office"));
  auto term = pool_.ApplyHead(office, {x});
  auto g = grounder_.Ground(&pool_, term);
  EXPECT_FALSE(g.ok());
}

}  // namespace
}  // namespace gda::grounding
