#include "agent/parser/cky_parser.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <chrono>
#include <fstream>

#include "agent/parser/parser_model.h"
#include "agent/parser/similarity_index.h"
#include "agent/parser/wordnet_vectors.h"
#include "agent/semantics/term_reader.h"
#include "agent/semantics/term_writer.h"

namespace gda::parser {
namespace {

const std::string kData = GDA_TEST_DATA_DIR "/parsing/";

class CkyTest : public ::testing::Test {
 protected:
  void Load(const std::string& lexicon_file, const std::string& extra = "") {
    Result<Lexicon> lex = Lexicon::LoadSeed(kData + "ont.lex", kData + lexicon_file);
    ASSERT_TRUE(lex.ok()) << lex.status().message();
    lex_ = std::make_unique<Lexicon>(std::move(*lex));
    ASSERT_TRUE(lex_->LoadText(extra, "extra", EntrySource::kSeed).ok());
    parser_ = std::make_unique<CkyParser>(lex_.get(), &weights_);
  }
  std::unique_ptr<ParseResult> Parse(const std::string& text, ParseOptions opt = {}) {
    Result<std::unique_ptr<ParseResult>> r = parser_->Parse(text, opt);
    EXPECT_TRUE(r.ok()) << r.status().message();
    return r.ok() ? std::move(*r) : nullptr;
  }
  // The rank of (category, form) among the analyses, or -1.
  int Rank(ParseResult& res, const std::string& cat, const std::string& form) {
    Result<semantics::TermId> t = semantics::ReadTerm(&res.pool(), form);
    EXPECT_TRUE(t.ok()) << t.status().message();
    semantics::TermId c = res.pool().Canonical(*t);
    for (size_t i = 0; i < res.ranked().size(); ++i) {
      if (res.ranked()[i].canonical == c && res.CategoryString(res.ranked()[i]) == cat) return static_cast<int>(i);
    }
    return -1;
  }
  // The rule at the root of the derivation behind analysis (cat, form).
  std::string Derivation(ParseResult& res, const std::string& cat, const std::string& form) {
    int r = Rank(res, cat, form);
    return r < 0 ? "" : res.DerivationString(res.ranked()[static_cast<size_t>(r)]);
  }
  Weights weights_ = Weights::WithPriors();
  std::unique_ptr<Lexicon> lex_;
  std::unique_ptr<CkyParser> parser_;
};

TEST_F(CkyTest, ForwardApplication) {
  Load("lex_bare_nouns.txt");
  auto res = Parse("go to the pod");
  EXPECT_EQ(Rank(*res, "M", "walk(a_l(lambda x:l.(pod(x))))"), 0);
  EXPECT_EQ(res->DerivationString(res->parses()[0]),
            "(> (lex go M/PP) (> (lex to PP/NP) (> (lex the NP/N) (lex pod N))))");
}

TEST_F(CkyTest, BackwardApplication) {
  Load("lex_bare_nouns.txt");
  auto res = Parse("walter needs the spices");
  EXPECT_EQ(Rank(*res, "M", "bring(a_i(lambda x:i.(spice(x))), w)"), 0);
  EXPECT_EQ(Derivation(*res, "M", "bring(a_i(lambda x:i.(spice(x))), w)").substr(0, 3), "(> ");
  EXPECT_NE(res->DerivationString(res->parses()[0]).find("(< (lex walter NP) (lex needs M/NP\\NP))"),
            std::string::npos);
}

TEST_F(CkyTest, ForwardComposition) {
  Load("lex_nouns_adjs.txt");
  // "the blue" is NP/N only by composing NP/N with N/N.
  auto res = Parse("the blue");
  EXPECT_EQ(Derivation(*res, "NP/N", "lambda P:<i,t>.(a_i(lambda x:i.(and(blue(x), P(x)))))"),
            "(>B (lex the NP/N) (lex blue N/N))");
}

TEST_F(CkyTest, BackwardComposition) {
  Load("lex_bare_nouns.txt",
       "bluish :- N\\N : lambda P:<i,t>.(and(blue, P))\ncanlike :- N\\N : lambda P:<i,t>.(and(can, P))\n");
  auto res = Parse("bluish canlike");
  EXPECT_EQ(Derivation(*res, "N\\N", "lambda P:<i,t>.(lambda x:i.(and(can(x), blue(x), P(x))))"),
            "(<B (lex bluish N\\N) (lex canlike N\\N))");
}

TEST_F(CkyTest, MergeConjoinsPredicates) {
  Load("lex_bare_nouns.txt");
  auto res = Parse("yellow can");
  EXPECT_EQ(Derivation(*res, "N", "and(yellow, can)"), "(merge (lex yellow N) (lex can N))");
  // Merged descriptions under a determiner: order of conjuncts does not matter.
  auto res2 = Parse("bring the long blue cylinder to sybil");
  EXPECT_EQ(Rank(*res2, "M", "bring(a_i(lambda x:i.(and(cylinder(x), and(blue(x), long(x))))), s)"), 0);
}

TEST_F(CkyTest, TypeRaisesBareNouns) {
  Load("lex_bare_nouns.txt");
  auto res = Parse("bring coffee to mallory");
  EXPECT_EQ(Rank(*res, "M", "bring(a_i(lambda x:i.(coffee(x))), m)"), 0);
  EXPECT_NE(res->DerivationString(res->parses()[0]).find("(raise (lex coffee N))"), std::string::npos);
}

TEST_F(CkyTest, SkipsWordsAtACost) {
  Load("lex_bare_nouns.txt");
  auto res = Parse("please go to the pod now");
  ASSERT_FALSE(res->empty());
  EXPECT_EQ(res->FormString(res->parses()[0]), "walk(a_l(lambda x:l.(pod(x))))");
  EXPECT_NE(res->DerivationString(res->parses()[0]).find("skip"), std::string::npos);
  auto clean = Parse("go to the pod");
  EXPECT_LT(res->parses()[0].score, clean->parses()[0].score);
}

TEST_F(CkyTest, RoomNamesAreEntities) {
  Load("lex_bare_nouns.txt");
  auto res = Parse("go to 3414a");
  EXPECT_EQ(Rank(*res, "M", "walk(3414a)"), 0);
}

TEST_F(CkyTest, KBestAreDistinctAndSorted) {
  Load("lex_bare_nouns.txt");
  ParseOptions opt;
  opt.k = 5;
  auto res = Parse("give the spice to walter ward", opt);
  ASSERT_LE(res->parses().size(), 5u);
  ASSERT_GE(res->parses().size(), 2u);
  for (size_t i = 1; i < res->parses().size(); ++i) {
    EXPECT_GE(res->parses()[i - 1].score, res->parses()[i].score);
    for (size_t j = 0; j < i; ++j) {
      EXPECT_FALSE(res->parses()[i].canonical == res->parses()[j].canonical &&
                   res->parses()[i].category == res->parses()[j].category);
    }
  }
  // Scores are the weights' dot product with the derivation's features.
  for (const parser::Parse& p : res->parses()) EXPECT_NEAR(weights_.Dot(res->Features(p)), p.score, 1e-4);
}

TEST_F(CkyTest, BadInputIsAnErrorOrEmpty) {
  Load("lex_bare_nouns.txt");
  auto empty = Parse("");
  EXPECT_TRUE(empty->empty());
  EXPECT_TRUE(Parse(" \x01\x02\t ?! ")->empty());
  Result<std::unique_ptr<ParseResult>> huge = parser_->Parse(std::string(10000, 'x'));
  ASSERT_TRUE(huge.ok());  // one long unknown token: an analysis-free result
  std::string many;
  for (int i = 0; i < 2000; ++i) many += "go ";
  Result<std::unique_ptr<ParseResult>> r = parser_->Parse(many);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.status().message().find("at most 40 are parsed"), std::string::npos);
  EXPECT_NO_FATAL_FAILURE(Parse("g\xC3\xA9 t\xE2\x80\x99o th\xFF pod \x7F"));
}

TEST_F(CkyTest, WorkBoundReturnsPromptlyWithBestSoFar) {
  Load("lex_bare_nouns.txt");
  std::string text;
  for (int i = 0; i < 13; ++i) text += "the yellow can the office ";
  ParseOptions opt;
  opt.max_tokens = 80;
  opt.max_work = 5000;
  auto start = std::chrono::steady_clock::now();
  auto res = Parse(text, opt);
  double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
  EXPECT_TRUE(res->truncated());
  EXPECT_LE(res->work(), 5001);
  EXPECT_FALSE(res->empty());  // skips still reach the whole span
  EXPECT_LT(ms, 2000);
}

TEST_F(CkyTest, ConstantFilterKeepsOnlyGoldConstants) {
  Load("lex_bare_nouns.txt");
  std::vector<semantics::ConstId> allowed;
  for (const char* c : {"walk", "a_l", "pod"}) allowed.push_back(*lex_->ontology().Find(c));
  std::sort(allowed.begin(), allowed.end());
  ParseOptions opt;
  opt.allowed_constants = &allowed;
  auto res = Parse("go to the pod", opt);
  for (const parser::Parse& p : res->ranked()) {
    std::vector<semantics::ConstId> used;
    res->pool().CollectConstants(p.canonical, &used);
    for (auto c : used) EXPECT_TRUE(std::binary_search(allowed.begin(), allowed.end(), c));
  }
}

// Leaves take their lexicon entry's stored canonical form (issue 16). Every
// item of real commands' charts, borrowed entries included, must still carry
// the canonical form of its meaning as an unrelated pool computes it.
TEST(CkyChart, ItemsCarryTheCanonicalFormsOfTheirMeanings) {
  Result<ParserModel> model = ParserModel::LoadSeed(GDA_TEST_DATA_DIR);
  ASSERT_TRUE(model.ok()) << model.status().message();
  Result<WordVectors> vectors = LoadDefaultWordVectors(GDA_TEST_DATA_DIR);
  ASSERT_TRUE(vectors.ok()) << vectors.status().message();
  SimilarityIndex sim(std::make_shared<WordVectors>(std::move(*vectors)), model->lexicon->BorrowableWords());
  CkyParser parser(model->lexicon.get(), &model->weights, &sim);
  std::ifstream in(GDA_TEST_FIXTURES_DIR "/parser/golden_commands.jsonl");
  std::string line;
  int leaves = 0, items = 0;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    const std::string command = nlohmann::json::parse(line)["command"];
    Result<std::unique_ptr<ParseResult>> r = parser.Parse(command);
    ASSERT_TRUE(r.ok()) << r.status().message();
    ParseResult& res = **r;
    semantics::TermPool alone(&model->lexicon->ontology());
    const int n = static_cast<int>(res.tokens().size());
    for (int b = 0; b < n; ++b) {
      for (int e = b + 1; e <= n; ++e) {
        res.chart().ForEachItem(b, e, [&](int32_t id) {
          const ChartItem& it = res.chart().item(id);
          if (it.entry >= 0 && (it.rule == Rule::kLexical || it.rule == Rule::kBorrowed)) {
            EXPECT_EQ(it.canonical, model->lexicon->entry(static_cast<size_t>(it.entry)).canonical) << command;
            ++leaves;
          }
          EXPECT_EQ(semantics::WriteTerm(res.pool(), it.canonical),
                    semantics::WriteTerm(alone, alone.Canonical(alone.Import(res.pool(), it.term))))
              << command;
          ++items;
        });
      }
    }
  }
  EXPECT_GT(leaves, 50);
  EXPECT_GT(items, 1000);
}

