#include "server/hit/hit_text.h"

#include <gtest/gtest.h>

#include <fstream>

#include "server/store/hit_tables.h"

namespace gda::hit {
namespace {

std::string Read(const std::string& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

TEST(HitText, TheRepositoryFileLoadsAndMatchesTheSurveysTable) {
  auto text = LoadHitText(DefaultHitTextPath());
  ASSERT_TRUE(text.ok()) << text.status().message();
  EXPECT_GT(text->max_input_chars, 0);
  EXPECT_GT(text->max_comment_chars, 0);
  const auto& items = text->page["survey"]["items"];
  ASSERT_EQ(items.size(), store::kSurveyItems.size());
  for (size_t i = 0; i < items.size(); ++i) EXPECT_EQ(items[i]["key"], store::kSurveyItems[i]);
}

TEST(HitText, BrokenFilesAreRefusedNamingTheFile) {
  const nlohmann::json good = nlohmann::json::parse(Read(DefaultHitTextPath()));
  auto refused = [](const std::string& text) {
    auto r = ParseHitText(text, "x.json");
    return r.ok() ? std::string("ok") : r.status().message();
  };
  EXPECT_EQ(refused("{"), "x.json: not valid JSON");
  nlohmann::json j = good;
  j["version"] = 2;
  EXPECT_NE(refused(j.dump()).find("newer"), std::string::npos);
  j = good;
  j["limits"]["max_input_chars"] = "500";
  EXPECT_NE(refused(j.dump()).find("x.json: limits.max_input_chars"), std::string::npos);
  // Beyond an int, as written: 2^32 + 500 is no 500, and 2^32 + 1 no version 1.
  j = good;
  j["limits"]["max_input_chars"] = 4294967796ll;
  EXPECT_NE(refused(j.dump()).find("x.json: limits.max_input_chars"), std::string::npos);
  j = good;
  j["version"] = 4294967297ll;
  EXPECT_NE(refused(j.dump()).find("version 4294967297 is newer"), std::string::npos);
  j = good;
  j["survey"]["items"][0]["key"] = "easy";
  EXPECT_NE(refused(j.dump()).find("survey.items[0].key must be \"tasks_easy\""), std::string::npos);
  j = good;
  j["survey"]["scale"]["max"] = 5;
  EXPECT_NE(refused(j.dump()).find("survey.scale"), std::string::npos);
  j = good;
  j["instructions"].erase("intro");
  EXPECT_NE(refused(j.dump()).find("instructions.intro"), std::string::npos);
  EXPECT_EQ(LoadHitText("/nonexistent/hit_text.json").status().message(),
            "/nonexistent/hit_text.json: cannot open the HIT text");
}

TEST(HitText, LimitsCountCharactersNotBytes) {
  EXPECT_EQ(CountChars("abc"), 3u);
  EXPECT_EQ(CountChars("\xc3\xa9\xc3\xa9"), 2u);  // éé
  EXPECT_EQ(CountChars("\xf0\x9f\x99\x82"), 1u);  // one emoji (two UTF-16 units in a browser)
}

}  // namespace
}  // namespace gda::hit
