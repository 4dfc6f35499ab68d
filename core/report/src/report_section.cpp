#include "shr/report/report_section.h"

#include <cctype>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "shr/common/atomic_file.h"
#include "shr/common/csv.h"
#include "shr/evaluation/statistics.h"

namespace shr {

namespace {

namespace fs = std::filesystem;
using json = nlohmann::ordered_json;

// Six significant digits, as the CSV files write them.
json real(float v) { return std::stod(csv_number(v)); }

json box_json(const std::vector<float>& values) {
  if (values.empty()) return nullptr;
  const BoxStatistics b = box_statistics(values);
  json box = json::object();
  for (const auto& [name, value] : box_fields(b)) box[name] = real(value);
  json outliers = json::array();
  for (float o : b.outliers) outliers.push_back(real(o));
  box["outliers"] = outliers;
  return box;
}

json references_json(const std::vector<ReferenceLine>& references) {
  json r = json::array();
  for (const ReferenceLine& l : references) r.push_back({{"label", l.label}, {"y", real(l.y)}});
  return r;
}

json to_json(const BoxPlotFigure& f) {
  json groups = json::array();
  for (size_t g = 0; g < f.groups.size(); ++g) {
    json series = json::array();
    for (size_t k = 0; k < f.series.size(); ++k)
      series.push_back({{"name", f.series[k]}, {"box", box_json(f.values.at(g).at(k))}});
    groups.push_back({{"label", f.groups[g]}, {"series", series}});
  }
  return {{"kind", "boxplot"}, {"title", f.title}, {"x_label", f.x_label}, {"y_label", f.y_label},
          {"groups", groups}, {"references", references_json(f.references)}};
}

json to_json(const LinePlotFigure& f) {
  json series = json::array();
  for (const LineSeries& s : f.series) {
    json x = json::array(), y = json::array();
    for (float v : s.x) x.push_back(real(v));
    for (float v : s.y) y.push_back(real(v));
    series.push_back({{"name", s.name}, {"x", x}, {"y", y}});
  }
  return {{"kind", "lines"}, {"title", f.title}, {"x_label", f.x_label}, {"y_label", f.y_label},
          {"series", series}, {"references", references_json(f.references)}};
}

std::string plot_base(const ReportSection& s, const ReportPlot& p) {
  return p.suffix.empty() ? s.key : s.key + "-" + p.suffix;
}

void write_text(const fs::path& path, const std::string& text) {
  write_file_atomically(path.string(), [&](std::ostream& out) { out << text; });
}

}  // namespace

std::string figure_json(const Figure& figure) {
  return std::visit([](const auto& f) { return to_json(f).dump(1); }, figure);
}

std::string section_markdown(const ReportSection& s, const MarkdownStyle& style) {
  std::string md = style.heading + " " + s.title + "\n\n";
  if (!s.description.empty()) md += s.description + "\n\n";
  const std::string prefix = style.image_dir.empty() ? "" : style.image_dir + "/";
  for (const ReportPlot& p : s.plots) {
    const std::string base = prefix + plot_base(s, p);
    const std::string title = std::visit([](const auto& f) { return f.title; }, p.figure);
    md += "![" + title + "](" + base + ".png)" + (style.brief ? "" : " ([SVG](" + base + ".svg))") + "\n\n";
  }
  if (!s.table.header.empty() && (s.summary_table || !style.brief)) md += markdown_table(s.table) + "\n";
  return md;
}

std::vector<std::string> write_section(const ReportSection& s, const Metadata& metadata,
                                       const std::string& dir, const PlotSettings& settings) {
  const fs::path folder(dir);
  std::vector<std::string> written;
  const auto write = [&](const std::string& name, const std::string& text) {
    write_text(folder / name, text);
    written.push_back(name);
  };
  if (!s.csv.empty()) write(s.key + ".csv", s.csv);
  json doc{{"format", "shr-report-section"}, {"version", 1}, {"key", s.key}, {"title", s.title}};
  json meta = json::object();
  for (const auto& [key, value] : metadata) meta[key] = value;
  doc["metadata"] = meta;
  json figures = json::array();
  for (const ReportPlot& p : s.plots) {
    figures.push_back(json::parse(figure_json(p.figure)));
    for (const std::string& path :
         std::visit([&](const auto& f) { return write_plot(f, (folder / plot_base(s, p)).string(), settings); }, p.figure))
      written.push_back(fs::path(path).filename().string());
  }
  doc["figures"] = figures;
  doc["table"] = {{"header", s.table.header}, {"rows", s.table.rows}};
  write(s.key + ".json", doc.dump(1) + "\n");
  write(s.key + ".md", section_markdown(s));
  return written;
}

std::string index_markdown(const std::string& title, const std::vector<ReportSection>& sections,
                           const Metadata& metadata) {
  std::string md = "# " + title + "\n\n";
  for (const ReportSection& s : sections) {
    std::string anchor;  // GitHub's: lower case, spaces to hyphens, punctuation dropped
    for (char c : s.title) {
      if (std::isalnum(static_cast<unsigned char>(c))) anchor += static_cast<char>(std::tolower(c));
      else if (c == ' ' || c == '-') anchor += '-';
    }
    md += "- [" + s.title + "](#" + anchor + ") (" + (s.csv.empty() ? "" : s.key + ".csv, ") + s.key + ".json)\n";
  }
  md += "\nMade by:\n\n";
  for (const auto& [key, value] : metadata) md += "- " + key + ": `" + value + "`\n";
  md += "\n";
  for (const ReportSection& s : sections) md += section_markdown(s);
  return md;
}

}  // namespace shr
