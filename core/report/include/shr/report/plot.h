// Draws a figure (figure.h) to image files with a plotting library, at a size readable at a
// paper's column width.
#pragma once

#include <string>
#include <vector>

#include "shr/report/figure.h"

namespace shr {

struct PlotSettings {
  int width = 800, height = 560;  // pixels of the PNG; the SVG has the same aspect
};

// Writes `base`.png and `base`.svg (the folder must exist) and returns their paths. Throws
// std::invalid_argument for a figure with nothing to draw or with values[g] not matching
// groups x series, std::runtime_error naming the file when it cannot be written.
std::vector<std::string> write_plot(const BoxPlotFigure& figure, const std::string& base,
                                    const PlotSettings& settings = {});
std::vector<std::string> write_plot(const LinePlotFigure& figure, const std::string& base,
                                    const PlotSettings& settings = {});

}  // namespace shr
