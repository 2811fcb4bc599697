// WordRelations on Debian's WordNet files (wordnet-base): which near words the
// new-word questions may offer as synonyms, and that a remembered answer is the
// answer the files give.
#include "agent/dialog/word_relations.h"

#include <gtest/gtest.h>

#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace gda::dialog {
namespace {

const WordRelations& Relations() {
  const WordRelations* r = WordRelations::Default();
  if (!r) ADD_FAILURE() << "no WordNet at " << WordRelations::kDefaultDir << " (scripts/install-deps.sh installs it)";
  return *r;
}

TEST(WordRelations, SiblingsAndAntonymsContrastSynonymsDoNot) {
  const WordRelations& r = Relations();
  EXPECT_TRUE(r.Contrasting("red", "yellow"));   // chromatic colours
  EXPECT_TRUE(r.Contrasting("heavy", "light"));  // antonyms
  EXPECT_TRUE(r.Contrasting("can", "box"));      // containers
  EXPECT_FALSE(r.Contrasting("tin", "can"));     // one synset
  EXPECT_FALSE(r.Contrasting("can", "can"));
  EXPECT_FALSE(r.Contrasting("xqzzy", "red"));   // a word WordNet lacks contrasts with nothing
}

TEST(WordRelations, AVerbOrAdverbAloneDescribesNoThing) {
  const WordRelations& r = Relations();
  EXPECT_FALSE(r.MayDescribeAThing("directly"));  // an adverb only
  EXPECT_FALSE(r.MayDescribeAThing("identify"));  // a verb only
  EXPECT_TRUE(r.MayDescribeAThing("jar"));        // a noun (and a verb)
  EXPECT_TRUE(r.MayDescribeAThing("squishy"));    // an adjective
  EXPECT_TRUE(r.MayDescribeAThing("pringles"));   // not in WordNet: it may name a thing
}

// Asked again, and from several threads at once, each pair gets the answer it
// got from the files the first time.
TEST(WordRelations, ARememberedAnswerIsTheFilesAnswerFromAnyThread) {
  const std::vector<std::pair<std::string, std::string>> pairs = {
      {"red", "yellow"}, {"heavy", "light"}, {"tin", "can"}, {"bottle", "jar"}, {"soft", "hard"}, {"cup", "mug"}};
  auto fresh = WordRelations::Open(WordRelations::kDefaultDir);
  ASSERT_TRUE(fresh.ok()) << fresh.status().message();
  std::vector<bool> first;
  for (const auto& [a, b] : pairs) first.push_back((*fresh)->Contrasting(a, b));
  std::vector<std::thread> threads;
  std::vector<int> wrong(4, 0);
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([&, t] {
      for (int round = 0; round < 20; ++round)
        for (size_t i = 0; i < pairs.size(); ++i)
          if ((*fresh)->Contrasting(pairs[i].first, pairs[i].second) != first[i]) ++wrong[t];
    });
  for (auto& t : threads) t.join();
  for (int t = 0; t < 4; ++t) EXPECT_EQ(wrong[t], 0) << "thread " << t;
  EXPECT_TRUE(first[0]);
  EXPECT_FALSE(first[2]);
}

}  // namespace
}  // namespace gda::dialog
