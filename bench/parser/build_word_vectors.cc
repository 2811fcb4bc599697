// Builds the default word vectors from WordNet and writes them in word2vec
// binary format. Usage: gda_build_word_vectors [WORDNET_DIR] [OUT.bin] [DIM]
// (defaults: /usr/share/wordnet, data/vectors/wordnet.bin, 96).
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>

#include "agent/parser/lexicon.h"
#include "agent/parser/wordnet_vectors.h"

int main(int argc, char** argv) {
  std::string wordnet = argc > 1 ? argv[1] : "/usr/share/wordnet";
  std::string out = argc > 2 ? argv[2] : GDA_SOURCE_DIR "/data/vectors/wordnet.bin";
  gda::parser::WordNetVectorOptions options;
  if (argc > 3) options.dim = std::atoi(argv[3]);
  std::string parsing = GDA_SOURCE_DIR "/data/parsing/";
  auto lex = gda::parser::Lexicon::LoadSeed(parsing + "ont.lex", parsing + "lex_bare_nouns.txt");
  if (lex.ok()) options.extra_words = lex->Words();
  auto vectors = gda::parser::BuildWordNetVectors(wordnet, options);
  if (!vectors.ok()) {
    std::fprintf(stderr, "gda_build_word_vectors: %s\n", vectors.status().message().c_str());
    return 1;
  }
  std::filesystem::create_directories(std::filesystem::path(out).parent_path());
  gda::Status s = vectors->SaveWord2VecBinary(out);
  if (!s.ok()) {
    std::fprintf(stderr, "gda_build_word_vectors: %s\n", s.message().c_str());
    return 1;
  }
  std::printf("wrote %zu vectors of %d dimensions to %s\n", vectors->size(), vectors->dim(), out.c_str());
  return 0;
}
