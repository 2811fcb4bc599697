// The stored form of a turn record: input and output left to their columns
// and put back on reading, numbers rounded, small masses dropped, the flat
// remainder of a distribution folded into "*", everything else kept.
#include "server/store/turn_record.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <random>
#include <set>
#include <vector>

namespace gda::store {
namespace {

using nlohmann::json;

TEST(TurnRecord, StoredFormDropsTheColumnsAndFoldsTheFlatRemainder) {
  json record = {{"turn", 3},
                 {"input", {{"kind", "no"}}},
                 {"output", {{"text", "Where should I go?"}}},
                 {"question", {{"kind", "confirm_role"}, {"value", "3514"}}},
                 {"labels", json::array({{{"predicate", "red"}, {"oidx", 3}, {"label", true}}})},
                 {"belief",
                  {{"goal",
                    {{"confirmed", false},
                     {"named", {"3514"}},
                     {"mass", {{"", 0.25}, {"3514", 0.509615384615}, {"3402", 0.0096153846}, {"3404", 0.0096153846},
                               {"3406", 0.0096153846}}}}}}},
                 {"understanding",
                  {{"bx", {{"goal", {{"3420", 0.99999990603}, {"3402", 9.4e-09}}}}},
                   {"readings", json::array({{{"form", "walk(3420)"}, {"score", 20.98752850294113}}})}}}};
  std::string stored = "left over";
  WriteStoredRecord(record, &stored);
  json j = json::parse(stored);
  EXPECT_FALSE(j.contains("input"));
  EXPECT_FALSE(j.contains("output"));
  EXPECT_EQ(j["turn"], 3);
  EXPECT_EQ(j["labels"], json::parse(R"([["red",3,true]])"));
  EXPECT_EQ(j["question"], record["question"]);
  EXPECT_EQ(j["belief"]["goal"]["mass"], json({{"", 0.25}, {"3514", 0.5096}, {"*", 0.009615}})) << stored;
  EXPECT_EQ(j["belief"]["goal"]["named"], json({"3514"}));
  EXPECT_FALSE(j["belief"]["goal"].contains("confirmed")) << "false is the default";
  EXPECT_EQ(j["understanding"]["bx"]["goal"], json({{"3420", 1.0}})) << stored;  // the 1e-8 tail dropped
  EXPECT_EQ(j["understanding"]["readings"][0]["score"], 20.99);
  EXPECT_LT(stored.size(), record.dump().size());

  json read = ReadStoredRecord(stored, R"({"kind":"no"})", R"({"text":"Where should I go?"})");
  EXPECT_EQ(read["input"], record["input"]);
  EXPECT_EQ(read["output"]["text"], "Where should I go?");
  EXPECT_EQ(read["labels"], record["labels"]);
}

TEST(TurnRecord, TheLargestMassStaysAndRecordsThatHaveInputKeepIt) {
  std::string stored;
  WriteStoredRecord({{"belief", {{"action", {{"mass", {{"walk", 0.0001}, {"bring", 0.00001}}}}}}}}, &stored);
  EXPECT_EQ(json::parse(stored)["belief"]["action"]["mass"], json({{"walk", 0.0001}}));
  // Imported study turns keep input and output in the record; reading leaves them be.
  json read = ReadStoredRecord(R"({"input":{"kind":"yes"}})", R"({"kind":"no"})", "");
  EXPECT_EQ(read["input"]["kind"], "yes");
  EXPECT_FALSE(read.contains("output"));
}

TEST(TurnRecord, LabelsGroundingsAndDefaultsAreShortenedAndReadBackWhole) {
  json question = {{"kind", "concept_show"}, {"role", "action"}, {"word", "yellow"}, {"known", json::object()},
                   {"neighbour", ""}, {"objects", {10, 3}}, {"oidx", -1}, {"options", json::array()},
                   {"value", ""}, {"variant", 0}};
  json labels = json::array({{{"predicate", "yellow"}, {"oidx", 10}, {"label", false}},
                             {{"predicate", "yellow"}, {"oidx", 3}, {"label", true}}});
  json best = {{"category", "M"}, {"form", "walk(3402)"}, {"score", 21.0}, {"weight", 1.0},
               {"groundings", json::array({{{"confidence", 1.0}, {"denotation", "walk(3402)"}}})}};
  json faint = {{"category", "M"}, {"form", "walk(a_l(office))"}, {"score", 4.9}, {"weight", 1e-7},
                {"groundings", json::array({{{"confidence", 0.5}, {"denotation", "walk(3404)"}}})}};
  json record = {{"question", question},
                 {"labels", labels},
                 {"belief", {{"goal", {{"confirmed", false}, {"denied", json::array()}, {"named", json::array()},
                                       {"mass", {{"3402", 1.0}}}}}}},
                 {"understanding", {{"readings", json::array({best, faint})}}}};
  std::string stored;
  WriteStoredRecord(record, &stored);
  json j = json::parse(stored);
  EXPECT_EQ(j["labels"], json::parse(R"([["yellow",10,false],["yellow",3,true]])"));
  EXPECT_EQ(j["question"], json({{"kind", "concept_show"}, {"role", "action"}, {"word", "yellow"}, {"objects", {10, 3}}}));
  EXPECT_EQ(j["belief"]["goal"], json({{"mass", {{"3402", 1.0}}}}));
  ASSERT_EQ(j["understanding"]["readings"].size(), 1u) << "a reading of weight 1e-7 carries no mass";
  EXPECT_EQ(j["understanding"]["readings"][0]["groundings"], json::parse(R"x([["walk(3402)",1]])x"));

  json read = ReadStoredRecord(stored, "", "");
  EXPECT_EQ(read["labels"], labels);
  EXPECT_EQ(read["question"], question);
  EXPECT_EQ(read["belief"], record["belief"]);
  EXPECT_EQ(read["understanding"]["readings"], json::array({best}));
}

TEST(TurnRecord, AnOutputIsStoredWithoutItsDefaultsAndReadBackAsSent) {
  json opening = json::parse(R"({"action":null,"done":false,"expects":"text","objects":[],"options":[],
      "question":{"kind":"open_task","role":"action","task":{},"value":"","word":""},"spans":[],
      "text":"What should I do?"})");
  json done = json::parse(R"({"action":{"action":"walk","goal":"3418"},"done":true,"expects":"nothing",
      "objects":[],"options":[],"question":{"kind":"done","role":"action","task":{"action":"walk","goal":"3418"},
      "value":"","word":""},"spans":[{"begin":21,"end":30,"referent":"3418","role":"goal"}],
      "text":"Thanks! I will go to this room."})");
  std::string stored;
  WriteStoredOutput(opening, &stored);
  EXPECT_EQ(json::parse(stored), json::parse(R"({"expects":"text","question":{"kind":"open_task","role":"action"},
      "text":"What should I do?"})"));
  EXPECT_EQ(ReadStoredOutput(stored), opening);
  WriteStoredOutput(done, &stored);
  EXPECT_EQ(ReadStoredOutput(stored), done);
  EXPECT_TRUE(ReadStoredOutput("").is_null());
  EXPECT_TRUE(ReadStoredOutput("{not json").is_null());
}


