#include "agent/parser/lexicon.h"

#include <gtest/gtest.h>

#include <algorithm>

#include <fstream>
#include <sstream>

#include "agent/parser/parser_model.h"
#include "agent/semantics/term_writer.h"
#include "agent/util/strings.h"

namespace gda::parser {
namespace {

const std::string kData = GDA_TEST_DATA_DIR "/parsing/";

Lexicon EmptyLexicon() {
  return Lexicon(std::move(*semantics::Ontology::Load(kData + "ont.lex")));
}

class SeedLexiconRoundTrip : public ::testing::TestWithParam<const char*> {};

TEST_P(SeedLexiconRoundTrip, EveryEntryLineIsWrittenBackExactly) {
  Lexicon lex = EmptyLexicon();
  std::ifstream in(kData + GetParam());
  std::string raw;
  int n = 0;
  while (std::getline(in, raw)) {
    std::string line(Trim(raw));
    if (line.empty() || line[0] == '#') continue;
    Result<LexicalEntry> e = lex.ParseLine(line);
    ASSERT_TRUE(e.ok()) << line << ": " << e.status().message();
    EXPECT_EQ(lex.EntryLine(*e), line);
    ++n;
  }
  EXPECT_GT(n, 100);
}

INSTANTIATE_TEST_SUITE_P(Seed, SeedLexiconRoundTrip, ::testing::Values("lex_bare_nouns.txt", "lex_nouns_adjs.txt"));

TEST(Lexicon, LoadsTheOriginalsQuirks) {
  Result<Lexicon> lex = Lexicon::LoadSeed(kData + "ont.lex", kData + "lex_bare_nouns.txt");
  ASSERT_TRUE(lex.ok()) << lex.status().message();
  bool bottom_m = false;
  for (size_t id : *lex->EntriesStartingWith("bottom")) {
    bottom_m |= lex->EntryLine(id) == "bottom :- M : south";  // the original's mistake
  }
  EXPECT_TRUE(bottom_m);
  EXPECT_TRUE(lex->HasWord("'s"));
  EXPECT_FALSE(lex->HasWord("mal"));
}

TEST(Lexicon, NamesLendNoEntriesToUnknownWords) {
  Result<Lexicon> lex = Lexicon::LoadSeed(kData + "ont.lex", kData + "lex_bare_nouns.txt");
  ASSERT_TRUE(lex.ok()) << lex.status().message();
  std::vector<std::string> words = lex->BorrowableWords();
  auto has = [&](const std::string& w) { return std::find(words.begin(), words.end(), w) != words.end(); };
  EXPECT_TRUE(lex->HasWord("david"));
  EXPECT_FALSE(has("david"));   // david :- NP : d
  EXPECT_TRUE(has("center"));   // center :- N : middle, a predicate
  EXPECT_TRUE(has("go"));
  EXPECT_TRUE(has("the"));
  EXPECT_LT(words.size(), lex->Words().size());
}

TEST(Lexicon, EntriesNotLentSurviveSaveAndLoad) {
  Lexicon lex = EmptyLexicon();
  ASSERT_TRUE(lex.LoadText("go :- M/PP : lambda x:l.(walk(x))\n", "seed", EntrySource::kSeed).ok());
  ASSERT_TRUE(lex.LoadText("get :- M/PP/NP : lambda x:i.(lambda y:p.(bring(x, y)))\n", "after", EntrySource::kNotLent).ok());
  ASSERT_TRUE(lex.LoadText("head :- M/PP : lambda x:l.(walk(x))\n", "round", EntrySource::kInduced).ok());
  const std::string text = lex.ToText();
  EXPECT_NE(text.find("\n# not lent\nget :- "), std::string::npos) << text;
  Lexicon again = EmptyLexicon();
  ASSERT_TRUE(again.LoadText(text, "lexicon.lex", EntrySource::kSeed).ok());
  ASSERT_EQ(again.entries().size(), 3u);
  EXPECT_EQ(again.entry(0).source, EntrySource::kSeed);
  EXPECT_EQ(again.entry(1).source, EntrySource::kNotLent);
  EXPECT_EQ(again.entry(2).source, EntrySource::kInduced);
  EXPECT_EQ(again.ToText(), text);
}

TEST(Lexicon, ErrorsNameFileAndLine) {
  Lexicon lex = EmptyLexicon();
  Status s = lex.LoadText("# c\nyes :- C : yes\nfoo :- N/ : foo\n", "x.lex", EntrySource::kSeed);
  EXPECT_NE(s.message().find("x.lex:3: category 'N/'"), std::string::npos) << s.message();
  s = lex.LoadText("can :- N : tin\n", "y.lex", EntrySource::kSeed);
  EXPECT_NE(s.message().find("y.lex:1: term 'tin': unknown constant"), std::string::npos) << s.message();
  s = lex.LoadText("can N : can\n", "z.lex", EntrySource::kSeed);
  EXPECT_NE(s.message().find("z.lex:1: expected 'surface :- Category : semantics'"), std::string::npos);
  s = lex.LoadText(" :- N : can\n", "w.lex", EntrySource::kSeed);
  EXPECT_FALSE(s.ok());
  s = lex.LoadText("x :- N : \n", "w.lex", EntrySource::kSeed);
  EXPECT_FALSE(s.ok());
}

TEST(Lexicon, MultiWordSurfacesAndInducedSectionRoundTrip) {
  Lexicon lex = EmptyLexicon();
  ASSERT_TRUE(lex.LoadText("next to :- PP/NP : lambda x:l.(x)\n", "a", EntrySource::kSeed).ok());
  ASSERT_TRUE(lex.LoadText("mal :- NP : m\n", "b", EntrySource::kInduced).ok());
  EXPECT_EQ(lex.entry(0).tokens, (std::vector<std::string>{"next", "to"}));
  std::string text = lex.ToText();
  EXPECT_EQ(text, "next to :- PP/NP : lambda x:l.(x)\n\n# induced\nmal :- NP : m\n");
  Lexicon again = EmptyLexicon();
  ASSERT_TRUE(again.LoadText(text, "c", EntrySource::kSeed).ok());
  EXPECT_EQ(again.CountSource(EntrySource::kInduced), 1u);
  EXPECT_EQ(again.ToText(), text);
  // Adding an identical entry is a no-op.
  EXPECT_EQ(lex.Add(*lex.ParseLine("mal :- NP : m")), 1u);
  EXPECT_EQ(lex.entries().size(), 2u);
}

// Add stores each entry's canonical form so that parses need not recompute it
// (issue 16): it must be the id a parse's overlay would build, and the form an
// unrelated pool computes.
TEST(Lexicon, EveryEntryCarriesTheCanonicalFormAParseWouldBuild) {
  Result<ParserModel> model = ParserModel::LoadSeed(GDA_TEST_DATA_DIR);
  ASSERT_TRUE(model.ok()) << model.status().message();
  Lexicon& lex = *model->lexicon;
  // A copied entry's stale id is replaced, as for entries learnt later.
  LexicalEntry learnt = *lex.ParseLine("zorble :- N : can");
  learnt.canonical = lex.entry(0).canonical;
  lex.Add(learnt);
  semantics::TermPool alone(&lex.ontology());
  semantics::TermPool overlay(&lex.pool());
  const semantics::TypeTable& types = lex.pool().types();
  int expanded = 0;
  for (const LexicalEntry& e : lex.entries()) {
    ASSERT_NE(e.canonical, semantics::kNoTerm) << lex.EntryLine(e);
    EXPECT_EQ(semantics::WriteTerm(lex.pool(), e.canonical),
              semantics::WriteTerm(alone, alone.Canonical(alone.Import(lex.pool(), e.term))))
        << lex.EntryLine(e);
    // lambda v.term(v) is new to the base, so the overlay canonicalises it afresh.
    semantics::TypeId t = lex.pool().type(e.term);
    if (!types.IsFunction(t)) continue;
    semantics::VarId v = overlay.FreshVar("v");
    semantics::TermId eta = overlay.Lambda(v, types.Arg(t), overlay.Apply(e.term, overlay.Var(v, types.Arg(t))));
    EXPECT_EQ(overlay.Canonical(eta), e.canonical) << lex.EntryLine(e);
    ++expanded;
  }
  EXPECT_GT(expanded, 50);
  EXPECT_EQ(lex.entries().back().tokens[0], "zorble");
}

}  // namespace
}  // namespace gda::parser
