#include "agent/parser/wordnet_vectors.h"

#include <Eigen/Dense>
#include <Eigen/Sparse>
#include <cmath>
#include <fstream>
#include <random>
#include <sstream>
#include <unordered_map>
#include <unordered_set>

#include "agent/util/strings.h"

namespace gda::parser {

namespace {

struct Synset {
  std::vector<std::pair<char, int32_t>> pointers;  // (symbol class, synset index)
  std::vector<int32_t> gloss;                      // ids of content words of the gloss
};

// Pointer classes kept, with the weight a neighbour synset gets.
char PointerClass(const std::string& sym) {
  if (sym == "@" || sym == "@i") return 'h';  // hypernym
  if (sym == "&") return 's';                 // similar to
  if (sym == "!") return 'a';                 // antonym
  if (sym == "$") return 'g';                 // verb group
  if (sym == "=") return 't';                 // attribute
  if (sym == "^") return 'e';                 // also see
  return 0;
}

// WordNet's files and the part-of-speech letter their pointers use ("adj"
// and "adv" must not share one: offsets are per file).
constexpr std::pair<const char*, char> kFiles[] = {{"noun", 'n'}, {"verb", 'v'}, {"adj", 'a'}, {"adv", 'r'}};

const char* FileName(char pos) {
  for (const auto& [file, p] : kFiles) {
    if (p == pos) return file;
  }
  return "?";
}

class WordNet {
 public:
  Status Load(const std::string& dir) {
    for (const auto& [file, pos] : kFiles) GDA_RETURN_IF_ERROR(LoadData(dir + "/data." + file, pos));
    for (auto& [key, raw] : raw_pointers_) {
      for (auto& [cls, target] : raw) {
        auto it = index_.find(target);
        if (it != index_.end()) synsets_[index_[key]].pointers.emplace_back(cls, it->second);
      }
    }
    raw_pointers_.clear();
    for (const auto& [file, pos] : kFiles) GDA_RETURN_IF_ERROR(LoadIndex(dir + "/index." + file, pos));
    LoadTagCounts(dir + "/cntlist.rev");
    return Status::Ok();
  }

  // How often each part of speech of a lemma was tagged in the SemCor
  // corpora (cntlist.rev; optional: without it every count is 0).
  std::unordered_map<std::string, std::unordered_map<char, int>> tag_counts_;

  std::vector<Synset> synsets_;
  // lemma -> senses by rank, per part of speech; tagged marks frequency data.
  struct Senses {
    std::vector<int32_t> synsets;
    bool tagged = false;
    char pos = 0;
  };
  std::unordered_map<std::string, std::vector<Senses>> lemmas_;

 private:
  static uint64_t Key(char file, uint64_t offset) { return (static_cast<uint64_t>(file) << 40) | offset; }
  static char FileOf(char pos) { return pos == 's' ? 'a' : pos; }

  Status LoadData(const std::string& path, char file) {
    std::ifstream in(path);
    if (!in) return Status::IoError("cannot open WordNet file " + path);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == ' ') continue;  // license header
      size_t bar = line.find(" | ");
      std::istringstream ss(line.substr(0, bar));
      uint64_t offset;
      std::string lex_filenum, ss_type, w_cnt_hex;
      ss >> offset >> lex_filenum >> ss_type >> w_cnt_hex;
      int w_cnt = static_cast<int>(std::strtol(w_cnt_hex.c_str(), nullptr, 16));
      for (int i = 0; i < w_cnt; ++i) {
        std::string word, lex_id;
        ss >> word >> lex_id;
      }
      int p_cnt = 0;
      ss >> p_cnt;
      uint64_t key = Key(file, offset);
      index_[key] = static_cast<int32_t>(synsets_.size());
      synsets_.emplace_back();
      if (bar != std::string::npos) AddGloss(line.substr(bar + 3), &synsets_.back());
      auto& raw = raw_pointers_[key];
      for (int i = 0; i < p_cnt; ++i) {
        std::string sym, pos, st;
        uint64_t target;
        ss >> sym >> target >> pos >> st;
        char cls = PointerClass(sym);
        if (cls && !pos.empty()) raw.emplace_back(cls, Key(FileOf(pos[0]), target));
      }
    }
    return Status::Ok();
  }

