// Plots drawn by the program as inline SVG text (no scripts, no network): bar
// charts with 95 % interval whiskers and line charts over a sequence. Pure.
#ifndef GDA_SERVER_REPORT_SVG_PLOT_H_
#define GDA_SERVER_REPORT_SVG_PLOT_H_

#include <string>
#include <vector>

namespace gda::report {

// &, <, >, " and ' as entities, for HTML and SVG text and attributes.
std::string HtmlEscape(const std::string& s);

struct Bar {
  std::string label;         // under the bar ("" none)
  std::string tip;           // hover text (default: the label)
  double value = 0;
  double low = 0, high = 0;  // whisker; low == high draws none
  int series = 0;            // colour index
};

// Bars left to right, y from 0 to `y_max`, each labelled below and valued above.
std::string BarChart(const std::string& title, const std::vector<Bar>& bars, double y_max,
                     const std::vector<std::string>& legend = {});

struct Series {
  std::string name;
  std::vector<double> values;  // one per x label
};

// Lines over the x labels, y from `y_min` to `y_max`, with a legend.
std::string LineChart(const std::string& title, const std::vector<std::string>& x_labels,
                      const std::vector<Series>& series, double y_min, double y_max);

}  // namespace gda::report

#endif  // GDA_SERVER_REPORT_SVG_PLOT_H_
