#include <gtest/gtest.h>

#include <cmath>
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

// Where a word's row is length 1 but for sense rows ("w|pos"), whose length is
// their prior.
std::shared_ptr<const WordVectors> Table(const std::vector<std::pair<std::string, std::vector<float>>>& rows) {
  std::vector<std::string> words;
  std::vector<std::vector<float>> values;
  for (const auto& [w, v] : rows) {
    words.push_back(w);
    values.push_back(v);
  }
  auto t = WordVectors::FromRows(words, values);
  EXPECT_TRUE(t.ok()) << t.status().message();
  return std::make_shared<WordVectors>(std::move(*t));
}

TEST(WordVectors, KeepsRowLengthsThroughBinaryFiles) {
  auto v = WordVectors::FromRows({"head", "head|verb"}, {{3, 4}, {0.06f, 0.08f}});
  ASSERT_TRUE(v.ok());
  EXPECT_FLOAT_EQ(v->Length(1), 0.1f);
  EXPECT_FLOAT_EQ(v->Cosine(0, 1), 1.0f);
  ASSERT_TRUE(v->SaveWord2VecBinary(Temp("len.bin")).ok());
  auto back = WordVectors::Load(Temp("len.bin"));
  ASSERT_TRUE(back.ok());
  EXPECT_FLOAT_EQ(back->Length(0), 5.0f);
  EXPECT_FLOAT_EQ(back->Length(1), 0.1f);
}

TEST(SimilarityIndex, SenseRowsLetAWordMeetNeighboursOfItsRarerPart) {
  // "head" is mostly a noun near "top"; as a verb it is near "go".
  std::vector<std::pair<std::string, std::vector<float>>> rows = {
      {"head", {1, 0.1f, 0}}, {"top", {1, 0, 0.2f}}, {"go", {0, 1, 0}}, {"head|verb", {0.05f, 0.2f, 0}}};
  SimilarityIndex with_senses(Table(rows), {"top", "go"});
  SimilarityIndex fresh(Table(rows), {"top", "go"});  // asked only once per k, below
  auto n = with_senses.Nearest("head", 2);
  ASSERT_EQ(n.size(), 2u);
  EXPECT_EQ(n[1].word, "go");
  EXPECT_EQ(n[1].sense, "verb");
  EXPECT_EQ(n[0].sense, "");
  // Borrowing takes the sense as it is: cos("head|verb", "go") = 0.970.
  EXPECT_NEAR(n[1].similarity, (1 + 0.9701f) / 2, 1e-3);
  // Lists for people discount it by its prior, 0.206, so a part of speech
  // seen once in ten thousand uses brings little.
  auto shown = with_senses.NearestInVocabulary("head", 3);
  ASSERT_EQ(shown.size(), 2u);
  EXPECT_EQ(shown[1].word, "go");
  const float go_rank_term = -SimilarityIndex::kFrequencyWeight * std::log(3.0f);  // "go" is the third word
  EXPECT_NEAR(shown[1].similarity,
              (1 + 0.9701f + SimilarityIndex::kPriorWeight * std::log(0.2062f) + go_rank_term) / 2, 1e-3);
  rows[3].second = {0.00005f, 0.0002f, 0};
  SimilarityIndex rare(Table(rows), {"top", "go"});
  EXPECT_LT(rare.NearestInVocabulary("head", 3)[1].similarity, shown[1].similarity - 0.15f);
  // Borrowing looks through each sense: the nearest as a whole is "top", and
  // "go" comes through "head|verb".
  auto lenders = with_senses.NearestPerSense("head", 1);
  ASSERT_EQ(lenders.size(), 2u);
  EXPECT_EQ(lenders[0].word, "top");
  EXPECT_EQ(lenders[1].word, "go");
  EXPECT_EQ(with_senses.Nearest("head", 1).size(), 1u);
  // Remembered per word and k: asked again, or with another k, it answers as a fresh index does.
  for (int k : {1, 2, 1}) {
    auto again = with_senses.NearestPerSense("head", k), first = fresh.NearestPerSense("head", k);
    ASSERT_EQ(again.size(), first.size());
    for (size_t i = 0; i < again.size(); ++i) {
      EXPECT_EQ(again[i].word, first[i].word);
      EXPECT_EQ(again[i].similarity, first[i].similarity);
      EXPECT_EQ(again[i].sense, first[i].sense);
    }
  }
  EXPECT_TRUE(with_senses.NearestPerSense("nowhere", 1).empty());
  // Sense rows are not words of their own.
  for (const Neighbour& x : with_senses.NearestInVocabulary("go", 5)) EXPECT_EQ(x.word.find('|'), std::string::npos);
  // Without sense rows it is plain cosine.
  rows.pop_back();
  SimilarityIndex plain(Table(rows), {"top", "go"});
  EXPECT_NEAR(plain.Nearest("head", 2)[1].similarity, (1 + 0.0995f) / 2, 1e-3);
}