// The server writes a turn's belief straight from its arrays (WriteStoredBelief)
// instead of building its JSON: the stored text must be the same, byte for
// byte, as the record with that JSON gives, for beliefs like the agent's (a
// flat remainder, ties, tiny masses, confirmed, denied and named values,
// names that need escaping) and whichever members the record has around it.
TEST(TurnRecord, ABeliefWrittenFromItsArraysIsStoredAsItsJsonWouldBe) {
  std::mt19937 rng(7);
  const std::vector<std::string> roles = {"action", "goal", "patient", "recipient", "source"};
  const std::vector<std::string> values = {"",     "3402", "3404", "3414a", "oidx_1", "oidx_12", "walk",
                                           "bring", "bob",  "dr. \"x\"", "caf\u00e9", "move"};
  for (int trial = 0; trial < 2000; ++trial) {
    std::map<std::string, std::map<std::string, double>> mass;
    std::map<std::string, std::set<std::string>> denied;
    std::map<std::string, std::vector<std::string>> named, keys;
    std::map<std::string, std::vector<double>> masses;
    std::vector<StoredBeliefRole> parts;
    json belief = json::object();
    for (const std::string& role : roles) {
      if (rng() % 5 == 0) continue;
      const double flat = 1.0 / (2 + rng() % 30);
      for (const std::string& v : values) {
        if (rng() % 3 == 0) continue;
        const int kind = rng() % 4;
        mass[role][v] = kind == 0 ? flat : kind == 1 ? std::uniform_real_distribution<>(0, 1)(rng)
                                         : kind == 2 ? 1e-7 * (rng() % 10) : 0.0;
      }
      for (const std::string& v : values)
        if (rng() % 7 == 0) denied[role].insert(v);
      for (const std::string& v : values)
        if (rng() % 6 == 0) named[role].push_back(v);
      const bool confirmed = rng() % 4 == 0;
      belief[role] = {{"mass", mass[role]},
                      {"confirmed", confirmed},
                      {"denied", std::vector<std::string>(denied[role].begin(), denied[role].end())},
                      {"named", named[role]}};
      for (const auto& [v, m] : mass[role]) keys[role].push_back(v), masses[role].push_back(m);
      parts.push_back({role, &keys[role], &masses[role], confirmed, denied.count(role) ? &denied[role] : nullptr,
                       named.count(role) ? &named[role] : nullptr});
    }
    std::shuffle(parts.begin(), parts.end(), rng);  // any order: the stored form sorts roles by name
    json record = {{"turn", trial}, {"belief", belief}};
    if (trial % 2) record["labels"] = json::array({{{"predicate", "red"}, {"oidx", 3}, {"label", true}}});
    if (trial % 3) record["question"] = {{"kind", "confirm_role"}, {"value", "3514"}};
    if (trial % 5 == 0) record = {{"belief", belief}};
    if (trial % 7 == 0) record["answer"] = "a member before the belief";
    std::string from_json, stored_belief, from_maps;
    WriteStoredRecord(record, &from_json);
    WriteStoredBelief(parts, &stored_belief);
    record.erase("belief");
    WriteStoredRecord(record, stored_belief, {}, &from_maps);
    ASSERT_EQ(from_maps, from_json) << "trial " << trial;
  }
}

}  // namespace
}  // namespace gda::store
