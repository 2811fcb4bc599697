// A SimilarityIndex answers "which known words are nearest to this one" over
// a WordVectors table: among a candidate set (the lexicon's words) for
// borrowing entries, or over the whole vocabulary for display. Similarity is
// (1 + score) / 2 in [0, 1], as in tsp, where the score is a cosine. Shares
// the vectors; immutable, so concurrent queries are safe.
//
// Senses. A table may hold, beside a word's row, rows for its common parts
// of speech, named "word|noun", "word|verb", "word|adj" or "word|adv", whose
// length is that part's prior share of the word's uses (the WordNet vectors
// have them). Two words then score the best cosine over their pairs of rows:
// "head", mostly a noun near "top" and "center", also meets "go" through
// "head|verb", and the parser's context decides which entries fit.
// Vocabulary lists, read by people, rank as a reader would: a rarer part of
// speech and a rarer word need more similarity, kPriorWeight * (ln prior_a +
// ln prior_b) + kFrequencyWeight * -ln(1 + the word's rank in the table's
// frequency order), so "tiny" lists "small" before "bantam".
// Tables without sense rows (GoogleNews, GloVe) score by plain cosine.
#ifndef GDA_AGENT_PARSER_SIMILARITY_INDEX_H_
#define GDA_AGENT_PARSER_SIMILARITY_INDEX_H_

#include <memory>
#include <mutex>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "agent/parser/word_vectors.h"

namespace gda::parser {

struct Neighbour {
  std::string word;
  float similarity;
  // The part of speech ("n", "v", "a", "r") through which the two words met
  // (the query's sense row, else this word's), or empty when their
  // whole-word rows matched best.
  std::string sense;
};

class SimilarityIndex {
 public:
  static constexpr float kPriorWeight = 0.06f;
  static constexpr float kFrequencyWeight = 0.03f;

  SimilarityIndex(std::shared_ptr<const WordVectors> vectors, const std::vector<std::string>& candidates);

  // The k candidates nearest to `word` (never `word` itself), best first;
  // empty when `word` has no vector.
  std::vector<Neighbour> Nearest(std::string_view word, int k) const;
  // The k candidates nearest to `word` as a whole and, beside them, the k
  // nearest through each of its sense rows, best first: what an unknown word
  // borrows from, so "head" lends "go" (through "head|verb") though eight
  // nouns are nearer to it as a whole. Remembered per (word, k): the search
  // scans every candidate, and a dialog parses the same unknown words again.
  std::vector<Neighbour> NearestPerSense(std::string_view word, int k) const;
  // The k vocabulary words nearest to `word`, best first.
  std::vector<Neighbour> NearestInVocabulary(std::string_view word, int k) const;
  bool HasVector(std::string_view word) const { return vectors_->Find(word).has_value(); }
  size_t candidate_count() const { return candidates_.size(); }
  const WordVectors& vectors() const { return *vectors_; }
  std::shared_ptr<const WordVectors> shared_vectors() const { return vectors_; }

 private:
  struct Row {
    size_t row;
    float log_prior;  // 0 for a whole-word row
    std::string_view sense;  // empty for a whole-word row
  };
  // By row: ln(1 + rank) of each whole word in the table's (frequency) order.
  std::vector<float> log_rank_;
  std::vector<Row> RowsOf(size_t word_row) const;
  std::vector<Neighbour> Search(size_t query, const std::vector<Row>& query_rows, const std::vector<size_t>& pool,
                                int k, bool for_display) const;

  std::shared_ptr<const WordVectors> vectors_;
  std::vector<size_t> candidates_;  // rows of candidate words that have vectors
  std::vector<size_t> all_;         // rows of whole words
  std::unordered_map<size_t, std::vector<Row>> sense_rows_;  // by whole-word row

  static constexpr size_t kRememberedWords = 4096;  // then forgotten all at once
  std::vector<Neighbour> SearchPerSense(size_t query, int k) const;
  mutable std::mutex remembered_mu_;
  mutable std::unordered_map<std::string, std::vector<Neighbour>> remembered_;  // "k word" -> NearestPerSense
};

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_SIMILARITY_INDEX_H_
