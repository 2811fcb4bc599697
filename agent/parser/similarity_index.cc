#include "agent/parser/similarity_index.h"

#include <algorithm>
#include <cmath>

namespace gda::parser {

namespace {

// "head|verb.motion" -> ("head", "verb.motion"); a plain word -> ("", "").
std::pair<std::string_view, std::string_view> SplitSenseRow(std::string_view w) {
  size_t bar = w.rfind('|');
  if (bar == std::string_view::npos || bar == 0 || bar + 1 == w.size()) return {};
  return {w.substr(0, bar), w.substr(bar + 1)};
}

}  // namespace

SimilarityIndex::SimilarityIndex(std::shared_ptr<const WordVectors> vectors, const std::vector<std::string>& candidates)
    : vectors_(std::move(vectors)) {
  log_rank_.assign(vectors_->size(), 0.0f);
  for (size_t i = 0; i < vectors_->size(); ++i) {
    auto [base, sense] = SplitSenseRow(vectors_->word(i));
    auto base_row = sense.empty() ? std::nullopt : vectors_->Find(base);
    if (!base_row) {
      log_rank_[i] = std::log(1.0f + static_cast<float>(all_.size()));
      all_.push_back(i);
      continue;
    }
    float prior = std::clamp(vectors_->Length(i), 1e-4f, 1.0f);
    sense_rows_[*base_row].push_back(Row{i, std::log(prior), sense});
  }
  for (const std::string& w : candidates) {
    if (auto row = vectors_->Find(w)) candidates_.push_back(*row);
  }
  std::sort(candidates_.begin(), candidates_.end());
  candidates_.erase(std::unique(candidates_.begin(), candidates_.end()), candidates_.end());
}

std::vector<SimilarityIndex::Row> SimilarityIndex::RowsOf(size_t word_row) const {
  std::vector<Row> rows{Row{word_row, 0.0f, {}}};
  if (auto it = sense_rows_.find(word_row); it != sense_rows_.end()) {
    rows.insert(rows.end(), it->second.begin(), it->second.end());
  }
  return rows;
}

std::vector<Neighbour> SimilarityIndex::Search(size_t query, const std::vector<Row>& query_rows,
                                               const std::vector<size_t>& pool, int k, bool for_display) const {
  struct Scored {
    float score;
    size_t row;
    std::string_view sense;
  };
  std::vector<Scored> scored;
  scored.reserve(pool.size());
  for (size_t word : pool) {
    if (word == query) continue;
    Scored best{-2.0f, word, {}};
    const float commonness = for_display ? -kFrequencyWeight * log_rank_[word] : 0.0f;
    // An unknown word may be meant in any of its senses (the parser's context
    // decides), but a lexicon word lends entries written for its usual ones.
    const float query_prior_weight = for_display ? kPriorWeight : 0.0f;
    auto consider = [&](const Row& other) {
      for (const Row& q : query_rows) {
        float s = vectors_->Cosine(q.row, other.row) + query_prior_weight * q.log_prior +
                  kPriorWeight * other.log_prior + commonness;
        if (s > best.score) best = Scored{s, word, q.sense.empty() ? other.sense : q.sense};
      }
    };
    consider(Row{word, 0.0f, {}});
    if (auto it = sense_rows_.find(word); it != sense_rows_.end()) {
      for (const Row& r : it->second) consider(r);
    }
    scored.push_back(best);
  }
  size_t keep = std::min(scored.size(), static_cast<size_t>(std::max(0, k)));
  std::partial_sort(scored.begin(), scored.begin() + static_cast<long>(keep), scored.end(),
                    [](const Scored& a, const Scored& b) {
                      return a.score != b.score ? a.score > b.score : a.row < b.row;
                    });
  std::vector<Neighbour> out;
  for (size_t i = 0; i < keep; ++i) {
    float sim = std::clamp((1.0f + scored[i].score) / 2.0f, 0.0f, 1.0f);
    out.push_back(Neighbour{vectors_->word(scored[i].row), sim, std::string(scored[i].sense)});
  }
  return out;
}

std::vector<Neighbour> SimilarityIndex::Nearest(std::string_view word, int k) const {
  auto q = vectors_->Find(word);
  if (!q) return {};
  return Search(*q, RowsOf(*q), candidates_, k, /*for_display=*/false);
}

std::vector<Neighbour> SimilarityIndex::NearestPerSense(std::string_view word, int k) const {
  auto q = vectors_->Find(word);
  if (!q) return {};
  std::string key = std::to_string(k) + " ";
  key += word;
  {
    std::lock_guard<std::mutex> lock(remembered_mu_);
    if (auto it = remembered_.find(key); it != remembered_.end()) return it->second;
  }
  std::vector<Neighbour> out = SearchPerSense(*q, k);
  std::lock_guard<std::mutex> lock(remembered_mu_);
  if (remembered_.size() >= kRememberedWords) remembered_.clear();  // a flood of odd words stays bounded
  remembered_.emplace(std::move(key), out);
  return out;
}

std::vector<Neighbour> SimilarityIndex::SearchPerSense(size_t query, int k) const {
  std::vector<Neighbour> out = Search(query, RowsOf(query), candidates_, k, /*for_display=*/false);
  if (auto it = sense_rows_.find(query); it != sense_rows_.end()) {
    for (const Row& sense : it->second) {
      for (Neighbour& n : Search(query, {sense}, candidates_, k, /*for_display=*/false)) {
        auto same = std::find_if(out.begin(), out.end(), [&](const Neighbour& o) { return o.word == n.word; });
        if (same == out.end()) out.push_back(std::move(n));
      }
    }
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Neighbour& a, const Neighbour& b) { return a.similarity > b.similarity; });
  return out;
}

std::vector<Neighbour> SimilarityIndex::NearestInVocabulary(std::string_view word, int k) const {
  auto q = vectors_->Find(word);
  if (!q) return {};
  return Search(*q, RowsOf(*q), all_, k, /*for_display=*/true);
}

}  // namespace gda::parser
