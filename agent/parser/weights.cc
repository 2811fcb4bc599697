#include "agent/parser/weights.h"

#include <algorithm>
#include <cstring>
#include <fstream>
#include <vector>

namespace gda::parser {

Weights Weights::WithPriors() {
  Weights w;
  w.Set(feature::kSkip, -1.0f);
  w.Set(feature::kSkipNumber, -10.0f);
  w.Set(feature::kBorrowPenalty, -4.0f);
  w.Set(feature::kBorrowRivals, -1.0f);
  w.Set(feature::RuleKey(Rule::kForwardCompose), -0.5f);
  w.Set(feature::RuleKey(Rule::kBackwardCompose), -0.5f);
  w.Set(feature::RuleKey(Rule::kTypeRaise), -0.3f);
  w.Set(feature::RuleKey(Rule::kMerge), -0.1f);
  return w;
}

double Weights::Dot(const FeatureVector& f) const {
  double s = 0;
  for (const Feature& x : f) s += Get(x.key) * x.value;
  return s;
}

void Weights::AddAt(uint64_t key, float delta) {
  w_[key] += delta;
  u_[key] += static_cast<double>(step_) * delta;
}

void Weights::Update(const FeatureVector& plus, const FeatureVector& minus, float rate) {
  for (const Feature& f : plus) AddAt(f.key, rate * f.value);
  for (const Feature& f : minus) AddAt(f.key, -rate * f.value);
}

Weights Weights::Averaged() const {
  // avg = w - u / step, the standard lazy form of the averaged perceptron.
  Weights out;
  for (const auto& [key, value] : w_) {
    auto it = u_.find(key);
    double u = it == u_.end() ? 0.0 : it->second;
    out.w_[key] = static_cast<float>(value - u / static_cast<double>(step_));
  }
  return out;
}

Status Weights::Save(const std::string& path) const {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (!out) return Status::IoError("cannot write weights file " + path);
  std::vector<std::pair<uint64_t, float>> sorted(w_.begin(), w_.end());
  std::sort(sorted.begin(), sorted.end());  // deterministic files
  out.write(kMagic, sizeof(kMagic));
  uint32_t version = kVersion;
  uint64_t count = sorted.size();
  out.write(reinterpret_cast<const char*>(&version), sizeof(version));
  out.write(reinterpret_cast<const char*>(&count), sizeof(count));
  for (const auto& [key, value] : sorted) {
    out.write(reinterpret_cast<const char*>(&key), sizeof(key));
    out.write(reinterpret_cast<const char*>(&value), sizeof(value));
  }
  return out ? Status::Ok() : Status::IoError("write failed: " + path);
}

Result<Weights> Weights::Load(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return Status::IoError("cannot open weights file " + path);
  char magic[8];
  uint32_t version = 0;
  uint64_t count = 0;
  in.read(magic, sizeof(magic));
  if (!in || std::memcmp(magic, kMagic, sizeof(magic)) != 0) {
    return Status::Corruption(path + ": not a gda parser weights file (bad magic)");
  }
  in.read(reinterpret_cast<char*>(&version), sizeof(version));
  if (!in) return Status::Corruption(path + ": truncated header");
  if (version > kVersion) {
    return Status::Unsupported(path + ": weights version " + std::to_string(version) +
                               " is newer than this gda (reads up to " + std::to_string(kVersion) + ")");
  }
  in.read(reinterpret_cast<char*>(&count), sizeof(count));
  if (!in || count > (1ULL << 28)) return Status::Corruption(path + ": bad entry count");
  Weights w;
  w.w_.reserve(count);
  for (uint64_t i = 0; i < count; ++i) {
    uint64_t key;
    float value;
    in.read(reinterpret_cast<char*>(&key), sizeof(key));
    in.read(reinterpret_cast<char*>(&value), sizeof(value));
    if (!in) return Status::Corruption(path + ": truncated at entry " + std::to_string(i));
    w.w_[key] = value;
  }
  return w;
}

}  // namespace gda::parser
