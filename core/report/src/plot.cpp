#include "shr/report/plot.h"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <mutex>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "plot_canvas.h"
#include "shr/common/atomic_file.h"

namespace shr {

std::vector<PlotColour> okabe_ito_palette() {
  return {{0, 114, 178},  {230, 159, 0},   {0, 158, 115}, {213, 94, 0},
          {204, 121, 167}, {86, 180, 233}, {240, 228, 66}};
}

namespace {

constexpr double kRangeMargin = 0.05;  // of the values' span, below and above them
constexpr double kGroupFill = 0.8;     // of a group's width taken by its boxes
constexpr double kBoxFill = 0.75;      // of a box's slot taken by the box (the rest: a gap)

[[noreturn]] void bad_figure(const std::string& figure, const std::string& problem) {
  throw std::invalid_argument(figure + ": " + problem);
}

void check_finite(float value, const std::string& figure, const std::string& where) {
  if (!std::isfinite(value)) bad_figure(figure, "NaN or infinity in " + where);
}

void check_settings(const PlotSettings& s, size_t series, const std::string& figure) {
  if (s.width < 200 || s.height < 150 || s.width > 10000 || s.height > 10000)
    throw std::invalid_argument("plot settings: the size must be 200x150 to 10000x10000 pixels, got " +
                                std::to_string(s.width) + "x" + std::to_string(s.height));
  if (!(s.text_scale >= 0.3f && s.text_scale <= 5.0f))
    throw std::invalid_argument("plot settings: text_scale must be in [0.3, 5], got " +
                                std::to_string(s.text_scale));
  for (const PlotColour& c : s.palette)
    for (int channel : {c.r, c.g, c.b})
      if (channel < 0 || channel > 255)
        throw std::invalid_argument("plot settings: a palette colour channel is outside 0-255");
  if (series > s.palette.size())
    bad_figure(figure, std::to_string(series) + " series but the palette has " +
                           std::to_string(s.palette.size()) + " colours");
}

void check_references(const std::vector<ReferenceLine>& references, const std::string& figure) {
  for (const ReferenceLine& r : references) check_finite(r.y, figure, "reference '" + r.label + "'");
}

// The lowest and highest value drawn, references included.
struct Extent {
  double low = std::numeric_limits<double>::infinity();
  double high = -std::numeric_limits<double>::infinity();
  void add(double v) {
    low = std::min(low, v);
    high = std::max(high, v);
  }
};

void add_references(Extent& extent, const std::vector<ReferenceLine>& references) {
  for (const ReferenceLine& r : references) extent.add(r.y);
}

// The extent with a margin, so that no drawn value sits on the plot box's edge.
AxisRange padded(const Extent& e, double margin) {
  const double span = e.high - e.low;
  const double pad = span > 0 ? span * margin : (e.high != 0 ? std::abs(e.high) * kRangeMargin : 1);
  return {e.low - pad, e.high + pad};
}

void append_references(std::vector<LegendEntry>& legend, const std::vector<ReferenceLine>& references) {
  for (size_t i = 0; i < references.size(); ++i)
    legend.push_back({LegendEntry::Kind::reference, references[i].label, static_cast<int>(i)});
}

void draw_references(PlotCanvas& canvas, const std::vector<ReferenceLine>& references) {
  for (size_t i = 0; i < references.size(); ++i)
    canvas.reference(references[i].y, static_cast<int>(i));
}

// PLplot ends the whole process when it cannot open its output file: it writes into a
// folder of our own, and the finished file is then moved to where it belongs.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::string pattern = (std::filesystem::temp_directory_path() / "shr-plot-XXXXXX").string();
    if (mkdtemp(pattern.data()) == nullptr)
      throw std::runtime_error(pattern + ": cannot create a folder for drawing a plot (" +
                               std::strerror(errno) + ")");
    path_ = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ignored;
    std::filesystem::remove_all(path_, ignored);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  std::string file(const std::string& name) const { return (path_ / name).string(); }

