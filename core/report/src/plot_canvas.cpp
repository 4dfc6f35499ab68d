#include "plot_canvas.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace shr {
namespace {

// PLplot's colour map 0: the slots this canvas uses.
constexpr PLINT kWhite = 0, kBlack = 1, kGrid = 2, kFirstSeries = 3;
PLINT solid_slot(int series) { return kFirstSeries + series; }
PLINT fill_slot(int series, int palette_size) { return kFirstSeries + palette_size + series; }

// Layout, in character heights (the page scales with PlotSettings::text_scale).
constexpr double kLeftMargin = 6.2, kRightMargin = 1.6, kBottomMargin = 4.6;
constexpr double kTitleHeight = 3.2, kLegendRow = 1.8, kLegendTextScale = 0.9;
constexpr double kTitleScale = 1.12;
constexpr double kBoxFillAlpha = 0.35;  // boxes are tinted, outlined and split in their colour
constexpr double kLineWidth = 1.5, kMedianWidth = 2.6, kSeriesLineWidth = 2.0;

// Line markers and outliers: glyphs that DejaVu Sans (cairo's "sans") carries.
const char* const kMarkers[] = {"●", "■", "▲", "◆", "▼", "⬟", "★"};
constexpr const char* kOutlier = "○";
const char* marker_of(int series) { return kMarkers[series % std::size(kMarkers)]; }
// Dash patterns of reference lines: PLplot's line styles 2-8 (1 is solid).
PLINT line_style_of(int reference) { return 2 + reference % 7; }

// PLplot reads '#' as its escape character.
std::string plplot_text(const std::string& text) {
  std::string out;
  for (char c : text) out += c == '#' ? std::string("##") : std::string(1, c);
  return out;
}

size_t code_points(const std::string& text) {
  return std::count_if(text.begin(), text.end(), [](char c) { return (c & 0xC0) != 0x80; });
}

bool device_installed(const std::string& device) {
  const char* menus[128];
  const char* names[128];
  const char** menu_list = menus;
  const char** name_list = names;
  int count = 128;
  plgDevs(&menu_list, &name_list, &count);
  return std::any_of(names, names + count, [&](const char* name) { return device == name; });
}

}  // namespace

PlotCanvas::PlotCanvas(const std::string& device, const std::string& path,
                       const PlotSettings& settings)
    : path_(path), settings_(settings) {
  // Without its driver PLplot would prompt on stdin for another device.
  if (!device_installed(device))
    throw std::runtime_error(path + ": PLplot's " + device +
                             " device is missing (scripts/setup.sh installs it)");
  const int palette = static_cast<int>(settings.palette.size());
  plsdev(device.c_str());
  plsfnam(path.c_str());
  plspage(0, 0, settings.width, settings.height, 0, 0);
  plscmap0n(kFirstSeries + 2 * palette);
  plscol0(kWhite, 255, 255, 255);
  plscol0(kBlack, 0, 0, 0);
  plscol0(kGrid, 222, 222, 222);
  for (int k = 0; k < palette; ++k) {
    const PlotColour& c = settings.palette[k];
    plscol0(solid_slot(k), c.r, c.g, c.b);
    plscol0a(fill_slot(k, palette), c.r, c.g, c.b, kBoxFillAlpha);
  }
  // PLplot writes its errors to stderr unless given a place for them.
  plsError(&error_code_, error_message_);
  plinit();
  open_ = true;
}

PlotCanvas::~PlotCanvas() {
  if (open_) plend();
  plsError(nullptr, nullptr);
}

void PlotCanvas::finish() {
  plend();
  open_ = false;
  plsError(nullptr, nullptr);
  if (error_code_ != 0)
    throw std::runtime_error(path_ + ": PLplot failed: " + std::string(error_message_));
}

void PlotCanvas::frame(const FrameText& text, AxisRange x, AxisRange y, bool x_numbers,
                       const std::vector<LegendEntry>& legend) {
  x_ = x;
  pladv(0);
  plschr(0, settings_.text_scale);
  PLFLT default_mm = 0, char_mm = 0, x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  plgchr(&default_mm, &char_mm);
  plgspa(&x0, &x1, &y0, &y1);
  char_mm_ = char_mm;
  page_width_mm_ = x1 - x0;
  page_height_mm_ = y1 - y0;
  const double cw = char_mm / page_width_mm_, ch = char_mm / page_height_mm_;

  const double sample_width = 0.06;  // of the plot box's width
  const int columns = legend_columns(legend, sample_width);
  const int rows = legend.empty() ? 0 : static_cast<int>((legend.size() + columns - 1) / columns);
  const double above_box = kTitleHeight + rows * kLegendRow + (rows > 0 ? 0.6 : 0);
  plvpor(kLeftMargin * cw, 1 - kRightMargin * cw, kBottomMargin * ch, 1 - above_box * ch);
  plwind(x.min, x.max, y.min, y.max);

  plcol0(kGrid);
  plwidth(1);
  plbox(x_numbers ? "g" : "", 0, 0, "g", 0, 0);
  plcol0(kBlack);
  plwidth(1.2);
  plbox(x_numbers ? "bcnst" : "bc", 0, 0, "bcnstv", 0, 0);
  plmtex("b", 3.3, 0.5, 0.5, plplot_text(text.x_label).c_str());
  plmtex("l", 4.8, 0.5, 0.5, plplot_text(text.y_label).c_str());
  if (!legend.empty()) draw_legend(legend, columns, sample_width);
  plschr(0, settings_.text_scale * kTitleScale);
  plmtex("t", (above_box - 1.5) / kTitleScale, 0.5, 0.5, plplot_text(text.title).c_str());
  plschr(0, settings_.text_scale);
}

