// The parse cache: an utterance read again is understood exactly as when it was
// parsed, from the cache; what a dialog learnt and a grown lexicon bypass it.
#include "agent/parser/parse_cache.h"

#include <gtest/gtest.h>

#include "agent/dialog/understanding.h"
#include "tests/agent/dialog/seed_agent.h"

namespace gda::dialog {
namespace {

// Real workers' commands and answers of the studies' logs.
const std::vector<std::string> kUtterances = {
    "go to walter 's office",
    "bring the coke can to bob",
    "move a rattling container from the lounge by the conference room to bob 's office",
    "yes",
    "the lab",
    "deliver",
};

Understanding Read(const std::string& text, parser::ParseCache* cache, std::optional<Role> asked = std::nullopt,
                   const std::vector<parser::LexicalEntry>* extra = nullptr) {
  AgentModel& agent = SeedAgent();
  grounding::Grounder grounder(&agent.kb(), &agent.lexicon().ontology(), grounding::GroundingOptions{});
  UnderstandingOptions options;
  options.k = agent.config().parse_k;
  options.command = !asked;
  options.asked_role = asked;
  options.parse_cache = cache;
  options.extra_entries = extra;
  std::lock_guard<std::mutex> lock(agent.parse_mutex());
  return Understand(agent.parser(), grounder, agent.kb(), text, options);
}

void ExpectSame(const Understanding& a, const Understanding& b, const std::string& text) {
  ASSERT_EQ(a.readings.size(), b.readings.size()) << text;
  for (size_t i = 0; i < a.readings.size(); ++i) {
    EXPECT_EQ(a.readings[i].category, b.readings[i].category) << text;
    EXPECT_EQ(a.readings[i].form, b.readings[i].form) << text;
    EXPECT_EQ(a.readings[i].score, b.readings[i].score) << text;
    EXPECT_EQ(a.readings[i].weight, b.readings[i].weight) << text;
    EXPECT_EQ(a.readings[i].groundings, b.readings[i].groundings) << text;
  }
  EXPECT_EQ(a.perceptual_predicates, b.perceptual_predicates) << text;
  EXPECT_EQ(a.yes_no, b.yes_no) << text;
}

TEST(ParseCache, AnUtteranceReadAgainIsUnderstoodFromTheCacheAsWhenParsed) {
  parser::ParseCache cache(16u << 20);
  for (const std::string& text : kUtterances) {
    const Understanding without = Read(text, nullptr);
    const Understanding first = Read(text, &cache);
    const Understanding again = Read(text, &cache);
    ExpectSame(without, first, text);
    ExpectSame(without, again, text);
  }
  EXPECT_EQ(cache.misses(), kUtterances.size());
  EXPECT_EQ(cache.hits(), kUtterances.size());
  EXPECT_EQ(cache.size(), kUtterances.size());
  // What the command reads as: the cache keeps parses, not the answer.
  const Understanding walk = Read("go to walter 's office", &cache);
  ASSERT_FALSE(walk.readings.empty());
  EXPECT_EQ(walk.readings.front().groundings.front().first, "walk(3422)");
}

TEST(ParseCache, TheSameWordsAnsweringAQuestionAreGroundedForThatQuestion) {
  parser::ParseCache cache(16u << 20);
  Read("bob", &cache);  // as a command
  const Understanding recipient = Read("bob", &cache, Role::kRecipient);
  EXPECT_EQ(cache.hits(), 1u);  // one parse, grounded twice
  ExpectSame(Read("bob", nullptr, Role::kRecipient), recipient, "bob");
}

TEST(ParseCache, ADialogThatLearntAWordParsesAfresh) {
  parser::ParseCache cache(16u << 20);
  Read("yes", &cache);
  auto entry = SeedAgent().lexicon().ParseLine("yup :- C : yes");
  ASSERT_TRUE(entry.ok()) << entry.status().message();
  const std::vector<parser::LexicalEntry> learnt = {*entry};
  Read("yes", &cache, std::nullopt, &learnt);
  EXPECT_EQ(cache.hits(), 0u);
  EXPECT_EQ(cache.misses(), 1u);
}

TEST(ParseCache, NoTokensSpellAnotherUtterancesKey) {
  using parser::ParseCache;
  EXPECT_NE(ParseCache::Key({"a b"}, 5), ParseCache::Key({"a", "b"}, 5));
  EXPECT_NE(ParseCache::Key({"a\x1f" "b"}, 5), ParseCache::Key({"a", "b"}, 5));
  EXPECT_NE(ParseCache::Key({"1:a"}, 5), ParseCache::Key({"a"}, 5));
  EXPECT_NE(ParseCache::Key({"yes"}, 5), ParseCache::Key({"yes"}, 10));  // k best: another parse
  EXPECT_EQ(ParseCache::Key({"go", "to", "3504"}, 5), ParseCache::Key({"go", "to", "3504"}, 5));
}

TEST(ParseCache, WhatAnotherDialogAddsToTheSharedPoolLeavesTheCacheRight) {
  parser::ParseCache cache(16u << 20);
  const std::string text = "bring the coke can to bob";
  Read(text, &cache);
  // A dialog that learns a word adds its entry's terms to the lexicon's pool.
  const size_t before = SeedAgent().lexicon().pool().size();
  auto entry = SeedAgent().lexicon().ParseLine("blorp :- N : lambda x:i.(and(can(x), yellow(x), heavy(x), empty(x)))");
  ASSERT_TRUE(entry.ok()) << entry.status().message();
  ASSERT_GT(SeedAgent().lexicon().pool().size(), before);
  const Understanding again = Read(text, &cache);
  EXPECT_EQ(cache.hits(), 1u);
  ExpectSame(Read(text, nullptr), again, text);
}

TEST(ParseCache, ALexiconThatGainsAnEntryEmptiesIt) {
  parser::ParseCache cache(16u << 20);
  auto value = std::make_shared<parser::ParsedUtterance>();
  value->bytes = 100;
  cache.Insert("k", value, /*generation=*/1);
  EXPECT_NE(cache.Find("k", 1), nullptr);
  EXPECT_EQ(cache.Find("k", 2), nullptr);
  EXPECT_EQ(cache.size(), 0u);
}

TEST(ParseCache, KeepsToItsBudgetDroppingTheLeastRecentlyUsed) {
  parser::ParseCache cache(1000);
  auto sized = [](size_t bytes, bool truncated = false) {
    auto v = std::make_shared<parser::ParsedUtterance>();
    v->bytes = bytes;
    v->truncated = truncated;
    return v;
  };
  cache.Insert("a", sized(400), 0);
  cache.Insert("b", sized(400), 0);
  EXPECT_NE(cache.Find("a", 0), nullptr);  // a is now the most recent
  cache.Insert("c", sized(400), 0);        // over budget: b goes
  EXPECT_EQ(cache.Find("b", 0), nullptr);
  EXPECT_NE(cache.Find("a", 0), nullptr);
  EXPECT_NE(cache.Find("c", 0), nullptr);
  EXPECT_LE(cache.bytes(), 1000u);
  cache.Insert("d", sized(10, /*truncated=*/true), 0);  // a search cut short is never kept
  EXPECT_EQ(cache.Find("d", 0), nullptr);
  cache.Insert("e", sized(5000), 0);  // larger than the whole budget
  EXPECT_EQ(cache.Find("e", 0), nullptr);
  EXPECT_EQ(cache.size(), 2u);
}

}  // namespace
}  // namespace gda::dialog
