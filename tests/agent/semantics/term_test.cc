#include <gtest/gtest.h>

#include <memory>

#include "agent/semantics/ontology.h"
#include "agent/semantics/term_pool.h"
#include "agent/semantics/term_reader.h"
#include "agent/semantics/term_writer.h"

namespace gda::semantics {
namespace {

class TermTest : public ::testing::Test {
 protected:
  void SetUp() override {
    Result<Ontology> ont = Ontology::Load(std::string(GDA_TEST_DATA_DIR) + "/parsing/ont.lex");
    ASSERT_TRUE(ont.ok()) << ont.status().message();
    ont_ = std::make_unique<Ontology>(std::move(*ont));
    pool_ = std::make_unique<TermPool>(ont_.get());
  }
  TermId Read(const std::string& text) {
    Result<TermId> t = ReadTerm(pool_.get(), text);
    EXPECT_TRUE(t.ok()) << text << ": " << t.status().message();
    return t.ok() ? *t : kNoTerm;
  }
  std::string Write(TermId t) { return WriteTerm(*pool_, t); }
  std::string ReadError(const std::string& text) {
    Result<TermId> t = ReadTerm(pool_.get(), text);
    return t.ok() ? "" : t.status().message();
  }
  std::unique_ptr<Ontology> ont_;
  std::unique_ptr<TermPool> pool_;
};

TEST_F(TermTest, RoundTripsNotation) {
  for (const char* text : {
           "lambda y:p.(lambda x:i.(bring(x, y)))",
           "lambda P:<l,t>.(a_l(lambda x:l.(P(x))))",
           "lambda P:<i,t>.(lambda Q:<i,t>.(and(P, Q)))",
           "and(north, and(east, west))",
           "lambda x:l.(x)",
           "3414a",
           "move(a_i(lambda x:i.(spice(x))), a_l(lambda y:l.(kitchen(y))), 3414a)",
       }) {
    TermId t = Read(text);
    EXPECT_EQ(Write(t), text);
    EXPECT_EQ(Read(Write(t)), t);  // hash-consing: same text, same node
  }
}

TEST_F(TermTest, TypeChecksWithClearErrors) {
  EXPECT_EQ(pool_->types().ToString(pool_->type(Read("lambda x:i.(lambda y:p.(bring(x, y)))"))),
            "<i,<p,a>>");
  EXPECT_NE(ReadError("bring(3414a, m)").find("argument 1 of 'bring' should have type i, but '3414a' has type l"),
            std::string::npos);
  EXPECT_NE(ReadError("walk(3414a, 3402)").find("takes 1 argument(s), got 2"), std::string::npos);
  EXPECT_NE(ReadError("and(office, pod(3402))").find("conjuncts of 'and' differ in type"), std::string::npos);
  EXPECT_NE(ReadError("and(m, p)").find("'and' conjoins truth values or predicates"), std::string::npos);
  EXPECT_NE(ReadError("bring(x, m)").find("unknown constant or variable 'x' at column 7"), std::string::npos);
  EXPECT_NE(ReadError("lambda x:i.(can(x)").find("expected ')'"), std::string::npos);
  EXPECT_NE(ReadError("lambda x:<i,t.(x)").find("type '<i,t"), std::string::npos);
  EXPECT_NE(ReadError("walk(3402) extra").find("unexpected text"), std::string::npos);
  EXPECT_FALSE(ReadError("").empty());
  EXPECT_FALSE(ReadError(std::string(5000, '(')).empty());
  EXPECT_FALSE(ReadError("a_i(" + std::string(3000, 'a') + ")").empty());
  std::string deep;
  for (int i = 0; i < 400; ++i) deep += "lambda x:i.(";
  EXPECT_NE(ReadError(deep + "x").find("nested too deeply"), std::string::npos);
}

TEST_F(TermTest, BetaReducesDeterminerOverNoun) {
  TermId the = Read("lambda P:<i,t>.(a_i(lambda x:i.(P(x))))");
  TermId r = pool_->Apply(the, Read("can"));
  EXPECT_EQ(Write(r), "a_i(lambda x:i.(can(x)))");
  // A conjunction of predicates distributes over its argument.
  TermId r2 = pool_->Apply(the, Read("and(yellow, can)"));
  EXPECT_EQ(Write(r2), "a_i(lambda x:i.(and(yellow(x), can(x))))");
  TermId with = Read("lambda P:<i,t>.(lambda Q:<i,t>.(and(P, Q)))");
  TermId beans = pool_->Apply(pool_->Apply(with, Read("bean")), Read("container"));
  EXPECT_EQ(Write(pool_->Apply(the, beans)), "a_i(lambda x:i.(and(bean(x), container(x))))");
  // Curried application of a multi-argument constant.
  TermId bring = Read("lambda y:p.(lambda x:i.(bring(x, y)))");
  EXPECT_EQ(Write(pool_->Apply(pool_->Apply(bring, Read("m")), r)), "bring(a_i(lambda x:i.(can(x))), m)");
  // Type mismatch is no term.
  EXPECT_EQ(pool_->Apply(the, Read("office")), kNoTerm);
  EXPECT_EQ(pool_->Apply(Read("m"), Read("m")), kNoTerm);
}

TEST_F(TermTest, SubstitutionAvoidsCapture) {
  // (lambda y. lambda x. bring(x, y)) applied to a term with a free x must not
  // let the inner binder capture it.
  VarId x = pool_->InternVar("x");
  TermId free_x = pool_->Var(x, pool_->types().Atomic("p"));
  TermId f = Read("lambda y:p.(lambda x:i.(bring(x, y)))");
  TermId r = pool_->Apply(f, free_x);
  ASSERT_NE(r, kNoTerm);
  EXPECT_TRUE(pool_->HasFree(r, x));
  TermId arg = Read("oidx_3");
  EXPECT_EQ(Write(pool_->Apply(r, arg)), "bring(oidx_3, x)");
  // Shadowed variables are left alone.
  TermId g = Read("lambda x:i.(lambda x:i.(can(x)))");
  EXPECT_EQ(Write(pool_->Apply(g, arg)), "lambda x:i.(can(x))");
}

TEST_F(TermTest, EqualityUpToAlphaAndCommutativeOrder) {
  EXPECT_TRUE(pool_->Equivalent(Read("a_i(lambda x:i.(can(x)))"), Read("a_i(lambda z:i.(can(z)))")));
  EXPECT_TRUE(pool_->Equivalent(Read("a_i(lambda x:i.(and(empty(x), and(can(x), peach(x)))))"),
                                Read("a_i(lambda y:i.(and(and(peach(y), empty(y)), can(y))))")));
  EXPECT_TRUE(pool_->Equivalent(Read("a_l(lambda x:l.(adjacent(x, 3402)))"),
                                Read("a_l(lambda x:l.(adjacent(3402, x)))")));
  // northof is not commutative.
  EXPECT_FALSE(pool_->Equivalent(Read("a_l(lambda x:l.(northof(x, 3402)))"),
                                 Read("a_l(lambda x:l.(northof(3402, x)))")));
  EXPECT_FALSE(pool_->Equivalent(Read("bring(a_i(lambda x:i.(can(x))), m)"),
                                 Read("bring(a_i(lambda x:i.(can(x))), b)")));
  // Eta: a bare predicate equals its expansion; and(P, Q) equals its pointwise form.
  EXPECT_TRUE(pool_->Equivalent(Read("a_i(can)"), Read("a_i(lambda x:i.(can(x)))")));
  EXPECT_TRUE(pool_->Equivalent(Read("and(north, east)"), Read("lambda x:l.(and(east(x), north(x)))")));
  // Variables bound at different depths are distinguished.
  EXPECT_FALSE(pool_->Equivalent(Read("lambda x:l.(lambda y:l.(adjacent(x, y)))"),
                                 Read("lambda x:l.(lambda y:l.(northof(y, x)))")));
  EXPECT_FALSE(pool_->Equivalent(Read("lambda x:l.(lambda y:l.(northof(x, y)))"),
                                 Read("lambda x:l.(lambda y:l.(northof(y, x)))")));
  // Duplicate conjuncts collapse.
  EXPECT_TRUE(pool_->Equivalent(Read("a_i(lambda x:i.(and(can(x), can(x))))"), Read("a_i(lambda x:i.(can(x)))")));
}

TEST_F(TermTest, OverlayReusesBaseAndFreesItsOwnNodes) {
  TermId can = Read("can");
  size_t base_size = pool_->size();
  {
    TermPool overlay(pool_.get());
    EXPECT_EQ(*ReadTerm(&overlay, "can"), can);  // found in the base
    Result<TermId> t = ReadTerm(&overlay, "a_i(lambda q:i.(can(q)))");
    ASSERT_TRUE(t.ok());
    EXPECT_GE(*t, static_cast<TermId>(base_size));
    EXPECT_EQ(WriteTerm(overlay, *t), "a_i(lambda q:i.(can(q)))");
    TermId back = pool_->Import(overlay, *t);
    EXPECT_EQ(WriteTerm(*pool_, back), "a_i(lambda q:i.(can(q)))");
  }
  EXPECT_GT(pool_->size(), base_size);
}

// Lexicons canonicalise their entries in the base pool once (issue 16); a
// parse's overlay must then see the very ids it would have built itself.
TEST_F(TermTest, OverlayBuildsTheBasesCanonicalForms) {
  const std::pair<const char*, const char*> cases[] = {
      {"lambda y:p.(lambda x:i.(bring(x, y)))", "lambda qq:p.(lambda rr:i.(bring(rr, qq)))"},
      {"lambda P:<l,t>.(a_l(lambda x:l.(P(x))))", "lambda RR:<l,t>.(a_l(RR))"},
      {"lambda P:<i,t>.(lambda Q:<i,t>.(and(P, Q)))", "lambda SS:<i,t>.(lambda TT:<i,t>.(and(TT, SS)))"},
      {"a_l(lambda x:l.(adjacent(x, 3402)))", "a_l(lambda qq:l.(adjacent(3402, qq)))"},
      {"and(north, east)", "lambda qq:l.(and(east(qq), north(qq)))"},
      {"can", "lambda qq:i.(can(qq))"},
  };
  std::vector<TermId> terms, forms;
  for (const auto& c : cases) {
    terms.push_back(Read(c.first));
    forms.push_back(pool_->Canonical(terms.back()));
  }
  const size_t base_size = pool_->size();
  TermPool overlay(pool_.get());
  for (size_t i = 0; i < terms.size(); ++i) {
    EXPECT_EQ(overlay.Canonical(terms[i]), forms[i]) << cases[i].first;  // the base's memo
    // An alpha/eta variant the base has never seen is canonicalised afresh in
    // the overlay, and lands on the base's nodes and canonical variables.
    Result<TermId> variant = ReadTerm(&overlay, cases[i].second);
    ASSERT_TRUE(variant.ok()) << variant.status().message();
    EXPECT_GE(*variant, static_cast<TermId>(base_size)) << cases[i].second;
    EXPECT_EQ(overlay.Canonical(*variant), forms[i]) << cases[i].second;
  }
}

TEST_F(TermTest, PrettifyNamesBindersDistinctly) {
  TermId t = Read("a_l(lambda x:l.(and(pod(x), adjacent(x, a_l(lambda x:l.(office(x)))))))");
  EXPECT_EQ(Write(pool_->Prettify(t)), "a_l(lambda x:l.(and(pod(x), adjacent(x, a_l(lambda y:l.(office(y)))))))");
  EXPECT_TRUE(pool_->Equivalent(t, pool_->Prettify(t)));
}

}  // namespace
}  // namespace gda::semantics
