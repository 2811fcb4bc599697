// `gda train-parser --pairs FILE --out DIR`: trains the parser (averaged
// perceptron with lexicon induction) from utterance / form pairs and writes a
// model directory that `gda parse --model DIR` reads.
#include <iostream>
#include <memory>

#include "agent/parser/cky_parser.h"
#include "agent/parser/parser_model.h"
#include "agent/parser/perceptron_trainer.h"
#include "agent/parser/similarity_index.h"
#include "agent/parser/training_pairs.h"
#include "agent/parser/wordnet_vectors.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"

namespace gda::cli {

class TrainParserCommand : public Command {
 public:
  std::string Name() const override { return "train-parser"; }
  std::string Synopsis() const override {
    return "gda train-parser --pairs FILE --out DIR [--epochs N] [--model DIR] [--borrow]";
  }
  std::string Summary() const override { return "train the semantic parser from utterance / logical-form pairs"; }
  void DefineFlags(FlagSet& flags) override {
    flags.Add("pairs", &pairs_, "pairs file (utterance line, then 'Category : form'), e.g. data/parsing/parser_init_commands.txt");
    flags.Add("out", &out_, "directory to write the trained model to");
    flags.Add("epochs", &epochs_, "training epochs");
    flags.Add("model", &model_dir_, "start from this model directory instead of the seed model");
    flags.Add("data-dir", &data_dir_, "the built-in data directory");
    flags.Add("borrow", &borrow_,
              "let unknown training words borrow entries of similar words (off: borrowing is for parse time, and "
              "training without it induces cleaner entries)");
  }
  int Run() override {
    if (pairs_.empty() || out_.empty()) {
      std::cerr << "gda train-parser: --pairs and --out are required\n";
      return 2;
    }
    auto pairs = parser::LoadTrainingPairs(pairs_);
    if (!pairs.ok()) {
      std::cerr << "gda train-parser: " << pairs.status().message() << "\n";
      return 1;
    }
    auto model = model_dir_.empty() ? parser::ParserModel::LoadSeed(data_dir_) : parser::ParserModel::Load(model_dir_);
    if (!model.ok()) {
      std::cerr << "gda train-parser: " << model.status().message() << "\n";
      return 1;
    }
    std::unique_ptr<parser::SimilarityIndex> sim;
    if (borrow_) {
      auto v = parser::LoadDefaultWordVectors(data_dir_);
      if (v.ok()) {
        sim = std::make_unique<parser::SimilarityIndex>(std::make_shared<parser::WordVectors>(std::move(*v)),
                                                        model->lexicon->BorrowableWords());
      }
    }
    parser::CkyParser p(model->lexicon.get(), &model->weights, sim.get());
    parser::TrainOptions opt;
    opt.epochs = epochs_;
    parser::PerceptronTrainer trainer(&p, opt);
    auto stats = trainer.Train(*pairs, &model->weights);
    if (!stats.ok()) {
      std::cerr << "gda train-parser: " << stats.status().message() << "\n";
      return 1;
    }
    int epoch = 0;
    for (const auto& s : *stats) {
      std::printf("epoch %2d: %d/%d correct before update, %d updates, %d unreachable, %d induced, %.2f s\n", ++epoch,
                  s.correct, s.examples, s.updates, s.unreachable, s.induced, s.seconds);
    }
    Status saved = model->Save(out_);
    if (!saved.ok()) {
      std::cerr << "gda train-parser: " << saved.message() << "\n";
      return 1;
    }
    std::cout << "wrote " << out_ << " (" << model->lexicon->entries().size() << " entries, "
              << model->lexicon->CountSource(parser::EntrySource::kInduced) << " induced, " << model->weights.size()
              << " weights)\n";
    return 0;
  }

 private:
  std::string pairs_, out_, model_dir_;
  std::string data_dir_ = GDA_SOURCE_DIR "/data";
  int epochs_ = parser::TrainOptions().epochs;
  bool borrow_ = false;
};

GDA_DEFINE_COMMAND_FACTORY(TrainParserCommand)

}  // namespace gda::cli
