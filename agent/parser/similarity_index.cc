#include "agent/parser/similarity_index.h"

#include <algorithm>

namespace gda::parser {

SimilarityIndex::SimilarityIndex(std::shared_ptr<const WordVectors> vectors, const std::vector<std::string>& candidates)
    : vectors_(std::move(vectors)) {
  for (const std::string& w : candidates) {
    if (auto row = vectors_->Find(w)) candidates_.push_back(*row);
  }
  all_.resize(vectors_->size());
  for (size_t i = 0; i < all_.size(); ++i) all_[i] = i;
  std::sort(candidates_.begin(), candidates_.end());
  candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
}

std::vector<Neighbour> SimilarityIndex::Search(size_t query, const std::vector<size_t>& pool, int k) const {
  std::vector<std::pair<float, size_t>> scored;
  scored.reserve(pool.size());
  for (size_t row : pool) {
    if (row == query) continue;
    scored.emplace_back(vectors_->Cosine(query, row), row);
  }
  size_t keep = std::min(scored.size(), static_cast<size_t>(std::max(0, k)));
  std::partial_sort(scored.begin(), scored.begin() + static_cast<long>(keep), scored.end(),
                    [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
  std::vector<Neighbour> out;
  for (size_t i = 0; i < keep; ++i) {
    out.push_back(Neighbour{vectors_->word(scored[i].second), (1.0f + scored[i].first) / 2.0f});
  }
  return out;
}

std::vector<Neighbour> SimilarityIndex::Nearest(std::string_view word, int k) const {
  auto q = vectors_->Find(word);
  if (!q) return {};
  return Search(*q, candidates_, k);
}

std::vector<Neighbour> SimilarityIndex::NearestInVocabulary(std::string_view word, int k) const {
  auto q = vectors_->Find(word);
  if (!q) return {};
  return Search(*q, all_, k);
}

}  // namespace gda::parser
