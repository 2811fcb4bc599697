#include "server/http/metrics.h"

#include <algorithm>
#include <sstream>

namespace gda::http {

const std::vector<double>& Metrics::Buckets() {
  static const std::vector<double> b = {0.001, 0.0025, 0.005, 0.01, 0.025, 0.05, 0.1, 0.25, 0.5, 1, 2.5, 5, 10};
  return b;
}

void Metrics::Describe(const std::string& name, const std::string& type, const std::string& help) {
  std::lock_guard<std::mutex> lock(mu_);
  meta_[name] = {type, help};
  if (type != "histogram") values_[name];  // shows 0 before the first update
}

void Metrics::Increment(const std::string& name, const std::string& labels, double by) {
  std::lock_guard<std::mutex> lock(mu_);
  values_[name][labels] += by;
}

void Metrics::Set(const std::string& name, double value, const std::string& labels) {
  std::lock_guard<std::mutex> lock(mu_);
  values_[name][labels] = value;
}

void Metrics::Observe(const std::string& name, double seconds) {
  std::lock_guard<std::mutex> lock(mu_);
  Histogram& h = histograms_[name];
  const auto& b = Buckets();
  if (h.counts.empty()) h.counts.assign(b.size() + 1, 0);
  size_t i = std::lower_bound(b.begin(), b.end(), seconds) - b.begin();
  h.counts[i] += 1;
  h.sum += seconds;
  h.count += 1;
}

double Metrics::Value(const std::string& name, const std::string& labels) const {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = values_.find(name);
  if (it == values_.end()) return 0;
  auto v = it->second.find(labels);
  return v == it->second.end() ? 0 : v->second;
}

double Metrics::Quantile(const std::string& name, double q) const {
  std::lock_guard<std::mutex> lock(mu_);
  auto it = histograms_.find(name);
  if (it == histograms_.end() || it->second.count == 0) return 0;
  const auto& b = Buckets();
  double target = q * static_cast<double>(it->second.count), seen = 0;
  for (size_t i = 0; i < it->second.counts.size(); ++i) {
    seen += it->second.counts[i];
    if (seen >= target) return i < b.size() ? b[i] : b.back() * 10;
  }
  return b.back();
}

void Metrics::AddCollector(std::function<void(Metrics&)> collect) {
  std::lock_guard<std::mutex> lock(mu_);
  collectors_.push_back(std::move(collect));
}

std::string Metrics::Render() {
  std::vector<std::function<void(Metrics&)>> collectors;
  {
    std::lock_guard<std::mutex> lock(mu_);
    collectors = collectors_;
  }
  for (const auto& collect : collectors) collect(*this);
  std::lock_guard<std::mutex> lock(mu_);
  std::ostringstream out;
  out.precision(15);  // a count past a million in full, not as 1.23457e+06
  auto header = [&](const std::string& name) {
    auto m = meta_.find(name);
    if (m == meta_.end()) return;
    out << "# HELP " << name << " " << m->second.second << "\n# TYPE " << name << " " << m->second.first << "\n";
  };
  for (const auto& [name, series] : values_) {
    header(name);
    for (const auto& [labels, v] : series) out << name << (labels.empty() ? "" : "{" + labels + "}") << " " << v << "\n";
  }
  const auto& b = Buckets();
  for (const auto& [name, h] : histograms_) {
    header(name);
    double cumulative = 0;
    for (size_t i = 0; i < b.size(); ++i) {
      cumulative += h.counts[i];
      out << name << "_bucket{le=\"" << b[i] << "\"} " << cumulative << "\n";
    }
    out << name << "_bucket{le=\"+Inf\"} " << h.count << "\n" << name << "_sum " << h.sum << "\n"
        << name << "_count " << h.count << "\n";
  }
  return out.str();
}

}  // namespace gda::http
