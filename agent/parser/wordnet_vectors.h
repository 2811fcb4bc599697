// Builds word vectors offline from WordNet's database files (Debian
// wordnet-base, /usr/share/wordnet), so unknown words have neighbours without
// downloading pretrained embeddings. A word's sparse profile is its synsets
// (weighted by sense rank), their hypernyms, similar-to, verb-group,
// attribute and antonym neighbours and gloss words, idf-weighted; a
// randomized SVD (Eigen) reduces the profiles to dense vectors.
// Words come most frequent first (SemCor tag counts, cntlist.rev), as in
// word2vec files. A word with several common parts of speech also gets a
// sense row per part ("head|verb"), whose length is the part's prior share of
// the word's tagged uses; SimilarityIndex explains how they are used.
// Deterministic for a given seed.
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
  // Sense rows ("head|verb"; see SimilarityIndex) for each part of speech of
  // a word with several that was tagged at least once and whose prior share
  // of tagged uses is at least this.
  bool sense_rows = true;
  double min_sense_prior = 0.1;
};

Result<WordVectors> BuildWordNetVectors(const std::string& wordnet_dir, const WordNetVectorOptions& options);

// The default vectors: data/vectors/wordnet.bin under `data_dir` if present,
// else built from /usr/share/wordnet and cached there (best effort).
Result<WordVectors> LoadDefaultWordVectors(const std::string& data_dir);

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_WORDNET_VECTORS_H_
