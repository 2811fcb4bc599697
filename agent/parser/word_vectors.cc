#include "agent/parser/word_vectors.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "agent/util/strings.h"

namespace gda::parser {

namespace {
constexpr int kMaxDim = 4096;
}

Status WordVectors::AddRow(std::string word, const float* v) {
  if (word.empty()) return Status::InvalidArgument("empty word");
  if (index_.count(word)) return Status::Ok();  // keep the first (most frequent) occurrence
  double norm = 0;
  for (int k = 0; k < dim_; ++k) norm += static_cast<double>(v[k]) * v[k];
  float scale = norm > 0 ? static_cast<float>(1.0 / std::sqrt(norm)) : 0.0f;
  for (int k = 0; k < dim_; ++k) {
    float x = v[k] * scale;
    data_.push_back(std::isfinite(x) ? x : 0.0f);
  }
  lengths_.push_back(std::isfinite(norm) ? static_cast<float>(std::sqrt(norm)) : 0.0f);
  index_.emplace(word, words_.size());
  words_.push_back(std::move(word));
  return Status::Ok();
}

void WordVectors::Reserve(size_t words) {
  // Without it, loading the 39k WordNet rows spent as long growing data_ as reading them.
  data_.reserve(words * static_cast<size_t>(dim_));
  lengths_.reserve(words);
  words_.reserve(words);
  index_.reserve(words);
}

Result<WordVectors> WordVectors::FromRows(std::vector<std::string> words, const std::vector<std::vector<float>>& rows) {
  WordVectors wv;
  if (words.size() != rows.size()) return Status::InvalidArgument("words and rows differ in count");
  if (rows.empty()) return wv;
  wv.dim_ = static_cast<int>(rows[0].size());
  wv.Reserve(rows.size());
  for (size_t i = 0; i < rows.size(); ++i) {
    if (static_cast<int>(rows[i].size()) != wv.dim_) return Status::InvalidArgument("rows differ in length");
    if (words[i].empty() || wv.index_.count(words[i])) {
      return Status::InvalidArgument("empty or duplicate word '" + words[i] + "'");
    }
    GDA_RETURN_IF_ERROR(wv.AddRow(std::move(words[i]), rows[i].data()));
  }
  return wv;
}

Result<WordVectors> WordVectors::LoadWord2VecBinary(const std::string& path, size_t max_words) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError("cannot open vectors file " + path);
  std::string header;
  std::getline(in, header);
  std::istringstream hs(header);
  long long count = 0, dim = 0;
  if (!(hs >> count >> dim) || count < 0 || dim <= 0 || dim > kMaxDim) {
    return Status::Corruption(path + ":1: expected a 'count dim' header in word2vec binary format");
  }
  WordVectors wv;
  wv.dim_ = static_cast<int>(dim);
  size_t n = static_cast<size_t>(count);
  if (max_words > 0 && max_words < n) n = max_words;
  // A corrupt count must not reserve more rows than the file could hold.
  std::error_code ec;
  const uintmax_t bytes = std::filesystem::file_size(path, ec);
  wv.Reserve(ec ? 0 : std::min<uintmax_t>(n, bytes / (static_cast<uintmax_t>(dim) * sizeof(float) + 2)));
  std::vector<float> row(static_cast<size_t>(dim));
  for (size_t i = 0; i < n; ++i) {
    std::string word;
    char c;
    while (in.get(c) && (c == '\n' || c == ' ')) {
    }
    if (!in) return Status::Corruption(path + ": truncated at word " + std::to_string(i));
    do {
      if (c == ' ') break;
      word += c;
      if (word.size() > 1000) return Status::Corruption(path + ": word " + std::to_string(i) + " too long");
    } while (in.get(c));
    in.read(reinterpret_cast<char*>(row.data()), static_cast<std::streamsize>(row.size() * sizeof(float)));
    if (!in) return Status::Corruption(path + ": truncated vector for '" + word + "'");
    GDA_RETURN_IF_ERROR(wv.AddRow(std::move(word), row.data()));
  }
  return wv;
}

Result<WordVectors> WordVectors::LoadText(const std::string& path, size_t max_words) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError("cannot open vectors file " + path);
  WordVectors wv;
  std::string line;
  int line_no = 0;
  std::vector<float> row;
  while (std::getline(in, line)) {
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    std::vector<std::string> parts;
    for (std::string& p : Split(line, ' ')) {
      if (!p.empty()) parts.push_back(std::move(p));
    }
    if (parts.empty()) continue;
    // word2vec text and fastText .vec start with "count dim"; GloVe does not.
    if (line_no == 1 && parts.size() == 2 && ParseInt(parts[0]) && ParseInt(parts[1])) continue;
    if (wv.dim_ == 0) {
      wv.dim_ = static_cast<int>(parts.size()) - 1;
      if (wv.dim_ <= 0 || wv.dim_ > kMaxDim) return Status::AtLine(path, line_no, "expected 'word v1 v2 ...'");
    }
    if (static_cast<int>(parts.size()) - 1 != wv.dim_) {
      return Status::AtLine(path, line_no,
                            "expected " + std::to_string(wv.dim_) + " numbers, got " +
                                std::to_string(parts.size() - 1));
    }
    row.assign(static_cast<size_t>(wv.dim_), 0.0f);
    for (int k = 0; k < wv.dim_; ++k) {
      auto v = ParseDouble(parts[k + 1]);
      if (!v) return Status::AtLine(path, line_no, "not a number: '" + parts[k + 1] + "'");
      row[k] = static_cast<float>(*v);
    }
    GDA_RETURN_IF_ERROR(wv.AddRow(parts[0], row.data()));
    if (max_words > 0 && wv.size() >= max_words) break;
  }
  return wv;
}

Result<WordVectors> WordVectors::Load(const std::string& path, size_t max_words) {
  if (path.size() >= 4 && path.compare(path.size() - 4, 4, ".bin") == 0) return LoadWord2VecBinary(path, max_words);
  return LoadText(path, max_words);
}

Status WordVectors::SaveWord2VecBinary(const std::string& path) const {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Status::IoError("cannot write " + path);
  out << words_.size() << " " << dim_ << "\n";
  std::vector<float> row(static_cast<size_t>(dim_));
  for (size_t i = 0; i < words_.size(); ++i) {
    out << words_[i] << ' ';
    for (int k = 0; k < dim_; ++k) row[static_cast<size_t>(k)] = Row(i)[k] * lengths_[i];
    out.write(reinterpret_cast<const char*>(row.data()), static_cast<std::streamsize>(dim_ * sizeof(float)));
    out << '\n';
  }
  return out ? Status::Ok() : Status::IoError("write failed: " + path);
}

Status WordVectors::SaveText(const std::string& path) const {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Status::IoError("cannot write " + path);
  out << words_.size() << " " << dim_ << "\n";
  char buf[32];
  for (size_t i = 0; i < words_.size(); ++i) {
    out << words_[i];
    for (int k = 0; k < dim_; ++k) {
      std::snprintf(buf, sizeof(buf), " %.5g", Row(i)[k] * lengths_[i]);
      out << buf;
    }
    out << '\n';
  }
  return out ? Status::Ok() : Status::IoError("write failed: " + path);
}

std::optional<size_t> WordVectors::Find(std::string_view word) const {
  auto it = index_.find(std::string(word));
  if (it == index_.end()) return std::nullopt;
  return it->second;
}

float WordVectors::Cosine(size_t a, size_t b) const {
  const float* x = Row(a);
  const float* y = Row(b);
  float s = 0;
  for (int k = 0; k < dim_; ++k) s += x[k] * y[k];
  return s;
}

}  // namespace gda::parser