// An unknown word borrows its neighbours' entries, but not those marked
// kNotLent (data/parsing/lex_after_seed.txt): "find", near "get" in the word
// vectors, read "find dr sybil smalt" as a delivery once get had one.
TEST(CkyParser, EntriesMarkedNotLentAreNotBorrowed) {
  Result<WordVectors> vectors = LoadDefaultWordVectors(GDA_TEST_DATA_DIR);
  ASSERT_TRUE(vectors.ok()) << vectors.status().message();
  auto shared = std::make_shared<WordVectors>(std::move(*vectors));
  for (EntrySource source : {EntrySource::kSeed, EntrySource::kNotLent}) {
    Result<ParserModel> model = ParserModel::LoadSeed(GDA_TEST_DATA_DIR);
    ASSERT_TRUE(model.ok()) << model.status().message();
    ASSERT_TRUE(model->lexicon
                    ->LoadText("get :- M/PP/NP : lambda x:i.(lambda y:p.(bring(x, y)))\n", "after seed", source)
                    .ok());
    const size_t get = model->lexicon->entries().size() - 1;
    SimilarityIndex sim(shared, model->lexicon->BorrowableWords());
    CkyParser parser(model->lexicon.get(), &model->weights, &sim);
    Result<std::unique_ptr<ParseResult>> r = parser.Parse("find the can for walter");
    ASSERT_TRUE(r.ok()) << r.status().message();
    bool lent = false;
    (*r)->chart().ForEachItem(0, 1, [&](int32_t id) {
      const ChartItem& it = (*r)->chart().item(id);
      lent = lent || (it.rule == Rule::kBorrowed && it.entry == static_cast<int32_t>(get));
    });
    EXPECT_EQ(lent, source == EntrySource::kSeed);
  }
}

}  // namespace
}  // namespace gda::parser
