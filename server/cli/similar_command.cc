// `gda similar WORD`: the nearest lexicon words (those whose entries an
// unknown word would borrow) and the nearest words of the whole vocabulary.
#include <iostream>
#include <memory>

#include "agent/parser/parser_model.h"
#include "agent/parser/similarity_index.h"
#include "agent/parser/wordnet_vectors.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"

namespace gda::cli {

class SimilarCommand : public Command {
 public:
  std::string Name() const override { return "similar"; }
  std::string Synopsis() const override { return "gda similar WORD [--k N] [--vectors FILE] [--model DIR]"; }
  std::string Summary() const override { return "print the words nearest to WORD by word-vector similarity"; }
  void DefineFlags(FlagSet& flags) override {
    flags.AddPositional("word", &word_, "the word to look up");
    flags.Add("k", &k_, "neighbours to print per list");
    flags.Add("vectors", &vectors_, "word vectors (.bin word2vec, .txt/.vec text); default WordNet-derived");
    flags.Add("model", &model_dir_, "take the lexicon words from this model directory");
    flags.Add("data-dir", &data_dir_, "the built-in data directory");
  }
  int Run() override {
    auto model = model_dir_.empty() ? parser::ParserModel::LoadSeed(data_dir_) : parser::ParserModel::Load(model_dir_);
    if (!model.ok()) {
      std::cerr << "gda similar: " << model.status().message() << "\n";
      return 1;
    }
    auto v = vectors_.empty() ? parser::LoadDefaultWordVectors(data_dir_) : parser::WordVectors::Load(vectors_);
    if (!v.ok()) {
      std::cerr << "gda similar: " << v.status().message() << "\n";
      return 1;
    }
    parser::SimilarityIndex index(std::make_shared<parser::WordVectors>(std::move(*v)),
                                  model->lexicon->BorrowableWords());
    if (!index.HasVector(word_)) {
      std::cerr << "gda similar: no vector for '" << word_ << "'\n";
      return 1;
    }
    // "(as a verb)": the two words met through that part of speech.
    auto print = [](const parser::Neighbour& n) {
      const char* article = n.sense == "adj" || n.sense == "adv" ? "an " : "a ";
      std::string sense = n.sense.empty() ? "" : "  (as " + std::string(article) + n.sense + ")";
      std::printf("  %-14s %.3f%s\n", n.word.c_str(), n.similarity, sense.c_str());
    };
    std::cout << "nearest lexicon words, whose entries an unknown word borrows (similarity = (1 + cos) / 2):\n";
    for (const auto& n : index.Nearest(word_, k_)) print(n);
    std::cout << "nearest vocabulary words (rarer words and senses need more similarity):\n";
    for (const auto& n : index.NearestInVocabulary(word_, k_)) print(n);
    return 0;
  }

 private:
  std::string word_, vectors_, model_dir_;
  std::string data_dir_ = GDA_SOURCE_DIR "/data";
  int k_ = 10;
};

GDA_DEFINE_COMMAND_FACTORY(SimilarCommand)

}  // namespace gda::cli
