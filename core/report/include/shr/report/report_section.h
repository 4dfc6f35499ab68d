// One section of a report (a figure or table of the paper's Section 5, a learning curve) and
// the files it is written as in the report's folder:
//   KEY.csv         the per-sample values it is computed from;
//   KEY.json        its figures' values (each box's statistics, each line's points), its
//                   table, and the run's metadata;
//   KEY[-PLOT].png  and .svg: its plots;
//   KEY.md          its title, description and table, linking the plots.
// index.md links every section and records the metadata.
#pragma once

#include <string>
#include <variant>
#include <vector>

#include "shr/evaluation/results.h"
#include "shr/report/figure.h"
#include "shr/report/markdown.h"
#include "shr/report/plot.h"

namespace shr {

using Figure = std::variant<BoxPlotFigure, LinePlotFigure>;

struct ReportPlot {
  std::string suffix;  // "" or a name: KEY-SUFFIX.png
  Figure figure;
};

struct ReportSection {
  std::string key;          // the files' name: "fig7-nrme"
  std::string title;        // "Fig. 7: model registration error (NRME)"
  std::string description;  // Markdown: what is shown and how it was measured
  std::string csv;          // the per-sample values
  std::vector<ReportPlot> plots;
  MarkdownTable table;
  bool summary_table = true;  // false: the table is the data itself (a training log), long
};

// The figure's values as JSON: a boxplot's groups and series with each box's statistics
// (statistics.h), a line plot's series; empty boxes are null.
std::string figure_json(const Figure& figure);

// How a section is shown: its plots linked as `image_dir`/FILE ("" for the same folder), "##"
// headings or others; `brief` (another document's, the README's): no SVG links and only a
// summary table.
struct MarkdownStyle {
  std::string image_dir, heading = "##";
  bool brief = false;
};

// The section's Markdown: its heading and title, the description, the plots and the table.
std::string section_markdown(const ReportSection& section, const MarkdownStyle& style = {});

// Writes the section's files into `dir` (which must exist) and returns their names. Throws
// std::runtime_error naming a file that cannot be written.
std::vector<std::string> write_section(const ReportSection& section, const Metadata& metadata,
                                       const std::string& dir, const PlotSettings& plots = {});

// index.md: the title, the metadata as a list, and each section's Markdown.
std::string index_markdown(const std::string& title, const std::vector<ReportSection>& sections,
                           const Metadata& metadata);

}  // namespace shr