TEST(SimilarityIndex, VocabularyListsFavourCommonWordsLexiconListsDoNot) {
  // Frequency order: "small" is common, "bantam" rare and a hair nearer "tiny".
  std::vector<std::pair<std::string, std::vector<float>>> rows = {{"small", {1, 0.12f}}, {"a", {0, 1}}, {"b", {0, 1}},
                                                                  {"c", {0, 1}},        {"d", {0, 1}}, {"e", {0, 1}},
                                                                  {"tiny", {1, 0.1f}},  {"bantam", {1, 0.1001f}}};
  SimilarityIndex index(Table(rows), {"small", "bantam"});
  EXPECT_EQ(index.NearestInVocabulary("tiny", 1)[0].word, "small");
  EXPECT_EQ(index.Nearest("tiny", 1)[0].word, "bantam");
}

bool Contains(const std::vector<Neighbour>& list, const std::string& word) {
  for (const Neighbour& n : list) {
    if (n.word == word) return true;
  }
  return false;
}

// The issue's examples of what `gda similar` should show, on the built-in
// WordNet vectors: lexicon words among the lexicon list when the expected word
// is one, else among the vocabulary list.
TEST_F(DefaultVectors, IssueExamplesAreAmongTheTenNearest) {
  auto model = ParserModel::LoadSeed(GDA_TEST_DATA_DIR);
  ASSERT_TRUE(model.ok());
  SimilarityIndex lexicon(vectors_, model->lexicon->BorrowableWords());
  EXPECT_TRUE(Contains(lexicon.Nearest("grab", 3), "take"));
  EXPECT_TRUE(Contains(lexicon.Nearest("fetch", 3), "bring"));
  EXPECT_TRUE(Contains(lexicon.Nearest("deliver", 10), "bring"));
  EXPECT_TRUE(Contains(lexicon.Nearest("walk", 3), "go"));
  EXPECT_TRUE(Contains(lexicon.Nearest("head", 10), "go"));
  EXPECT_TRUE(Contains(lexicon.Nearest("tall", 3), "long"));
  EXPECT_TRUE(Near("tiny", "small", 10));
  EXPECT_TRUE(Near("small", "tiny", 10));
  EXPECT_TRUE(Near("crimson", "red", 3));
  EXPECT_TRUE(Near("red", "crimson", 10));
  EXPECT_TRUE(Near("fetch", "bring", 10));
  EXPECT_TRUE(Near("grab", "take", 10));
  EXPECT_FALSE(Near("red", "walk", 100));
}

TEST_F(DefaultVectors, HeadMeetsGoAsAVerb) {
  auto model = ParserModel::LoadSeed(GDA_TEST_DATA_DIR);
  SimilarityIndex lexicon(vectors_, model->lexicon->BorrowableWords());
  bool met = false;
  for (const Neighbour& n : lexicon.Nearest("head", 10)) {
    if (n.word != "go") continue;
    met = true;
    EXPECT_EQ(n.sense, "verb");
  }
  EXPECT_TRUE(met);
  EXPECT_TRUE(vectors_->Find("head|verb").has_value());
  EXPECT_FALSE(vectors_->Find("go|noun").has_value());  // "go" is hardly ever a noun
}

TEST_F(DefaultVectors, UnknownWordsBorrowEntriesOfSimilarLexiconWords) {
  auto model = ParserModel::LoadSeed(GDA_TEST_DATA_DIR);
  SimilarityIndex sim(vectors_, model->lexicon->BorrowableWords());
  auto nearest = sim.Nearest("fetch", 3);
  ASSERT_FALSE(nearest.empty());
  EXPECT_TRUE(nearest[0].word == "take" || nearest[0].word == "bring") << nearest[0].word;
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

// The top parse of `utterance` by the seed parser borrowing with the default
// vectors: its form and its derivation.
std::pair<std::string, std::string> TopParse(const std::shared_ptr<const WordVectors>& vectors,
                                             const std::string& utterance) {
  auto model = ParserModel::LoadSeed(GDA_TEST_DATA_DIR);
  SimilarityIndex sim(vectors, model->lexicon->BorrowableWords());
  CkyParser parser(model->lexicon.get(), &model->weights, &sim);
  auto r = parser.Parse(utterance);
  if (!r.ok() || (*r)->empty()) return {"(no parse)", ""};
  return {(*r)->FormString((*r)->parses()[0]), (*r)->DerivationString((*r)->parses()[0])};
}

// "head" is nearest to nouns as a whole, but as a verb it lends "go".
TEST_F(DefaultVectors, UnknownVerbBorrowsThroughItsVerbSense) {
  auto [form, derivation] = TopParse(vectors_, "head to the kitchen");
  EXPECT_EQ(form, "walk(a_l(lambda x:l.(kitchen(x))))");
  EXPECT_NE(derivation.find("(borrowed head M/PP)"), std::string::npos) << derivation;
}

// "side" is about as near "top" (north) as "center" (middle): borrowing either
// would be a guess, so the word is skipped as it would be without vectors.
TEST_F(DefaultVectors, ContestedBorrowingLosesToSkipping) {
  auto [form, derivation] = TopParse(vectors_, "go to the middle pod on the west side");
  EXPECT_EQ(form, "walk(a_l(lambda x:l.(and(middle(x), and(pod(x), west(x))))))");
  EXPECT_EQ(derivation.find("(borrowed side"), std::string::npos) << derivation;
}

}  // namespace
}  // namespace gda::parser
