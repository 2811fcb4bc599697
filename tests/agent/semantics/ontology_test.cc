#include "agent/semantics/ontology.h"

#include <gtest/gtest.h>

namespace gda::semantics {
namespace {

TEST(TypeTable, ParsesAndPrintsFunctionTypes) {
  TypeTable types;
  Result<TypeId> t = types.Parse("<i,<p,a>>");
  ASSERT_TRUE(t.ok()) << t.status().message();
  EXPECT_EQ(types.ToString(*t), "<i,<p,a>>");
  EXPECT_EQ(types.Arity(*t), 2);
  EXPECT_TRUE(types.IsFunction(*t));
  EXPECT_EQ(types.ToString(types.Arg(*t)), "i");
  EXPECT_EQ(*types.Parse("<i,<p,a>>"), *t);  // interned
  EXPECT_TRUE(types.EndsInTruth(*types.Parse("<l,<l,t>>")));
  EXPECT_FALSE(types.EndsInTruth(*types.Parse("<l,a>")));
}

TEST(TypeTable, RejectsMalformedTypes) {
  TypeTable types;
  for (const char* bad : {"", "<i,t", "<i t>", "<,t>", "i>", "<<<<", "<i,t>>"}) {
    Result<TypeId> t = types.Parse(bad);
    EXPECT_FALSE(t.ok()) << bad;
  }
  std::string deep(500, '<');
  EXPECT_FALSE(types.Parse(deep).ok());
}

TEST(Ontology, LoadsSeedOntology) {
  Result<Ontology> ont = Ontology::Load(std::string(GDA_TEST_DATA_DIR) + "/parsing/ont.lex");
  ASSERT_TRUE(ont.ok()) << ont.status().message();
  auto adjacent = ont->Find("adjacent");
  ASSERT_TRUE(adjacent.has_value());
  EXPECT_TRUE(ont->constant(*adjacent).commutative);
  EXPECT_FALSE(ont->constant(*ont->Find("northof")).commutative);
  EXPECT_EQ(ont->types().ToString(ont->constant(*ont->Find("move")).type), "<i,<l,<l,a>>>");
  ASSERT_TRUE(ont->Find("3414a").has_value());
  EXPECT_EQ(ont->types().ToString(ont->constant(*ont->Find("3414a")).type), "l");
  auto a_i = ont->ChoiceFor(ont->types().Atomic("i"));
  ASSERT_TRUE(a_i.has_value());
  EXPECT_EQ(ont->constant(*a_i).name, "a_i");
  EXPECT_EQ(ont->constant(*ont->ChoiceFor(ont->types().Atomic("l"))).name, "a_l");
  EXPECT_FALSE(ont->ChoiceFor(ont->types().Atomic("p")).has_value());
  // 9 people, 26 rooms, 3 actions, 2 choices, 6 relations, 22 KB (location, the room types and
  // properties, corner, the four farthest-of-its-kind, largest, smallest, tallest), 32 objects, 20 perceptual, 2 yes/no.
  EXPECT_EQ(ont->size(), 2u + 9 + 26 + 3 + 2 + 6 + 22 + 32 + 20);
}

TEST(Ontology, ErrorsNameFileAndLine) {
  Result<Ontology> bad = Ontology::Parse("p:p\n\nfoo\n", "x.lex");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.status().message(), "x.lex:3: expected 'name:type', got 'foo'");
  Result<Ontology> bad_type = Ontology::Parse("# c\nwalk:<l,a\n", "y.lex");
  ASSERT_FALSE(bad_type.ok());
  EXPECT_NE(bad_type.status().message().find("y.lex:2: type '<l,a'"), std::string::npos);
  Result<Ontology> conflict = Ontology::Parse("p:p\np:l\n", "z.lex");
  ASSERT_FALSE(conflict.ok());
  EXPECT_NE(conflict.status().message().find("z.lex:2: constant 'p' redeclared"), std::string::npos);
  EXPECT_FALSE(Ontology::Parse("*office:<l,t>\n", "w.lex").ok());  // commutative needs two args
  EXPECT_FALSE(Ontology::Parse("lambda:t\n", "w.lex").ok());
  EXPECT_FALSE(Ontology::Parse("b\xc3\xa9:t\n", "w.lex").ok());
}

TEST(Ontology, WritesBackItsNotation) {
  Result<Ontology> ont = Ontology::Parse("*adjacent:<l,<l,t>>\n3414a:l\n", "o");
  ASSERT_TRUE(ont.ok());
  EXPECT_EQ(ont->ToString(), "*adjacent:<l,<l,t>>\n3414a:l\n");
}

}  // namespace
}  // namespace gda::semantics
