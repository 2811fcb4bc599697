// WordVectors is a table of dense word embeddings, unit-normalised on load so
// cosine similarity is a dot product. Reads the word2vec binary format
// (GoogleNews-vectors-negative300.bin), the word2vec text format and
// GloVe/fastText .vec text (with or without the "count dim" header). Owns its
// data; immutable after loading, so concurrent reads are safe.
#ifndef GDA_AGENT_PARSER_WORD_VECTORS_H_
#define GDA_AGENT_PARSER_WORD_VECTORS_H_

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "agent/util/status.h"

namespace gda::parser {

class WordVectors {
 public:
  WordVectors() = default;
  // From rows of equal length; rows are normalised. Empty or duplicate words
  // are an InvalidArgument error.
  static Result<WordVectors> FromRows(std::vector<std::string> words, const std::vector<std::vector<float>>& rows);

  // max_words > 0 keeps only the first max_words (files are frequency-sorted).
  static Result<WordVectors> LoadWord2VecBinary(const std::string& path, size_t max_words = 0);
  static Result<WordVectors> LoadText(const std::string& path, size_t max_words = 0);
  // Picks the reader: ".bin" is word2vec binary, anything else text.
  static Result<WordVectors> Load(const std::string& path, size_t max_words = 0);

  Status SaveWord2VecBinary(const std::string& path) const;
  Status SaveText(const std::string& path) const;

  size_t size() const { return words_.size(); }
  int dim() const { return dim_; }
  const std::string& word(size_t i) const { return words_[i]; }
  std::optional<size_t> Find(std::string_view word) const;
  const float* Row(size_t i) const { return data_.data() + i * static_cast<size_t>(dim_); }
  // The row's length before normalisation (sense rows carry their prior in it;
  // see SimilarityIndex).
  float Length(size_t i) const { return lengths_[i]; }
  float Cosine(size_t a, size_t b) const;

 private:
  Status AddRow(std::string word, const float* v);
  // Room for `words` rows of dim_ floats.
  void Reserve(size_t words);

  int dim_ = 0;
  std::vector<std::string> words_;
  std::vector<float> data_;
  std::vector<float> lengths_;
  std::unordered_map<std::string, size_t> index_;
};

}  // namespace gda::parser

#endif  // GDA_AGENT_PARSER_WORD_VECTORS_H_
