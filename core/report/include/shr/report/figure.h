// A figure of a report, described as data: what is plotted, its axes and legend. The plotting
// library (plot.h) draws it; the report's CSV, JSON and Markdown are written from the same
// values, so a plot never shows a number the tables do not.
#pragma once

#include <string>
#include <vector>

namespace shr {

// A horizontal line across the plot: a reference value (the paper's, where it gives one).
struct ReferenceLine {
  std::string label;  // in the legend
  float y = 0;
};

// Boxplots side by side: for each group on the x axis (an occlusion level), one box per
// series (a method), coloured by series, named in the legend. values[g][k] holds series k's
// values in group g (empty: no box drawn there).
struct BoxPlotFigure {
  std::string title, x_label, y_label;
  std::vector<std::string> groups;
  std::vector<std::string> series;
  std::vector<std::vector<std::vector<float>>> values;
  std::vector<ReferenceLine> references;
};

// Lines through points (x[i], y[i]), one a series, with markers when `markers`.
struct LineSeries {
  std::string name;
  std::vector<float> x, y;
};

struct LinePlotFigure {
  std::string title, x_label, y_label;
  std::vector<LineSeries> series;
  std::vector<ReferenceLine> references;
  bool markers = false;
};

}  // namespace shr