// As many columns as the widest entry allows across the plot box. PLplot cannot measure text
// before drawing it: DejaVu Sans averages ~0.62 character heights a glyph, and pllegend adds
// ~4 character heights of gaps to each column (measured on its output).
int PlotCanvas::legend_columns(const std::vector<LegendEntry>& legend, double sample_width) const {
  if (legend.empty()) return 1;
  const double box_mm = page_width_mm_ * (1 - (kLeftMargin + kRightMargin) * char_mm_ / page_width_mm_);
  size_t longest = 0;
  for (const LegendEntry& entry : legend) longest = std::max(longest, code_points(entry.text));
  const double entry_mm =
      sample_width * box_mm + (4.0 + 0.62 * longest) * char_mm_ * kLegendTextScale;
  const int fit = static_cast<int>(box_mm / entry_mm);
  return std::clamp(fit, 1, static_cast<int>(legend.size()));
}

void PlotCanvas::draw_legend(const std::vector<LegendEntry>& legend, int columns,
                             double sample_width) {
  const int n = static_cast<int>(legend.size());
  const int rows = (n + columns - 1) / columns;
  std::vector<PLINT> options(n), text_colours(n, kBlack), box_colours(n, kWhite),
      patterns(n, 0), line_colours(n, kBlack), styles(n, 1), symbol_colours(n, kBlack),
      symbol_counts(n, 1);
  std::vector<PLFLT> box_scales(n, 0.6), box_widths(n, 1), line_widths(n, kSeriesLineWidth),
      symbol_scales(n, 1);
  std::vector<std::string> texts(n);
  std::vector<const char*> text_ptrs(n), symbols(n, "");
  for (int i = 0; i < n; ++i) {
    const LegendEntry& entry = legend[i];
    texts[i] = plplot_text(entry.text);
    text_ptrs[i] = texts[i].c_str();
    switch (entry.kind) {
      case LegendEntry::Kind::box:
        options[i] = PL_LEGEND_COLOR_BOX;
        box_colours[i] = solid_slot(entry.index);
        break;
      case LegendEntry::Kind::line:
        options[i] = PL_LEGEND_LINE | (entry.marker ? PL_LEGEND_SYMBOL : 0);
        line_colours[i] = symbol_colours[i] = solid_slot(entry.index);
        symbols[i] = marker_of(entry.index);
        break;
      case LegendEntry::Kind::reference:
        options[i] = PL_LEGEND_LINE;
        styles[i] = line_style_of(entry.index);
        line_widths[i] = kLineWidth;
        break;
    }
  }
  PLFLT width = 0, height = 0;
  pllegend(&width, &height, PL_LEGEND_ROW_MAJOR, PL_POSITION_OUTSIDE | PL_POSITION_TOP, 0,
           0.01, sample_width, kWhite, kBlack, 1, rows, columns, n, options.data(), 1.0,
           settings_.text_scale * kLegendTextScale, kLegendRow / kLegendTextScale, 0,
           text_colours.data(),
           text_ptrs.data(), box_colours.data(), patterns.data(), box_scales.data(),
           box_widths.data(), line_colours.data(), styles.data(), line_widths.data(),
           symbol_colours.data(), symbol_scales.data(), symbol_counts.data(), symbols.data());
}

void PlotCanvas::group_label(double x, const std::string& label) {
  plcol0(kBlack);
  plmtex("b", 1.5, (x - x_.min) / (x_.max - x_.min), 0.5, plplot_text(label).c_str());
}

void PlotCanvas::box(double x, double half_width, const BoxStatistics& b, int series) {
  const int palette = static_cast<int>(settings_.palette.size());
  const double left = x - half_width, right = x + half_width, cap = half_width / 2;
  PLFLT xs[5] = {left, right, right, left, left}, ys[5] = {b.q1, b.q1, b.q3, b.q3, b.q1};
  plcol0(fill_slot(series, palette));
  plfill(4, xs, ys);
  plcol0(solid_slot(series));
  plwidth(kLineWidth);
  plline(5, xs, ys);
  const auto segment = [](double xa, double ya, double xb, double yb) {
    PLFLT sx[2] = {xa, xb}, sy[2] = {ya, yb};
    plline(2, sx, sy);
  };
  segment(x, b.q1, x, b.low_whisker);
  segment(x, b.q3, x, b.high_whisker);
  segment(x - cap, b.low_whisker, x + cap, b.low_whisker);
  segment(x - cap, b.high_whisker, x + cap, b.high_whisker);
  plwidth(kMedianWidth);
  segment(left, b.median, right, b.median);
  if (b.outliers.empty()) return;
  std::vector<PLFLT> ox(b.outliers.size(), x), oy(b.outliers.begin(), b.outliers.end());
  plschr(0, settings_.text_scale * 0.7);
  plstring(static_cast<PLINT>(ox.size()), ox.data(), oy.data(), kOutlier);
  plschr(0, settings_.text_scale);
}

void PlotCanvas::line(const std::vector<float>& x, const std::vector<float>& y, int series,
                      bool markers) {
  std::vector<PLFLT> px(x.begin(), x.end()), py(y.begin(), y.end());
  const PLINT n = static_cast<PLINT>(px.size());
  plcol0(solid_slot(series));
  plwidth(kSeriesLineWidth);
  plline(n, px.data(), py.data());
  if (!markers) return;
  plschr(0, settings_.text_scale * 0.6);
  plstring(n, px.data(), py.data(), marker_of(series));
  plschr(0, settings_.text_scale);
}

void PlotCanvas::reference(double y, int reference) {
  plcol0(kBlack);
  plwidth(kLineWidth);
  pllsty(line_style_of(reference));
  PLFLT xs[2] = {x_.min, x_.max}, ys[2] = {y, y};
  plline(2, xs, ys);
  pllsty(1);
}

}  // namespace shr