  Status LoadIndex(const std::string& path, char file) {
    std::ifstream in(path);
    if (!in) return Status::IoError("cannot open WordNet file " + path);
    std::string line;
    while (std::getline(in, line)) {
      if (line.empty() || line[0] == ' ') continue;
      std::istringstream ss(line);
      std::string lemma, pos;
      int synset_cnt = 0, p_cnt = 0, sense_cnt = 0, tagsense_cnt = 0;
      ss >> lemma >> pos >> synset_cnt >> p_cnt;
      for (int i = 0; i < p_cnt; ++i) {
        std::string sym;
        ss >> sym;
      }
      ss >> sense_cnt >> tagsense_cnt;
      Senses s;
      s.tagged = tagsense_cnt > 0;
      s.pos = file;
      for (int i = 0; i < synset_cnt; ++i) {
        uint64_t offset;
        if (!(ss >> offset)) break;
        auto it = index_.find(Key(file, offset));
        if (it != index_.end()) s.synsets.push_back(it->second);
      }
      if (!s.synsets.empty()) lemmas_[lemma].push_back(std::move(s));
    }
    return Status::Ok();
  }

  void LoadTagCounts(const std::string& path) {
    std::ifstream in(path);
    std::string key;
    int sense_number = 0, count = 0;
    // "head%2:38:00:: 1 29": lemma, '%', ss_type (1 n, 2 v, 3 a, 4 r, 5 s).
    while (in >> key >> sense_number >> count) {
      size_t pct = key.find('%');
      if (pct == std::string::npos || pct + 1 >= key.size()) continue;
      static const char kPos[] = {0, 'n', 'v', 'a', 'r', 'a'};
      int t = key[pct + 1] - '0';
      if (t < 1 || t > 5) continue;
      tag_counts_[key.substr(0, pct)][kPos[t]] += count;
    }
  }

  void AddGloss(const std::string& gloss, Synset* s) {
    std::string word;
    // Definitions only: example sentences (in quotes) name too much.
    std::string def = gloss.substr(0, gloss.find('"'));
    for (size_t i = 0; i <= def.size(); ++i) {
      char c = i < def.size() ? def[i] : ' ';
      if (c >= 'a' && c <= 'z') {
        word += c;
        continue;
      }
      if (c >= 'A' && c <= 'Z') {
        word += static_cast<char>(c - 'A' + 'a');
        continue;
      }
      if (word.size() >= 3) {
        auto [it, inserted] = gloss_words_.emplace(word, static_cast<int32_t>(gloss_words_.size()));
        s->gloss.push_back(it->second);
      }
      word.clear();
    }
  }

 public:
  std::unordered_map<std::string, int32_t> gloss_words_;

 private:
  std::unordered_map<uint64_t, int32_t> index_;
  std::unordered_map<uint64_t, std::vector<std::pair<char, uint64_t>>> raw_pointers_;
};

constexpr float kRankDecay = 0.8f;    // the r-th sense of a word weighs r^-kRankDecay
constexpr float kGlossWeight = 0.3f;  // a gloss word against the synset itself

bool IsPlainWord(const std::string& w) {
  if (w.empty()) return false;
  for (char c : w) {
    if (c < 'a' || c > 'z') return false;
  }
  return true;
}

}  // namespace

