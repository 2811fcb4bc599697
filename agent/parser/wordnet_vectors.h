// Builds word vectors offline from WordNet's database files (Debian
// wordnet-base, /usr/share/wordnet), so unknown words have neighbours without
// downloading pretrained embeddings. A word's sparse profile is its synsets
// (weighted by sense rank), their hypernyms, similar-to, verb-group,
// attribute and antonym neighbours, idf-weighted; a randomized SVD (Eigen)
// reduces the profiles to dense vectors. Deterministic for a given seed.
#ifndef GDA_AGENT_PARSER_WORDNET_VECTORS_H_
#define GDA_AGENT_PARSER_WORDNET_VECTORS_H_

#include <cstdint>
#include <string>
#include <vector>

#include "agent/parser/word_vectors.h"
#include "agent/util/status.h"

namespace gda::parser {

struct WordNetVectorOptions {
  int dim = 96;              // output dimensions
  int power_iterations = 2;  // randomized SVD accuracy
  uint64_t seed = 42;
  // Vocabulary: single-word lemmas with a tagged sense, every verb and
  // adjective, and these words (e.g. the lexicon's) when WordNet has them.
  std::vector<std::string> extra_words;
};

Result<WordVectors> BuildWordNetVectors(const std::string& wordnet_dir, const WordNetVectorOptions& options);

// The default vectors: data/vectors/wordnet.bin under `data_dir` if present,
// else built from /usr/share/wordnet and cached there (best effort).
Result<WordVectors> LoadDefaultWordVectors(const std::string& data_dir);

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_WORDNET_VECTORS_H_
