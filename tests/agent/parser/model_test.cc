#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "agent/parser/cky_parser.h"
#include "agent/parser/lexicon_inducer.h"
#include "agent/parser/parser_model.h"
#include "agent/parser/perceptron_trainer.h"
#include "agent/parser/training_pairs.h"
#include "agent/semantics/term_reader.h"

namespace gda::parser {
namespace {

const std::string kDataDir = GDA_TEST_DATA_DIR;

bool TopIs(CkyParser& parser, const TrainingPair& p) {
  auto r = parser.Parse(p.utterance);
  if (!r.ok() || (*r)->empty()) return false;
  ParseResult& res = **r;
  auto gold = semantics::ReadTerm(&res.pool(), p.form);
  return gold.ok() && res.parses()[0].canonical == res.pool().Canonical(*gold);
}

std::string TempDir(const std::string& name) {
  std::string dir = (std::filesystem::temp_directory_path() / ("gda_parser_test_" + name)).string();
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(TrainingPairs, ParsesSeedFileAndReportsErrors) {
  auto pairs = LoadTrainingPairs(kDataDir + "/parsing/parser_init_commands.txt");
  ASSERT_TRUE(pairs.ok()) << pairs.status().message();
  EXPECT_EQ(pairs->size(), 44u);
  EXPECT_EQ((*pairs)[5].utterance, "give mal the empty can of peaches");
  EXPECT_EQ((*pairs)[5].category, "M");
  auto bad = ParseTrainingPairs("go to the pod\nwalk(a_l(pod))\n", "p.txt");
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.status().message().find("p.txt:2: expected 'Category : form'"), std::string::npos);
  EXPECT_EQ(FormatTrainingPairs(*ParseTrainingPairs("a\nM : b\n", "x")), "a\nM : b\n\n");
}

TEST(Induction, ProposesAnEntryForAnUnknownName) {
  auto model = ParserModel::LoadSeed(kDataDir);
  ASSERT_TRUE(model.ok());
  CkyParser parser(model->lexicon.get(), &model->weights);
  LexiconInducer inducer(&parser, InductionOptions(), ParseOptions());
  auto entries = inducer.Induce({"give", "mal", "the", "can"}, "M", "bring(a_i(lambda x:i.(can(x))), m)");
  ASSERT_TRUE(entries.ok());
  ASSERT_EQ(entries->size(), 1u);
  EXPECT_EQ(model->lexicon->EntryLine((*entries)[0]), "mal :- NP : m");
  // Reverse application through a functor: a new verb sense.
  auto verb = inducer.Induce({"navigate", "to", "the", "pod"}, "M", "walk(a_l(lambda x:l.(pod(x))))");
  ASSERT_TRUE(verb.ok());
  ASSERT_FALSE(verb->empty());
  EXPECT_EQ(model->lexicon->EntryLine((*verb)[0]).substr(0, 12), "navigate :- ");
}

// Induction on workers' commands as retraining runs it (agent/learning/retrainer.cc), less
// the world's names, lone atoms and command senses, which a test adds where it checks them.
InductionOptions OnWorkersCommands() {
  InductionOptions options;
  options.max_entry_constants = 1;
  options.plain_function_words = true;
  return options;
}

TEST(Induction, FunctionWordsGetNoContentOfTheirOwn) {
  // A worker's "take the coke to the pod" for a relocation of oidx_26 from 3410
  // to 3408: 'the' must not become the object, the room or the whole task.
  auto model = ParserModel::LoadSeed(kDataDir);
  ASSERT_TRUE(model.ok());
  CkyParser parser(model->lexicon.get(), &model->weights);
  InductionOptions options = OnWorkersCommands();
  LexiconInducer inducer(&parser, options, ParseOptions());
  auto entries = inducer.Induce({"give", "the", "the", "can"}, "M", "bring(a_i(lambda x:i.(can(x))), m)");
  ASSERT_TRUE(entries.ok());
  for (const LexicalEntry& e : *entries) ADD_FAILURE() << model->lexicon->EntryLine(e);
  options.plain_function_words = false;  // what induction proposed before
  LexiconInducer loose(&parser, options, ParseOptions());
  auto before = loose.Induce({"give", "the", "the", "can"}, "M", "bring(a_i(lambda x:i.(can(x))), m)");
  ASSERT_TRUE(before.ok());
  ASSERT_FALSE(before->empty());
  EXPECT_EQ(model->lexicon->EntryLine((*before)[0]), "the :- NP : m");
  EXPECT_TRUE(IsFunctionWord("the") && IsFunctionWord("to") && !IsFunctionWord("can") && !IsFunctionWord("mal"));
}

// The entries induction proposes for `words` meaning `form` (a command), as lines.
std::vector<std::string> Induced(const InductionOptions& options, const std::vector<std::string>& words,
                                 const std::string& form) {
  auto model = ParserModel::LoadSeed(kDataDir);
  EXPECT_TRUE(model.ok());
  if (!model.ok()) return {};
  CkyParser parser(model->lexicon.get(), &model->weights);
  auto entries = LexiconInducer(&parser, options, ParseOptions()).Induce(words, "M", form);
  EXPECT_TRUE(entries.ok());
  std::vector<std::string> lines;
  if (entries.ok())
    for (const LexicalEntry& e : *entries) lines.push_back(model->lexicon->EntryLine(e));
  return lines;
}

bool AnyStartsWith(const std::vector<std::string>& lines, const std::string& prefix) {
  return std::any_of(lines.begin(), lines.end(), [&](const std::string& l) { return l.rfind(prefix, 0) == 0; });
}

TEST(Induction, NamesAndLonePeopleAreTheWorldsNotAWorkersSlip) {
  // A worker who typed "mallory" for a delivery to Walter (the retrained lexicon
  // had gained "mallory :- NP : w", "can :- NP : p", "deliver :- NP : h").
  InductionOptions options = OnWorkersCommands();
  const std::vector<std::string> words = {"give", "the", "can", "to", "mallory"};
  const std::string slip = "bring(a_i(lambda x:i.(can(x))), w)";
  std::vector<std::string> before = Induced(options, words, slip);
  ASSERT_FALSE(before.empty()) << "without the constraints the slip is learnt";
  EXPECT_EQ(before[0], "mallory :- NP : w");
  options.fixed_words = {"mallory"};
  options.no_lone_people_or_rooms = true;
  for (const std::string& line : Induced(options, words, slip)) {
    EXPECT_EQ(line.find("mallory"), std::string::npos) << line;
    EXPECT_EQ(line.find(":- NP : w"), std::string::npos) << line;
  }
}

// An unknown word next to a name is no second name for that person: the
// unknown-token guesses ("hallway :- NP : r", "know :- NP : r" were learnt from
// workers' commands) obey the same rule as the rest of induction.
TEST(Induction, AnUnknownWordIsNoLonePersonEither) {
  InductionOptions options = OnWorkersCommands();
  const std::vector<std::string> words = {"give", "the", "can", "to", "hallway"};
  const std::string task = "bring(a_i(lambda x:i.(can(x))), r)";
  std::vector<std::string> loose = Induced(options, words, task);
  ASSERT_FALSE(loose.empty()) << "without the rule the guess is learnt";
  EXPECT_EQ(loose[0], "hallway :- NP : r");
  options.no_lone_people_or_rooms = true;
  for (const std::string& line : Induced(options, words, task)) EXPECT_EQ(line.find(":- NP : r"), std::string::npos) << line;
}

// A noun is no verb: "peggy office the can" for a delivery makes "office" the
// delivery (retraining had learnt "office :- M\NP/NP : bring(y, x)" so); with
// the seed's non-command words listed, induction proposes no command sense for them.
TEST(Induction, ANounGetsNoCommandSense) {
  InductionOptions options = OnWorkersCommands();
  const std::vector<std::string> words = {"peggy", "office", "the", "can"};
  const std::string task = "bring(a_i(lambda x:i.(can(x))), p)";
  EXPECT_TRUE(AnyStartsWith(Induced(options, words, task), "office :- M")) << "without the rule a noun becomes the command";
  options.no_command_senses = {"office", "the"};
  std::vector<std::string> strict = Induced(options, words, task);
  EXPECT_FALSE(AnyStartsWith(strict, "office :- M"));
  EXPECT_FALSE(AnyStartsWith(strict, "the :- M"));
}

TEST(Training, SeedPairsAllParseToGoldAndModelReloadsToIdenticalScores) {
  auto model = ParserModel::LoadSeed(kDataDir);
  ASSERT_TRUE(model.ok());
  auto pairs = LoadTrainingPairs(kDataDir + "/parsing/parser_init_commands.txt");
  CkyParser parser(model->lexicon.get(), &model->weights);
  int before = 0;
  for (const TrainingPair& p : *pairs) before += TopIs(parser, p);
  PerceptronTrainer trainer(&parser, TrainOptions());
  auto stats = trainer.Train(*pairs, &model->weights);
  ASSERT_TRUE(stats.ok()) << stats.status().message();
  int after = 0;
  for (const TrainingPair& p : *pairs) after += TopIs(parser, p);
  EXPECT_LT(before, 40);
  EXPECT_EQ(after, 44);
  EXPECT_GT(model->lexicon->CountSource(EntrySource::kInduced), 0u);

  std::string dir = TempDir("model");
  ASSERT_TRUE(model->Save(dir).ok());
  auto loaded = ParserModel::Load(dir);
  ASSERT_TRUE(loaded.ok()) << loaded.status().message();
  CkyParser again(loaded->lexicon.get(), &loaded->weights);
  for (const TrainingPair& p : *pairs) {
    auto a = parser.Parse(p.utterance);
    auto b = again.Parse(p.utterance);
    ASSERT_EQ((*a)->parses().size(), (*b)->parses().size());
    for (size_t i = 0; i < (*a)->parses().size(); ++i) {
      EXPECT_EQ((*a)->parses()[i].score, (*b)->parses()[i].score) << p.utterance;
      EXPECT_EQ((*a)->FormString((*a)->parses()[i]), (*b)->FormString((*b)->parses()[i]));
    }
  }
}

TEST(Training, LatentExamplesLearnFromAcceptableForms) {
  auto model = ParserModel::LoadSeed(kDataDir);
  CkyParser parser(model->lexicon.get(), &model->weights);
  // "take the can to the lab" is ambiguous; only the walk-free move reading
  // ... the acceptable set here is the bring-less reading to a location.
  std::vector<LatentExample> examples = {
      LatentExample::FromForms("go to the pod", {{"M", "walk(a_l(lambda x:l.(pod(x))))"}}),
      LatentExample::FromForms("the can", {{"NP", "a_i(lambda x:i.(can(x)))"}}),
  };
  int calls = 0;
  examples.push_back(LatentExample{"give mallory the can", [&](ParseResult& res, const Parse& p) {
                                     ++calls;
                                     return res.FormString(p) == "bring(a_i(lambda x:i.(can(x))), m)";
                                   }});
  TrainOptions opt;
  opt.epochs = 3;
  PerceptronTrainer trainer(&parser, opt);
  auto stats = trainer.TrainLatent(examples, &model->weights);
  ASSERT_TRUE(stats.ok());
  EXPECT_GT(calls, 0);
  EXPECT_EQ(stats->back().correct + stats->back().updates + stats->back().unreachable, 3);
  EXPECT_EQ(stats->back().correct, 3);
}

TEST(Weights, FileHasMagicAndRejectsNewerVersions) {
  Weights w = Weights::WithPriors();
  std::string dir = TempDir("weights");
  std::filesystem::create_directories(dir);
  ASSERT_TRUE(w.Save(dir + "/w.bin").ok());
  auto back = Weights::Load(dir + "/w.bin");
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(back->Get(feature::kSkip), -1.0f);
  {
    std::fstream f(dir + "/w.bin", std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(8);
    uint32_t v = 99;
    f.write(reinterpret_cast<const char*>(&v), 4);
  }
  auto newer = Weights::Load(dir + "/w.bin");
  ASSERT_FALSE(newer.ok());
  EXPECT_NE(newer.status().message().find("version 99 is newer"), std::string::npos);
  std::ofstream(dir + "/junk.bin") << "hello";
  EXPECT_NE(Weights::Load(dir + "/junk.bin").status().message().find("bad magic"), std::string::npos);
  std::ofstream(dir + "/MODEL") << "gda-parser-model 7\n";
  EXPECT_NE(ParserModel::Load(dir).status().message().find("model version 7 is newer"), std::string::npos);
}

TEST(Weights, AveragedPerceptronAveragesOverSteps) {
  Weights w;
  w.Update({{1, 1.0f}}, {}, 1.0f);  // step 1
  w.Tick();
  w.Tick();  // steps 2, 3 without updates
  Weights avg = w.Averaged();
  EXPECT_NEAR(avg.Get(1), 1.0 - 1.0 / 3.0, 1e-6);
  EXPECT_EQ(w.Get(1), 1.0f);
}

}  // namespace
}  // namespace gda::parser