Result<WordVectors> BuildWordNetVectors(const std::string& dir, const WordNetVectorOptions& options) {
  WordNet wn;
  GDA_RETURN_IF_ERROR(wn.Load(dir));
  std::unordered_set<std::string> extra(options.extra_words.begin(), options.extra_words.end());
  std::vector<std::string> vocab;
  for (const auto& [lemma, senses] : wn.lemmas_) {
    if (!IsPlainWord(lemma)) continue;
    bool keep = extra.count(lemma) > 0;
    for (const auto& s : senses) keep |= s.tagged || s.pos == 'v' || s.pos == 'a';
    if (keep) vocab.push_back(lemma);
  }
  // Most frequent first, as word2vec files are: by SemCor tag count, then by
  // number of senses (which follows frequency), then alphabetically.
  std::unordered_map<std::string, std::pair<int, int>> commonness;
  for (const std::string& w : vocab) {
    int tags = 0, senses = 0;
    for (const auto& [pos, c] : wn.tag_counts_[w]) tags += c;
    for (const auto& s : wn.lemmas_[w]) senses += static_cast<int>(s.synsets.size());
    commonness[w] = {tags, senses};
  }
  std::sort(vocab.begin(), vocab.end(), [&](const std::string& a, const std::string& b) {
    const auto &ca = commonness[a], &cb = commonness[b];
    return ca != cb ? ca > cb : a < b;
  });
  if (vocab.empty()) return Status::Corruption(dir + ": no WordNet lemmas found");

  // Sparse profiles: rows are words, then the sense rows of words with more
  // than one common part of speech; columns are synsets, then gloss words.
  const int64_t gloss_base = static_cast<int64_t>(wn.synsets_.size());
  const int64_t n_cols = gloss_base + static_cast<int64_t>(wn.gloss_words_.size());
  using Profile = std::unordered_map<int64_t, float>;
  auto add_senses = [&](const WordNet::Senses& senses, float pos_weight, Profile* row) {
    // Earlier (more frequent) senses weigh more.
    for (size_t r = 0; r < senses.synsets.size(); ++r) {
      float ws = pos_weight / std::pow(static_cast<float>(r + 1), kRankDecay);
      int32_t s = senses.synsets[r];
      (*row)[s] += ws;
      // Gloss words, in columns after the synsets, carry relatedness that
      // the pointer graph misses ("tall" and "long" share "great").
      for (int32_t g : wn.synsets_[s].gloss) (*row)[gloss_base + g] += ws * kGlossWeight;
      for (const auto& [cls, t] : wn.synsets_[s].pointers) {
        float f = cls == 'h' ? 0.6f : cls == 's' ? 0.8f : cls == 'g' ? 0.8f : cls == 'a' ? 0.5f : 0.4f;
        (*row)[t] += ws * f;
        if (cls == 'h' || cls == 's') {
          for (const auto& [cls2, t2] : wn.synsets_[t].pointers) {
            if (cls2 == 'h') (*row)[t2] += ws * f * 0.4f;
          }
        }
      }
    }
  };
  std::vector<Profile> rows(vocab.size());
  std::vector<std::string> names = vocab;
  std::vector<float> lengths(vocab.size(), 1.0f);
  std::vector<int> df(static_cast<size_t>(n_cols), 0);
  for (size_t w = 0; w < vocab.size(); ++w) {
    const auto& all_senses = wn.lemmas_[vocab[w]];
    size_t total = 0;
    for (const auto& senses : all_senses) total += senses.synsets.size();
    // A part of speech weighs by its share of the word's senses ("take" is
    // mostly a verb).
    for (const auto& senses : all_senses) {
      add_senses(senses, static_cast<float>(senses.synsets.size()) / static_cast<float>(total), &rows[w]);
    }
    for (const auto& [col, v] : rows[w]) ++df[static_cast<size_t>(col)];
  }
  if (options.sense_rows) {
    for (size_t w = 0; w < vocab.size(); ++w) {
      const auto& all_senses = wn.lemmas_[vocab[w]];
      if (all_senses.size() < 2) continue;
      // Prior of a part of speech: its share of the word's tagged uses,
      // smoothed by one use spread over the parts by their sense counts (a
      // word seen four times as a verb is not a noun one time in six).
      const auto& counts = wn.tag_counts_[vocab[w]];
      auto count_of = [&](char pos) {
        auto it = counts.find(pos);
        return it == counts.end() ? 0.0 : static_cast<double>(it->second);
      };
      double sum = 1.0, senses_total = 0;
      for (const auto& senses : all_senses) {
        sum += count_of(senses.pos);
        senses_total += static_cast<double>(senses.synsets.size());
      }
      for (const auto& senses : all_senses) {
        double prior = (count_of(senses.pos) + static_cast<double>(senses.synsets.size()) / senses_total) / sum;
        // Only parts SemCor saw: WordNet lists "peach" as a verb, nobody uses it.
        if (count_of(senses.pos) < 1 || prior < options.min_sense_prior) continue;
        Profile p;
        add_senses(senses, 1.0f, &p);
        rows.push_back(std::move(p));
        names.push_back(vocab[w] + "|" + FileName(senses.pos));
        lengths.push_back(static_cast<float>(prior));
      }
    }
  }
  const double n_words = static_cast<double>(vocab.size());
  std::vector<Eigen::Triplet<float>> triplets;
  for (size_t w = 0; w < rows.size(); ++w) {
    double norm = 0;
    for (auto& [col, v] : rows[w]) {
      v *= static_cast<float>(std::log(1.0 + n_words / std::max(1, df[static_cast<size_t>(col)])));
      norm += static_cast<double>(v) * v;
    }
    float inv = norm > 0 ? static_cast<float>(1.0 / std::sqrt(norm)) : 0.0f;
    for (const auto& [col, v] : rows[w]) triplets.emplace_back(static_cast<int>(w), static_cast<int>(col), v * inv);
  }
  // Sense rows are fitted with the words: projecting them into the words'
  // components afterwards placed them worse.
  Eigen::SparseMatrix<float> x(static_cast<Eigen::Index>(rows.size()), static_cast<Eigen::Index>(n_cols));
  x.setFromTriplets(triplets.begin(), triplets.end());

  // Randomized SVD (Halko et al. 2011): range of X by X * Omega with power
  // iterations, then the exact SVD of the small projected matrix.
  const int k = options.dim + 8;
  std::mt19937_64 rng(options.seed);
  std::normal_distribution<float> normal(0.0f, 1.0f);
  Eigen::MatrixXf omega(x.cols(), k);
  for (Eigen::Index i = 0; i < omega.size(); ++i) omega.data()[i] = normal(rng);
  Eigen::MatrixXf y = x * omega;
  for (int it = 0; it < options.power_iterations; ++it) {
    Eigen::HouseholderQR<Eigen::MatrixXf> qr(y);
    Eigen::MatrixXf q = qr.householderQ() * Eigen::MatrixXf::Identity(y.rows(), k);
    Eigen::MatrixXf z = x.transpose() * q;
    y = x * z;
  }
  Eigen::HouseholderQR<Eigen::MatrixXf> qr(y);
  Eigen::MatrixXf q = qr.householderQ() * Eigen::MatrixXf::Identity(y.rows(), k);
  Eigen::MatrixXf bt = x.transpose() * q;  // B^T, (cols x k)
  Eigen::MatrixXf small = bt.transpose() * bt;  // B B^T, k x k
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXf> eig(small);
  // Eigenvalues ascending: the last `dim` columns are the top components.
  Eigen::MatrixXf ub = eig.eigenvectors().rightCols(options.dim);
  Eigen::VectorXf sigma = eig.eigenvalues().tail(options.dim).cwiseMax(0.0f).cwiseSqrt();
  Eigen::MatrixXf emb = q * ub * sigma.asDiagonal();

  // Rows are unit length but for sense rows, whose length is their prior.
  std::vector<std::vector<float>> out_rows(rows.size(), std::vector<float>(static_cast<size_t>(options.dim)));
  for (size_t w = 0; w < rows.size(); ++w) {
    float norm = emb.row(static_cast<Eigen::Index>(w)).norm();
    float scale = norm > 0 ? lengths[w] / norm : 0.0f;
    for (int d = 0; d < options.dim; ++d) {
      out_rows[w][static_cast<size_t>(d)] = scale * emb(static_cast<Eigen::Index>(w), options.dim - 1 - d);
    }
  }
  return WordVectors::FromRows(std::move(names), out_rows);
}

Result<WordVectors> LoadDefaultWordVectors(const std::string& data_dir) {
  std::string path = data_dir + "/vectors/wordnet.bin";
  if (std::ifstream(path).good()) return WordVectors::LoadWord2VecBinary(path);
  Result<WordVectors> built = BuildWordNetVectors("/usr/share/wordnet", WordNetVectorOptions());
  if (!built.ok()) return built.status();
  (void)built->SaveWord2VecBinary(path);  // a cache: failing to write it is not an error
  return built;
}

}  // namespace gda::parser
