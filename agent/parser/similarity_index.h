// A SimilarityIndex answers "which known words are nearest to this one" over
// a WordVectors table: among a candidate set (the lexicon's words) for
// borrowing entries, or over the whole vocabulary for display. Similarity is
// (1 + cos) / 2 in [0, 1], as in tsp. Shares the vectors; immutable, so
// concurrent queries are safe.
#ifndef GDA_AGENT_PARSER_SIMILARITY_INDEX_H_
#define GDA_AGENT_PARSER_SIMILARITY_INDEX_H_

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "agent/parser/word_vectors.h"

namespace gda::parser {

struct Neighbour {
  std::string word;
  float similarity;
};

class SimilarityIndex {
 public:
  SimilarityIndex(std::shared_ptr<const WordVectors> vectors, const std::vector<std::string>& candidates);

  // The k candidates nearest to `word` (never `word` itself), best first;
  // empty when `word` has no vector.
  std::vector<Neighbour> Nearest(std::string_view word, int k) const;
  // The k vocabulary words nearest to `word`, best first.
  std::vector<Neighbour> NearestInVocabulary(std::string_view word, int k) const;
  bool HasVector(std::string_view word) const { return vectors_->Find(word).has_value(); }
  size_t candidate_count() const { return candidates_.size(); }
  const WordVectors& vectors() const { return *vectors_; }

 private:
  std::vector<Neighbour> Search(size_t query, const std::vector<size_t>& pool, int k) const;

  std::shared_ptr<const WordVectors> vectors_;
  std::vector<size_t> candidates_;  // rows of candidate words that have vectors
  std::vector<size_t> all_;
};

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_SIMILARITY_INDEX_H_
