// The stored form of a turn record: input and output left to their columns
// and put back on reading, numbers rounded, small masses dropped, the flat
// remainder of a distribution folded into "*", everything else kept.
#include "server/store/turn_record.h"

#include <gtest/gtest.h>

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
  EXPECT_EQ(j["labels"], record["labels"]);
  EXPECT_EQ(j["question"], record["question"]);
  EXPECT_EQ(j["belief"]["goal"]["mass"], json({{"", 0.25}, {"3514", 0.5096}, {"*", 0.009615}})) << stored;
  EXPECT_EQ(j["belief"]["goal"]["named"], json({"3514"}));
  EXPECT_EQ(j["understanding"]["bx"]["goal"], json({{"3420", 1.0}})) << stored;  // the 1e-8 tail dropped
  EXPECT_EQ(j["understanding"]["readings"][0]["score"], 20.99);
  EXPECT_LT(stored.size(), record.dump().size());

  json read = ReadStoredRecord(stored, R"({"kind":"no"})", R"({"text":"Where should I go?"})");
  EXPECT_EQ(read["input"], record["input"]);
  EXPECT_EQ(read["output"], record["output"]);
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

}  // namespace
}  // namespace gda::store
