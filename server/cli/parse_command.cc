// `gda parse "utterance"`: prints the k best CCG parses (category, logical
// form, score) from the seed model or a trained model directory.
#include <filesystem>
#include <iostream>
#include <memory>

#include <nlohmann/json.hpp>

#include "agent/parser/cky_parser.h"
#include "agent/parser/parser_model.h"
#include "agent/parser/similarity_index.h"
#include "agent/parser/wordnet_vectors.h"
#include "server/cli/command.h"
#include "server/cli/commands.h"

namespace gda::cli {

class ParseCommand : public Command {
 public:
  std::string Name() const override { return "parse"; }
  std::string Synopsis() const override {
    return "gda parse \"utterance\" [--k N] [--json] [--model DIR] [--data-dir DIR] [--no-vectors] [--derivation]";
  }
  std::string Summary() const override { return "parse an utterance into its k best logical forms"; }
  void DefineFlags(FlagSet& flags) override {
    flags.AddPositional("utterance", &utterance_, "the words to parse");
    flags.Add("k", &k_, "number of parses to print");
    flags.Add("json", &json_, "print the parses as JSON");
    flags.Add("model", &model_dir_, "a model directory written by `gda train-parser`, or an agent snapshot (default: the seed model)");
    flags.Add("data-dir", &data_dir_, "the built-in data directory (seed lexicon, word vectors)");
    flags.Add("vectors", &vectors_, "word vectors for unknown words (.bin word2vec, .txt/.vec text); default WordNet-derived");
    flags.Add("no-vectors", &no_vectors_, "do not borrow entries of similar words for unknown words");
    flags.Add("derivation", &derivation_, "also print each parse's derivation tree");
  }
  int Run() override {
    // An agent snapshot holds its parser model in parser/.
    std::error_code ec;
    if (!model_dir_.empty() && std::filesystem::exists(model_dir_ + "/parser/MODEL", ec)) model_dir_ += "/parser";
    auto model = model_dir_.empty() ? parser::ParserModel::LoadSeed(data_dir_) : parser::ParserModel::Load(model_dir_);
    if (!model.ok()) {
      std::cerr << "gda parse: " << model.status().message() << "\n";
      return 1;
    }
    std::unique_ptr<parser::SimilarityIndex> sim;
    if (!no_vectors_) {
      auto v = vectors_.empty() ? parser::LoadDefaultWordVectors(data_dir_) : parser::WordVectors::Load(vectors_);
      if (!v.ok()) {
        std::cerr << "gda parse: " << v.status().message() << "\n";
        return 1;
      }
      sim = std::make_unique<parser::SimilarityIndex>(std::make_shared<parser::WordVectors>(std::move(*v)),
                                                      model->lexicon->BorrowableWords());
    }
    parser::CkyParser p(model->lexicon.get(), &model->weights, sim.get());
    parser::ParseOptions opt;
    opt.k = k_;
    auto r = p.Parse(utterance_, opt);
    if (!r.ok()) {
      std::cerr << "gda parse: " << r.status().message() << "\n";
      return 1;
    }
    parser::ParseResult& res = **r;
    if (json_) {
      nlohmann::json out;
      out["tokens"] = res.tokens();
      out["truncated"] = res.truncated();
      out["parses"] = nlohmann::json::array();
      for (const parser::Parse& q : res.parses()) {
        nlohmann::json j{{"category", res.CategoryString(q)}, {"form", res.FormString(q)}, {"score", q.score}};
        if (derivation_) j["derivation"] = res.DerivationString(q);
        out["parses"].push_back(j);
      }
      std::cout << out.dump(2) << "\n";
      return 0;
    }
    if (res.empty()) std::cout << "(no parse)\n";
    int rank = 0;
    for (const parser::Parse& q : res.parses()) {
      std::printf("%2d  %9.3f  %s : %s\n", ++rank, q.score, res.CategoryString(q).c_str(), res.FormString(q).c_str());
      if (derivation_) std::cout << "              " << res.DerivationString(q) << "\n";
    }
    if (res.truncated()) std::cout << "(search stopped at the work bound; best found so far)\n";
    return 0;
  }

 private:
  std::string utterance_, model_dir_, vectors_;
  std::string data_dir_ = GDA_SOURCE_DIR "/data";
  int k_ = 5;
  bool json_ = false, no_vectors_ = false, derivation_ = false;
};

GDA_DEFINE_COMMAND_FACTORY(ParseCommand)

}  // namespace gda::cli
