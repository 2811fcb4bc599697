#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <memory>

#include "agent/parser/cky_parser.h"
#include "agent/parser/parser_model.h"
#include "agent/parser/similarity_index.h"
#include "agent/parser/word_vectors.h"
#include "agent/parser/wordnet_vectors.h"

namespace gda::parser {
namespace {

std::string Temp(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("gda_wv_" + name)).string();
}

TEST(WordVectors, ReadsTextFormatsWithAndWithoutHeader) {
  std::ofstream(Temp("a.vec")) << "3 2\ncat 1 0\ndog 0.9 0.1\ncar 0 1\n";
  std::ofstream(Temp("glove.txt")) << "cat 1 0\ndog 0.9 0.1\ncar 0 1\n";
  for (const char* f : {"a.vec", "glove.txt"}) {
    auto v = WordVectors::Load(Temp(f));
    ASSERT_TRUE(v.ok()) << v.status().message();
    EXPECT_EQ(v->size(), 3u);
    EXPECT_EQ(v->dim(), 2);
    EXPECT_GT(v->Cosine(*v->Find("cat"), *v->Find("dog")), v->Cosine(*v->Find("cat"), *v->Find("car")));
  }
  std::ofstream(Temp("bad.vec")) << "cat 1 0\ndog 1\n";
  auto bad = WordVectors::Load(Temp("bad.vec"));
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("bad.vec:2: expected 2 numbers, got 1"), std::string::npos);
}

TEST(WordVectors, Word2VecBinaryRoundTrips) {
  auto v = WordVectors::FromRows({"take", "grab", "red"}, {{1, 2, 3}, {1, 2, 2.5}, {-3, 0, 1}});
  ASSERT_TRUE(v.ok());
  ASSERT_TRUE(v->SaveWord2VecBinary(Temp("v.bin")).ok());
  auto back = WordVectors::Load(Temp("v.bin"));
  ASSERT_TRUE(back.ok()) << back.status().message();
  EXPECT_EQ(back->size(), 3u);
  EXPECT_FLOAT_EQ(back->Cosine(0, 1), v->Cosine(0, 1));
  auto first2 = WordVectors::LoadWord2VecBinary(Temp("v.bin"), 2);
  EXPECT_EQ(first2->size(), 2u);
  std::ofstream(Temp("trunc.bin")) << "5 3\nabc ";
  EXPECT_FALSE(WordVectors::LoadWord2VecBinary(Temp("trunc.bin")).ok());
}

class DefaultVectors : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    auto v = LoadDefaultWordVectors(GDA_TEST_DATA_DIR);
    ASSERT_TRUE(v.ok()) << v.status().message();
    vectors_ = std::make_shared<WordVectors>(std::move(*v));
  }
  static bool Near(const std::string& a, const std::string& b, int k) {
    SimilarityIndex index(vectors_, {});
    for (const Neighbour& n : index.NearestInVocabulary(a, k)) {
      if (n.word == b) return true;
    }
    return false;
  }
  static std::shared_ptr<const WordVectors> vectors_;
};
std::shared_ptr<const WordVectors> DefaultVectors::vectors_;

TEST_F(DefaultVectors, PlaceSynonymsNearEachOther) {
  EXPECT_TRUE(Near("grab", "take", 60));
  EXPECT_TRUE(Near("take", "fetch", 10));
  EXPECT_TRUE(Near("fetch", "bring", 10));
  EXPECT_TRUE(Near("red", "crimson", 10));
  EXPECT_TRUE(Near("small", "tiny", 40));
  EXPECT_FALSE(Near("red", "walk", 100));
}

TEST_F(DefaultVectors, UnknownWordsBorrowEntriesOfSimilarLexiconWords) {
  auto model = ParserModel::LoadSeed(GDA_TEST_DATA_DIR);
  SimilarityIndex sim(vectors_, model->lexicon->Words());
  auto nearest = sim.Nearest("fetch", 3);
  ASSERT_FALSE(nearest.empty());
  EXPECT_EQ(nearest[0].word, "take");
  CkyParser parser(model->lexicon.get(), &model->weights, &sim);
  auto r = parser.Parse("fetch the can to mallory");
  ASSERT_TRUE(r.ok());
  ASSERT_FALSE((*r)->empty());
  EXPECT_EQ((*r)->FormString((*r)->parses()[0]), "bring(a_i(lambda x:i.(can(x))), m)");
  EXPECT_NE((*r)->DerivationString((*r)->parses()[0]).find("(borrowed fetch"), std::string::npos);
  // Without the index the verb is skipped and no command results.
  CkyParser plain(model->lexicon.get(), &model->weights);
  auto p = plain.Parse("fetch the can to mallory");
  EXPECT_TRUE((*p)->empty() || (*p)->CategoryString((*p)->parses()[0]) != "M");
}

}  // namespace
}  // namespace gda::parser
