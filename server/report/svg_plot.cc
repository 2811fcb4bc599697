#include "server/report/svg_plot.h"

#include <algorithm>
#include <cstdio>

namespace gda::report {
namespace {

const char* kColours[] = {"#4477aa", "#ee6677", "#228833", "#ccbb44", "#66ccee", "#aa3377", "#bbbbbb"};

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f", x);
  return buf;
}

std::string Value(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, x >= 10 ? "%.1f" : "%.2f", x);
  return buf;
}

const char* Colour(int i) { return kColours[std::max(0, i) % 7]; }

}  // namespace

std::string HtmlEscape(const std::string& s) {
  std::string out;
  out.reserve(s.size());
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      case '\'': out += "&#39;"; break;
      default: out += c;
    }
  }
  return out;
}

std::string BarChart(const std::string& title, const std::vector<Bar>& bars, double y_max,
                     const std::vector<std::string>& legend) {
  const double left = 50, top = 46, plot_h = 200, bar_w = 24, gap = 6;
  const double width = left + 20 + bars.size() * (bar_w + gap), height = top + plot_h + 120;
  if (y_max <= 0) y_max = 1;
  auto y = [&](double v) { return top + plot_h - plot_h * std::clamp(v / y_max, 0.0, 1.0); };
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" + Num(std::max(width, 320.0)) +
                  "\" height=\"" + Num(height) + "\" role=\"img\" aria-label=\"" + HtmlEscape(title) + "\">";
  s += "<text x=\"" + Num(left) + "\" y=\"18\" font-size=\"14\" font-weight=\"bold\">" + HtmlEscape(title) + "</text>";
  for (int i = 0; i <= 4; ++i) {
    const double v = y_max * i / 4;
    s += "<line x1=\"" + Num(left) + "\" x2=\"" + Num(width - 10) + "\" y1=\"" + Num(y(v)) + "\" y2=\"" + Num(y(v)) +
         "\" stroke=\"#ddd\"/><text x=\"" + Num(left - 4) + "\" y=\"" + Num(y(v) + 4) +
         "\" font-size=\"10\" text-anchor=\"end\">" + Value(v) + "</text>";
  }
  for (size_t i = 0; i < bars.size(); ++i) {
    const Bar& b = bars[i];
    const double x = left + 10 + i * (bar_w + gap);
    s += "<rect x=\"" + Num(x) + "\" y=\"" + Num(y(b.value)) + "\" width=\"" + Num(bar_w) + "\" height=\"" +
         Num(top + plot_h - y(b.value)) + "\" fill=\"" + Colour(b.series) + "\"><title>" +
         HtmlEscape(b.tip.empty() ? b.label : b.tip) + ": " +
         Value(b.value) + "</title></rect>";
    if (b.high > b.low) {
      const double cx = x + bar_w / 2;
      s += "<path d=\"M" + Num(cx) + " " + Num(y(b.low)) + "V" + Num(y(b.high)) + "M" + Num(cx - 5) + " " +
           Num(y(b.low)) + "h10M" + Num(cx - 5) + " " + Num(y(b.high)) + "h10\" stroke=\"#222\" fill=\"none\"/>";
    }
    s += "<text x=\"" + Num(x + bar_w / 2) + "\" y=\"" + Num(y(b.value) - 3) +
         "\" font-size=\"9\" text-anchor=\"middle\">" + Value(b.value) + "</text>";
    s += "<text transform=\"translate(" + Num(x + bar_w / 2) + "," + Num(top + plot_h + 8) +
         ") rotate(45)\" font-size=\"10\">" + HtmlEscape(b.label) + "</text>";
  }
  for (size_t i = 0; i < legend.size(); ++i)
    s += "<rect x=\"" + Num(left + 80 * i) + "\" y=\"26\" width=\"10\" height=\"10\" fill=\"" +
         Colour(static_cast<int>(i)) + "\"/><text x=\"" + Num(left + 14 + 80 * i) + "\" y=\"35\" font-size=\"10\">" +
         HtmlEscape(legend[i]) + "</text>";
  return s + "</svg>";
}

std::string LineChart(const std::string& title, const std::vector<std::string>& x_labels,
                      const std::vector<Series>& series, double y_min, double y_max) {
  const double left = 50, top = 30, plot_w = std::max<double>(240, 90.0 * x_labels.size()), plot_h = 200;
  const double width = left + plot_w + 30, height = top + plot_h + 80;
  if (y_max <= y_min) y_max = y_min + 1;
  auto x = [&](size_t i) { return left + (x_labels.size() > 1 ? plot_w * i / (x_labels.size() - 1) : plot_w / 2); };
  auto y = [&](double v) { return top + plot_h - plot_h * std::clamp((v - y_min) / (y_max - y_min), 0.0, 1.0); };
  std::string s = "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"plot\" width=\"" + Num(width) + "\" height=\"" +
                  Num(height) + "\" role=\"img\" aria-label=\"" + HtmlEscape(title) + "\">";
  s += "<text x=\"" + Num(left) + "\" y=\"18\" font-size=\"14\" font-weight=\"bold\">" + HtmlEscape(title) + "</text>";
  for (int i = 0; i <= 4; ++i) {
    const double v = y_min + (y_max - y_min) * i / 4;
    s += "<line x1=\"" + Num(left) + "\" x2=\"" + Num(left + plot_w) + "\" y1=\"" + Num(y(v)) + "\" y2=\"" +
         Num(y(v)) + "\" stroke=\"#ddd\"/><text x=\"" + Num(left - 4) + "\" y=\"" + Num(y(v) + 4) +
         "\" font-size=\"10\" text-anchor=\"end\">" + Value(v) + "</text>";
  }
  for (size_t i = 0; i < x_labels.size(); ++i)
    s += "<text x=\"" + Num(x(i)) + "\" y=\"" + Num(top + plot_h + 16) + "\" font-size=\"10\" text-anchor=\"middle\">" +
         HtmlEscape(x_labels[i]) + "</text>";
  for (size_t k = 0; k < series.size(); ++k) {
    std::string d;
    for (size_t i = 0; i < series[k].values.size() && i < x_labels.size(); ++i) {
      d += (i ? "L" : "M") + Num(x(i)) + " " + Num(y(series[k].values[i]));
      s += "<circle cx=\"" + Num(x(i)) + "\" cy=\"" + Num(y(series[k].values[i])) + "\" r=\"3\" fill=\"" +
           Colour(static_cast<int>(k)) + "\"><title>" + HtmlEscape(series[k].name + " " + x_labels[i]) + ": " +
           Value(series[k].values[i]) + "</title></circle>";
    }
    s += "<path d=\"" + d + "\" stroke=\"" + Colour(static_cast<int>(k)) + "\" fill=\"none\" stroke-width=\"2\"/>";
    s += "<rect x=\"" + Num(left + 120 * k) + "\" y=\"" + Num(height - 24) + "\" width=\"10\" height=\"10\" fill=\"" +
         Colour(static_cast<int>(k)) + "\"/><text x=\"" + Num(left + 14 + 120 * k) + "\" y=\"" + Num(height - 15) +
         "\" font-size=\"10\">" + HtmlEscape(series[k].name) + "</text>";
  }
  return s + "</svg>";
}

}  // namespace gda::report