 private:
  std::filesystem::path path_;
};

void move_into_place(const std::string& drawn, const std::string& path) {
  std::ifstream in(drawn, std::ios::binary);
  std::ostringstream contents;
  contents << in.rdbuf();
  if (!in) throw std::runtime_error(drawn + ": cannot read the plot PLplot drew");
  write_file_atomically(path, [&](std::ostream& out) { out << contents.str(); });
}

// Draws the page once a file (PNG through cairo, SVG through PLplot's own driver, which
// writes text as text) and returns the files' paths.
std::vector<std::string> write_files(const std::string& base, const PlotSettings& settings,
                                     const std::function<void(PlotCanvas&)>& draw) {
  static std::mutex plplot_state;  // PLplot's streams are globals
  const std::lock_guard<std::mutex> lock(plplot_state);
  const TemporaryFolder folder;
  std::vector<std::string> paths;
  for (const auto& [extension, device] : {std::pair{"png", "pngcairo"}, std::pair{"svg", "svg"}}) {
    const std::string drawn = folder.file(std::string("plot.") + extension);
    {
      PlotCanvas canvas(device, drawn, settings);
      draw(canvas);
      canvas.finish();
    }
    paths.push_back(base + "." + extension);
    move_into_place(drawn, paths.back());
  }
  return paths;
}

void check_box_plot(const BoxPlotFigure& f, const std::string& name) {
  if (f.groups.empty()) bad_figure(name, "no groups");
  if (f.series.empty()) bad_figure(name, "no series");
  if (f.values.size() != f.groups.size())
    bad_figure(name, "values has " + std::to_string(f.values.size()) + " groups, the figure names " +
                         std::to_string(f.groups.size()));
  bool any = false;
  for (size_t g = 0; g < f.groups.size(); ++g) {
    if (f.values[g].size() != f.series.size())
      bad_figure(name, "values of group '" + f.groups[g] + "' has " +
                           std::to_string(f.values[g].size()) + " series, the figure names " +
                           std::to_string(f.series.size()));
    for (size_t k = 0; k < f.series.size(); ++k) {
      any = any || !f.values[g][k].empty();
      for (float v : f.values[g][k])
        check_finite(v, name, "series '" + f.series[k] + "' at group '" + f.groups[g] + "'");
    }
  }
  if (!any) bad_figure(name, "no values");
  check_references(f.references, name);
}

void check_line_plot(const LinePlotFigure& f, const std::string& name) {
  if (f.series.empty()) bad_figure(name, "no series");
  bool any = false;
  for (const LineSeries& s : f.series) {
    if (s.x.size() != s.y.size())
      bad_figure(name, "series '" + s.name + "' has " + std::to_string(s.x.size()) +
                           " x values and " + std::to_string(s.y.size()) + " y values");
    any = any || !s.x.empty();
    for (size_t i = 0; i < s.x.size(); ++i) {
      check_finite(s.x[i], name, "series '" + s.name + "' x");
      check_finite(s.y[i], name, "series '" + s.name + "' y");
    }
  }
  if (!any) bad_figure(name, "no values");
  check_references(f.references, name);
}

}  // namespace

std::vector<std::string> write_plot(const BoxPlotFigure& figure, const std::string& base,
                                    const PlotSettings& settings) {
  const std::string name = "box plot '" + figure.title + "'";
  check_box_plot(figure, name);
  check_settings(settings, figure.series.size(), name);
  const size_t groups = figure.groups.size(), series = figure.series.size();
  std::vector<std::vector<std::optional<BoxStatistics>>> boxes(groups);
  Extent extent;
  for (size_t g = 0; g < groups; ++g)
    for (size_t k = 0; k < series; ++k) {
      const std::vector<float>& values = figure.values[g][k];
      boxes[g].push_back(values.empty() ? std::nullopt : std::optional(box_statistics(values)));
      for (float v : values) extent.add(v);
    }
  add_references(extent, figure.references);

  std::vector<LegendEntry> legend;
  for (size_t k = 0; k < series; ++k)
    legend.push_back({LegendEntry::Kind::box, figure.series[k], static_cast<int>(k)});
  append_references(legend, figure.references);
  // Group g is centred on x = g + 1; its boxes side by side in the series' order.
  const double slot = kGroupFill / series;
  return write_files(base, settings, [&](PlotCanvas& canvas) {
    canvas.frame({figure.title, figure.x_label, figure.y_label}, {0.5, groups + 0.5},
                 padded(extent, kRangeMargin), false, legend);
    for (size_t g = 0; g < groups; ++g) {
      canvas.group_label(g + 1.0, figure.groups[g]);
      for (size_t k = 0; k < series; ++k)
        if (boxes[g][k])
          canvas.box(g + 1.0 + (k - (series - 1) / 2.0) * slot, slot * kBoxFill / 2, *boxes[g][k],
                     static_cast<int>(k));
    }
    draw_references(canvas, figure.references);
  });
}

std::vector<std::string> write_plot(const LinePlotFigure& figure, const std::string& base,
                                    const PlotSettings& settings) {
  const std::string name = "line plot '" + figure.title + "'";
  check_line_plot(figure, name);
  check_settings(settings, figure.series.size(), name);
  Extent x_extent, y_extent;
  for (const LineSeries& s : figure.series)
    for (size_t i = 0; i < s.x.size(); ++i) {
      x_extent.add(s.x[i]);
      y_extent.add(s.y[i]);
    }
  add_references(y_extent, figure.references);

  std::vector<LegendEntry> legend;
  for (size_t k = 0; k < figure.series.size(); ++k)
    legend.push_back(
        {LegendEntry::Kind::line, figure.series[k].name, static_cast<int>(k), figure.markers});
  append_references(legend, figure.references);
  // x spans the data exactly (a curve ends at the box) unless markers need room.
  const AxisRange x = padded(x_extent, figure.markers ? kRangeMargin / 2 : 0);
  return write_files(base, settings, [&](PlotCanvas& canvas) {
    canvas.frame({figure.title, figure.x_label, figure.y_label}, x, padded(y_extent, kRangeMargin),
                 true, legend);
    for (size_t k = 0; k < figure.series.size(); ++k)
      if (!figure.series[k].x.empty())
        canvas.line(figure.series[k].x, figure.series[k].y, static_cast<int>(k), figure.markers);
    draw_references(canvas, figure.references);
  });
}

}  // namespace shr
