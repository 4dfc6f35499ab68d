// Draws a figure (figure.h) to image files with a plotting library, at a size readable at a
// paper's column width.
#pragma once

#include <string>
#include <vector>

#include "shr/report/figure.h"

namespace shr {

struct PlotColour {
  int r = 0, g = 0, b = 0;  // 0-255
};

// Okabe and Ito's colour-blind-safe palette without its black (black draws the axes and the
// reference lines), yellow last: it is the faintest on white.
std::vector<PlotColour> okabe_ito_palette();

struct PlotSettings {
  int width = 800, height = 560;  // pixels of the PNG; the SVG has the same aspect
  float text_scale = 1.4f;        // of PLplot's default character height: readable at ~350 px wide
  std::vector<PlotColour> palette = okabe_ito_palette();  // series k gets palette[k]
};

// Writes `base`.png and `base`.svg (the folder must exist) and returns their paths. Throws
// std::invalid_argument for a figure with nothing to draw, with values[g] not matching
// groups x series, with a NaN or infinity, with more series than the palette has colours, or
// for settings out of range; std::runtime_error naming the file when it cannot be written.
// Calls are serialised (the plotting library has global state); the files depend only on the
// figure and the settings (no date in them).
std::vector<std::string> write_plot(const BoxPlotFigure& figure, const std::string& base,
                                    const PlotSettings& settings = {});
std::vector<std::string> write_plot(const LinePlotFigure& figure, const std::string& base,
                                    const PlotSettings& settings = {});

}  // namespace shr
