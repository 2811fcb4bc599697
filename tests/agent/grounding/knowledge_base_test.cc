#include "agent/grounding/knowledge_base.h"

#include "tests/agent/grounding/grounding_fixture.h"

namespace gda::grounding {
namespace {

TEST(KnowledgeBase, HoldsTheMapFacts) {
  const RealWorld& w = RealWorld::Get();
  EXPECT_TRUE(w.kb.Holds(w.C("possesses"), w.C("b"), w.C("3510")));
  EXPECT_FALSE(w.kb.Holds(w.C("possesses"), w.C("b"), w.C("3512")));
  EXPECT_TRUE(w.kb.Holds(w.C("office"), w.C("3422")));
  EXPECT_TRUE(w.kb.Holds(w.C("kitchen"), w.C("3520")));
  EXPECT_FALSE(w.kb.Holds(w.C("kitchen"), w.C("3514")));  // closed world
}

TEST(KnowledgeBase, ExpandsCommutativePredicates) {
  const RealWorld& w = RealWorld::Get();
  // static_facts.txt lists adjacent(3414, 3520) one way only; adjacent is '*' in the ontology.
  EXPECT_TRUE(w.kb.Holds(w.C("adjacent"), w.C("3414"), w.C("3520")));
  EXPECT_TRUE(w.kb.Holds(w.C("adjacent"), w.C("3520"), w.C("3414")));
  // northof is not commutative.
  int forward = 0, backward = 0;
  for (const world::Fact* f : w.office.FactsOf("northof")) {
    forward += w.kb.Holds(w.C("northof"), w.C(f->args[0]), w.C(f->args[1]));
    backward += w.kb.Holds(w.C("northof"), w.C(f->args[1]), w.C(f->args[0]));
  }
  EXPECT_EQ(forward, 128);
  EXPECT_EQ(backward, 0);
}

TEST(KnowledgeBase, MapPredicatesAreThoseOverRoomsAndPeople) {
  const RealWorld& w = RealWorld::Get();
  EXPECT_TRUE(w.kb.IsMapPredicate(w.C("office")));
  EXPECT_TRUE(w.kb.IsMapPredicate(w.C("possesses")));
  EXPECT_TRUE(w.kb.IsMapPredicate(w.C("unoccupied")));
  EXPECT_FALSE(w.kb.IsMapPredicate(w.C("yellow")));
  EXPECT_FALSE(w.kb.IsMapPredicate(w.C("walk")));
  EXPECT_FALSE(w.kb.IsMapPredicate(w.C("a_l")));
}

TEST(KnowledgeBase, AFactTheOntologyLacksNamesTheLine) {
  RealWorld& w = RealWorld::Get();
  auto ont = semantics::Ontology::Parse("p:p\n3402:l\noffice:<l,t>\n", "tiny.lex");
  ASSERT_TRUE(ont.ok());
  auto kb = KnowledgeBase::Build(w.office, *ont);
  ASSERT_FALSE(kb.ok());
  EXPECT_NE(kb.status().message().find("static_facts.txt:"), std::string::npos) << kb.status().message();
}

}  // namespace
}  // namespace gda::grounding
