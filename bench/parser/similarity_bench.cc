// Prints how well the word vectors place synonyms: for each (query, expected)
// pair of a list, the expected word's rank among the query's neighbours over
// the whole vocabulary, and among the lexicon's words when it is one, then
// hit@10 and mean reciprocal rank per group of pairs.
// Usage: gda_similarity_bench [--vectors FILE] [--pairs FILE] [--verbose]
// (defaults: the built-in WordNet vectors, bench/parser/similar_pairs.tsv).
#include <cstdio>
#include <cstring>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include "agent/parser/parser_model.h"
#include "agent/parser/similarity_index.h"
#include "agent/parser/wordnet_vectors.h"
#include "agent/util/strings.h"

namespace {

using gda::parser::Neighbour;
using gda::parser::SimilarityIndex;

constexpr int kMaxRank = 1000;

int RankOf(const std::vector<Neighbour>& list, const std::string& word) {
  for (size_t i = 0; i < list.size(); ++i) {
    if (list[i].word == word) return static_cast<int>(i) + 1;
  }
  return 0;  // beyond the list
}

struct Tally {
  int pairs = 0, hits = 0;
  double rr = 0;
  void Add(int rank) {
    ++pairs;
    hits += rank > 0 && rank <= 10;
    rr += rank > 0 ? 1.0 / rank : 0.0;
  }
};

}  // namespace

int main(int argc, char** argv) {
  std::string vectors_path, pairs_path = GDA_SOURCE_DIR "/bench/parser/similar_pairs.tsv";
  bool verbose = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--vectors") && i + 1 < argc) vectors_path = argv[++i];
    else if (!std::strcmp(argv[i], "--pairs") && i + 1 < argc) pairs_path = argv[++i];
    else if (!std::strcmp(argv[i], "--verbose")) verbose = true;
    else {
      std::fprintf(stderr, "usage: gda_similarity_bench [--vectors FILE] [--pairs FILE] [--verbose]\n");
      return 2;
    }
  }
  auto v = vectors_path.empty() ? gda::parser::LoadDefaultWordVectors(GDA_SOURCE_DIR "/data")
                                : gda::parser::WordVectors::Load(vectors_path);
  auto model = gda::parser::ParserModel::LoadSeed(GDA_SOURCE_DIR "/data");
  if (!v.ok() || !model.ok()) {
    std::fprintf(stderr, "gda_similarity_bench: %s\n", (!v.ok() ? v.status() : model.status()).message().c_str());
    return 1;
  }
  std::vector<std::string> lexicon_words = model->lexicon->BorrowableWords();
  SimilarityIndex index(std::make_shared<gda::parser::WordVectors>(std::move(*v)), lexicon_words);
  std::ifstream in(pairs_path);
  if (!in) {
    std::fprintf(stderr, "gda_similarity_bench: cannot open %s\n", pairs_path.c_str());
    return 1;
  }
  std::map<std::string, Tally> vocab_tally, lexicon_tally;
  std::string line;
  std::printf("%-10s %-10s %-8s %10s %12s\n", "query", "expected", "group", "vocab rank", "lexicon rank");
  while (std::getline(in, line)) {
    if (line.empty() || line[0] == '#') continue;
    std::vector<std::string> f = gda::Split(line, '\t');
    if (f.size() < 3) continue;
    const std::string &query = f[0], &expected = f[1], &group = f[2];
    if (!index.HasVector(query) || !index.HasVector(expected)) {
      std::printf("%-10s %-10s %-8s %10s\n", query.c_str(), expected.c_str(), group.c_str(), "no vector");
      vocab_tally[group].Add(0);
      continue;
    }
    int vocab_rank = RankOf(index.NearestInVocabulary(query, kMaxRank), expected);
    vocab_tally[group].Add(vocab_rank);
    std::string lexicon_rank = "-";
    if (model->lexicon->EntriesStartingWith(expected) != nullptr) {
      int r = RankOf(index.Nearest(query, kMaxRank), expected);
      lexicon_tally[group].Add(r);
      lexicon_rank = r > 0 ? std::to_string(r) : ">" + std::to_string(kMaxRank);
    }
    std::string vr = vocab_rank > 0 ? std::to_string(vocab_rank) : ">" + std::to_string(kMaxRank);
    if (verbose || vocab_rank == 0 || vocab_rank > 10) {
      std::printf("%-10s %-10s %-8s %10s %12s\n", query.c_str(), expected.c_str(), group.c_str(), vr.c_str(),
                  lexicon_rank.c_str());
    }
  }
  for (const auto& [group, t] : vocab_tally) {
    std::printf("%s: %d pairs, vocabulary hit@10 %d/%d, MRR %.3f", group.c_str(), t.pairs, t.hits, t.pairs,
                t.pairs ? t.rr / t.pairs : 0.0);
    if (auto it = lexicon_tally.find(group); it != lexicon_tally.end()) {
      std::printf("; lexicon hit@10 %d/%d, MRR %.3f", it->second.hits, it->second.pairs,
                  it->second.pairs ? it->second.rr / it->second.pairs : 0.0);
    }
    std::printf("\n");
  }
  return 0;
}
