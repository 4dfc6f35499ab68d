// One output file drawn with PLplot in the report's style: a title, a legend above the plot
// box, axes with ticks, and what figures are made of (boxes, lines, reference lines). PLplot
// keeps its state in globals: one canvas at a time (plot.cpp holds a mutex around them).
// PLplot rather than MathGL (both tried on the same boxplot): MathGL's page keeps room for a
// 3D view (a small plot box under an oversized, clipped title), writes SVG text as outlines
// and a creation date into the SVG; PLplot's cairo PNG and its SVG (text as text, the same
// layout) are identical from run to run.
#pragma once

#include <plplot/plplot.h>

#include <string>
#include <vector>

#include "shr/evaluation/statistics.h"
#include "shr/report/plot.h"

namespace shr {

struct AxisRange {
  double min = 0, max = 1;
};

// A legend row: a series' colour as a filled box (boxplots) or line (line plots, with the
// series' marker when `marker`), or a reference's dashed black line.
struct LegendEntry {
  enum class Kind { box, line, reference };
  Kind kind = Kind::box;
  std::string text;
  int index = 0;  // the series (its colour and marker), or the reference (its dash pattern)
  bool marker = false;
};

struct FrameText {
  std::string title, x_label, y_label;
};

class PlotCanvas {
 public:
  // Starts PLplot's `device` writing `path`; throws std::runtime_error when the device is not
  // installed (its Debian package is named).
  PlotCanvas(const std::string& device, const std::string& path, const PlotSettings& settings);
  ~PlotCanvas();
  PlotCanvas(const PlotCanvas&) = delete;
  PlotCanvas& operator=(const PlotCanvas&) = delete;

  // Lays out the page (title, then the legend's rows, then the plot box with room for the
  // axis labels), maps x and y onto the box and draws the axes; numbers on the x axis only
  // when `x_numbers` (boxplots name their groups with group_label instead).
  void frame(const FrameText& text, AxisRange x, AxisRange y, bool x_numbers,
             const std::vector<LegendEntry>& legend);
  void group_label(double x, const std::string& label);
  void box(double x, double half_width, const BoxStatistics& box, int series);
  void line(const std::vector<float>& x, const std::vector<float>& y, int series, bool markers);
  void reference(double y, int reference);

  // Ends the page (the file is complete); throws std::runtime_error with PLplot's message
  // when one of its calls failed.
  void finish();

 private:
  void draw_legend(const std::vector<LegendEntry>& legend, int columns, double sample_width);
  int legend_columns(const std::vector<LegendEntry>& legend, double sample_width) const;

  std::string path_;
  PlotSettings settings_;
  AxisRange x_;
  double page_width_mm_ = 0, page_height_mm_ = 0, char_mm_ = 0;
  PLINT error_code_ = 0;
  char error_message_[1024] = "";
  bool open_ = false;
};

}  // namespace shr
