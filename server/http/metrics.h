// Metrics is a small Prometheus registry: counters, gauges and latency
// histograms by name (with an optional label set such as code="too_large"),
// rendered in the text exposition format for /metrics. Thread-safe; one mutex,
// which is fine at a few updates per turn.
#ifndef GDA_SERVER_HTTP_METRICS_H_
#define GDA_SERVER_HTTP_METRICS_H_

#include <functional>
#include <map>
#include <mutex>
#include <string>
#include <vector>

namespace gda::http {

class Metrics {
 public:
  // Declares a metric's type ("counter", "gauge", "histogram") and help line.
  void Describe(const std::string& name, const std::string& type, const std::string& help);
  // `labels` is the inside of the braces, e.g. code="too_large"; empty for none.
  void Increment(const std::string& name, const std::string& labels = "", double by = 1);
  void Set(const std::string& name, double value, const std::string& labels = "");
  // Adds one observation in seconds to a histogram (buckets 1 ms .. 10 s).
  void Observe(const std::string& name, double seconds);
  double Value(const std::string& name, const std::string& labels = "") const;
  // The quantile q (0..1) estimated from a histogram's buckets (upper bound), for reports.
  double Quantile(const std::string& name, double q) const;
  // `collect` runs at each Render, before it reads the values: for figures
  // that live elsewhere (an agent's parse cache), set from where they are.
  void AddCollector(std::function<void(Metrics&)> collect);
  // Not const: the collectors set their figures first.
  std::string Render();

 private:
  struct Histogram {
    std::vector<double> counts;  // per bucket, not cumulative
    double sum = 0;
    uint64_t count = 0;
  };
  static const std::vector<double>& Buckets();

  mutable std::mutex mu_;
  std::vector<std::function<void(Metrics&)>> collectors_;  // set before serving, then only read
  std::map<std::string, std::pair<std::string, std::string>> meta_;  // name -> (type, help)
  std::map<std::string, std::map<std::string, double>> values_;      // name -> labels -> value
  std::map<std::string, Histogram> histograms_;
};

}  // namespace gda::http

#endif  // GDA_SERVER_HTTP_METRICS_H_
