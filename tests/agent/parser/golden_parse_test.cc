// Golden k-best parses for real worker commands (tests/fixtures/parser/
// golden_commands.jsonl) by the seed model trained on the 44 seed pairs.
// Run with GDA_UPDATE_GOLDEN=1 to rewrite golden_parses.txt; on mismatch the
// test prints a line diff.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <memory>
#include <sstream>

#include "agent/parser/cky_parser.h"
#include "agent/parser/parser_model.h"
#include "agent/parser/perceptron_trainer.h"
#include "agent/parser/similarity_index.h"
#include "agent/parser/training_pairs.h"
#include "agent/parser/wordnet_vectors.h"
#include "agent/util/strings.h"

namespace gda::parser {
namespace {

const std::string kFixtures = GDA_TEST_FIXTURES_DIR "/parser/";

std::string Render() {
  auto model = ParserModel::LoadSeed(GDA_TEST_DATA_DIR);
  auto vectors = LoadDefaultWordVectors(GDA_TEST_DATA_DIR);
  EXPECT_TRUE(vectors.ok());
  auto shared = std::make_shared<WordVectors>(std::move(*vectors));
  // Trained as the Initial agent is: borrowing is for parse time only.
  CkyParser parser(model->lexicon.get(), &model->weights);
  auto pairs = LoadTrainingPairs(GDA_TEST_DATA_DIR "/parsing/parser_init_commands.txt");
  PerceptronTrainer trainer(&parser, TrainOptions());
  EXPECT_TRUE(trainer.Train(*pairs, &model->weights).ok());
  SimilarityIndex sim(shared, model->lexicon->BorrowableWords());
  parser.set_similarity(&sim);
  std::ifstream in(kFixtures + "golden_commands.jsonl");
  std::string line, out;
  ParseOptions opt;
  opt.k = 3;
  while (std::getline(in, line)) {
    if (Trim(line).empty()) continue;
    std::string command = nlohmann::json::parse(line)["command"];
    out += command + "\n";
    auto r = parser.Parse(command, opt);
    if (!r.ok()) {
      out += "  error: " + r.status().message() + "\n";
      continue;
    }
    if ((*r)->empty()) out += "  (no parse)\n";
    for (const Parse& p : (*r)->parses()) {
      char score[32];
      std::snprintf(score, sizeof(score), "%.3f", p.score);
      out += "  " + std::string(score) + "  " + (*r)->CategoryString(p) + " : " + (*r)->FormString(p) + "\n";
    }
  }
  return out;
}

TEST(GoldenParses, RealCommandsKBest) {
  std::string actual = Render();
  std::string path = kFixtures + "golden_parses.txt";
  const char* update = std::getenv("GDA_UPDATE_GOLDEN");
  if (update != nullptr && std::string(update) == "1") {
    std::ofstream(path) << actual;
    GTEST_SKIP() << "rewrote " << path;
  }
  std::ifstream in(path);
  ASSERT_TRUE(in.good()) << path << " missing; run with GDA_UPDATE_GOLDEN=1";
  std::stringstream ss;
  ss << in.rdbuf();
  std::string expected = ss.str();
  if (expected == actual) return;
  std::vector<std::string> e = Split(expected, '\n'), a = Split(actual, '\n');
  std::string diff;
  for (size_t i = 0; i < std::max(e.size(), a.size()); ++i) {
    std::string el = i < e.size() ? e[i] : "", al = i < a.size() ? a[i] : "";
    if (el != al) diff += "- " + el + "\n+ " + al + "\n";
  }
  ADD_FAILURE() << "golden parses differ (GDA_UPDATE_GOLDEN=1 rewrites " << path << "):\n" << diff;
}

}  // namespace
}  // namespace gda::parser
