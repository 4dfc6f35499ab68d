#include "shr/report/plot.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <future>
#include <opencv2/imgcodecs.hpp>
#include <random>
#include <sstream>
#include <stdexcept>

namespace shr {
namespace {

namespace fs = std::filesystem;

// EXPECT_THAT/HasSubstr would need gmock, which these tests do not link.
::testing::AssertionResult contains(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "'" << part << "' not in: " << text.substr(0, 400);
}

std::string out_base(const std::string& name) {
  const fs::path folder = fs::path(SHR_TEST_OUTPUT_DIR) / "plot";
  fs::create_directories(folder);
  return (folder / name).string();
}

std::string read_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// The Fig. 7 layout: five occlusion levels, three methods, 100 values each (seeded).
BoxPlotFigure nrme_figure() {
  BoxPlotFigure f;
  f.title = "NRME per occlusion level";
  f.x_label = "occlusion";
  f.y_label = "NRME";
  f.groups = {"1 %", "4 %", "9 %", "16 %", "25 %"};
  f.series = {"FP(All)", "FP(Vis)", "FP(Vis)+SHR"};
  std::mt19937 rng(7);
  for (size_t g = 0; g < f.groups.size(); ++g) {
    f.values.emplace_back();
    for (size_t k = 0; k < f.series.size(); ++k) {
      std::normal_distribution<float> d(0.03f + 0.01f * g / (1 + k), 0.005f + 0.002f * g);
      std::vector<float> v(100);
      for (float& x : v) x = std::abs(d(rng));
      f.values[g].push_back(v);
    }
  }
  f.references = {{"paper: 0.05 ± ω", 0.05f}};
  return f;
}

LinePlotFigure learning_curve() {
  LinePlotFigure f;
  f.title = "policy training";
  f.x_label = "episode";
  f.y_label = "mean reward";
  for (int k = 0; k < 2; ++k) {
    LineSeries s{k == 0 ? "SP 1" : "SP 2", {}, {}};
    for (int i = 0; i <= 40; ++i) {
      s.x.push_back(i * 50.0f);
      s.y.push_back((0.5f + 0.2f * k) * (1 - std::exp(-i / 10.0f)));
    }
    f.series.push_back(s);
  }
  f.references = {{"greedy", 0.6f}};
  f.markers = true;
  return f;
}

// Black lines, anti-aliased over two pixels; every palette colour has a channel above 150.
bool dark(const cv::Vec3b& p) { return p[0] < 150 && p[1] < 150 && p[2] < 150; }

// The plot box: the outermost long dark horizontal and vertical lines of pixels (the axes
// and the box's other two sides; grid lines are light grey, reference lines dashed).
struct PixelBox {
  int left = -1, right = -1, top = -1, bottom = -1;
};

int longest_dark_run(const cv::Mat& image, int fixed, bool along_row) {
  int best = 0, run = 0;
  const int n = along_row ? image.cols : image.rows;
  for (int i = 0; i < n; ++i) {
    const cv::Vec3b& p = along_row ? image.at<cv::Vec3b>(fixed, i) : image.at<cv::Vec3b>(i, fixed);
    run = dark(p) ? run + 1 : 0;
    best = std::max(best, run);
  }
  return best;
}

PixelBox find_plot_box(const cv::Mat& image) {
  PixelBox box;
  for (int y = 0; y < image.rows; ++y)
    if (longest_dark_run(image, y, true) > image.cols / 2) {
      if (box.top < 0) box.top = y;
      box.bottom = y;
    }
  for (int x = 0; x < image.cols; ++x)
    if (longest_dark_run(image, x, false) > image.rows / 2) {
      if (box.left < 0) box.left = x;
      box.right = x;
    }
  return box;
}

// Pixels within the plot box close to `c` (anti-aliasing blends edges, not the lines' cores).
int pixels_of_colour(const cv::Mat& image, const PixelBox& box, const PlotColour& c) {
  int count = 0;
  for (int y = box.top + 3; y < box.bottom - 2; ++y)
    for (int x = box.left + 3; x < box.right - 2; ++x) {
      const cv::Vec3b& p = image.at<cv::Vec3b>(y, x);  // BGR
      if (std::abs(p[2] - c.r) < 25 && std::abs(p[1] - c.g) < 25 && std::abs(p[0] - c.b) < 25)
        ++count;
    }
  return count;
}

int non_white_pixels(const cv::Mat& image) {
  int count = 0;
  for (int y = 0; y < image.rows; ++y)
    for (int x = 0; x < image.cols; ++x) {
      const cv::Vec3b& p = image.at<cv::Vec3b>(y, x);
      if (p[0] < 240 || p[1] < 240 || p[2] < 240) ++count;
    }
  return count;
}

// The SVG's text with PLplot's character entities (&#xHH;) decoded and the markup dropped.
std::string svg_text(const std::string& svg) {
  std::string out;
  bool in_tag = false;
  for (size_t i = 0; i < svg.size(); ++i) {
    if (svg[i] == '<') in_tag = true;
    if (!in_tag && svg.compare(i, 3, "&#x") == 0) {
      const size_t end = svg.find(';', i);
      const unsigned cp = std::stoul(svg.substr(i + 3, end - i - 3), nullptr, 16);
      if (cp < 0x80) {
        out += static_cast<char>(cp);
      } else if (cp < 0x800) {
        out += static_cast<char>(0xC0 | (cp >> 6));
        out += static_cast<char>(0x80 | (cp & 0x3F));
      } else {
        out += static_cast<char>(0xE0 | (cp >> 12));
        out += static_cast<char>(0x80 | ((cp >> 6) & 0x3F));
        out += static_cast<char>(0x80 | (cp & 0x3F));
      }
      i = end;
      continue;
    }
    if (!in_tag && svg[i] != '\n') out += svg[i];
    if (svg[i] == '>') in_tag = false;
  }
  return out;
}

TEST(Plot, BoxPlotIsAPngOfTheSettingsSizeWithAxesAndBoxesInTheirSeriesColours) {
  const std::vector<std::string> files = write_plot(nrme_figure(), out_base("nrme"));
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0], out_base("nrme") + ".png");
  EXPECT_EQ(files[1], out_base("nrme") + ".svg");
  const cv::Mat png = cv::imread(files[0], cv::IMREAD_COLOR);
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, 800);
  EXPECT_EQ(png.rows, 560);
  EXPECT_GT(non_white_pixels(png), 800 * 560 / 20);

  const PixelBox box = find_plot_box(png);
  EXPECT_GT(box.left, 0);
  EXPECT_LT(box.left, 800 / 4);  // the y axis near the left, the x axis near the bottom
  EXPECT_GT(box.bottom, 560 * 3 / 4);
  EXPECT_GT(box.right - box.left, 800 / 2);
  EXPECT_GT(box.bottom - box.top, 560 / 2);

  const PlotSettings settings;
  for (int k = 0; k < 3; ++k)
    EXPECT_GT(pixels_of_colour(png, box, settings.palette[k]), 300) << "series " << k;
  // The fourth colour belongs to no series here.
  EXPECT_EQ(pixels_of_colour(png, box, settings.palette[3]), 0);
}

TEST(Plot, SvgIsTextNamingTitleAxesGroupsAndLegend) {
  const std::vector<std::string> files = write_plot(nrme_figure(), out_base("nrme-svg"));
  const std::string svg = read_bytes(files[1]);
  ASSERT_FALSE(svg.empty());
  EXPECT_TRUE(svg.rfind("<?xml", 0) == 0 || svg.rfind("<svg", 0) == 0);
  EXPECT_TRUE(contains(svg, "</svg>"));
  const std::string text = svg_text(svg);
  for (const char* label : {"NRME per occlusion level", "occlusion", "NRME", "FP(All)", "FP(Vis)",
                            "FP(Vis)+SHR", "paper: 0.05 ± ω", "1 %", "25 %"})
    EXPECT_TRUE(contains(text, label));
}

TEST(Plot, LinePlotHasAxesAndLinesInTheirSeriesColours) {
  PlotSettings settings;
  settings.width = 640;
  settings.height = 480;
  const std::vector<std::string> files = write_plot(learning_curve(), out_base("curve"), settings);
  const cv::Mat png = cv::imread(files[0], cv::IMREAD_COLOR);
  ASSERT_FALSE(png.empty());
  EXPECT_EQ(png.cols, 640);
  EXPECT_EQ(png.rows, 480);
  const PixelBox box = find_plot_box(png);
  EXPECT_GT(box.left, 0);
  EXPECT_GT(box.bottom, 480 * 3 / 4);
  for (int k = 0; k < 2; ++k)
    EXPECT_GT(pixels_of_colour(png, box, settings.palette[k]), 300) << "series " << k;
  EXPECT_EQ(pixels_of_colour(png, box, settings.palette[2]), 0);
  const std::string text = svg_text(read_bytes(files[1]));
  for (const char* label : {"policy training", "episode", "mean reward", "SP 1", "SP 2", "greedy"})
    EXPECT_TRUE(contains(text, label));
}

TEST(Plot, AnEmptySeriesAtAGroupDrawsNoBox) {
  BoxPlotFigure f;
  f.title = "one method measured";
  f.groups = {"1 %", "4 %"};
  f.series = {"measured", "not run"};
  f.values = {{{0.1f, 0.2f, 0.3f}, {}}, {{0.2f, 0.3f, 0.4f}, {}}};
  const cv::Mat png = cv::imread(write_plot(f, out_base("empty-series"))[0], cv::IMREAD_COLOR);
  const PixelBox box = find_plot_box(png);
  const PlotSettings settings;
  EXPECT_GT(pixels_of_colour(png, box, settings.palette[0]), 100);
  EXPECT_EQ(pixels_of_colour(png, box, settings.palette[1]), 0);  // in the legend only
}

TEST(Plot, TheSameFigureGivesTheSameFiles) {
  const std::vector<std::string> a = write_plot(nrme_figure(), out_base("same-a"));
  const std::vector<std::string> b = write_plot(nrme_figure(), out_base("same-b"));
  for (size_t i = 0; i < 2; ++i) {
    EXPECT_FALSE(read_bytes(a[i]).empty());
    EXPECT_EQ(read_bytes(a[i]), read_bytes(b[i])) << a[i];
  }
  const std::vector<std::string> c = write_plot(learning_curve(), out_base("same-c"));
  const std::vector<std::string> d = write_plot(learning_curve(), out_base("same-d"));
  EXPECT_EQ(read_bytes(c[1]), read_bytes(d[1]));
}

TEST(Plot, ConcurrentCallsAreSerialisedAndQuiet) {
  const std::string expected = read_bytes(write_plot(nrme_figure(), out_base("serial"))[0]);
  testing::internal::CaptureStderr();
  testing::internal::CaptureStdout();
  std::vector<std::future<std::vector<std::string>>> runs;
  for (int i = 0; i < 4; ++i)
    runs.push_back(std::async(std::launch::async, [i] {
      return write_plot(nrme_figure(), out_base("parallel-" + std::to_string(i)));
    }));
  for (auto& run : runs) EXPECT_EQ(read_bytes(run.get()[0]), expected);
  EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
  EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
}

template <typename Figure>
void expect_invalid(const Figure& figure, const std::string& message) {
  try {
    write_plot(figure, out_base("invalid"));
    ADD_FAILURE() << "no error for: " << message;
  } catch (const std::invalid_argument& e) {
    EXPECT_TRUE(contains(e.what(), message));
  }
}

TEST(Plot, BoxPlotWithNothingToDrawOrMismatchedValuesIsRefused) {
  BoxPlotFigure f = nrme_figure();
  f.groups.clear();
  expect_invalid(f, "no groups");
  f = nrme_figure();
  f.series.clear();
  expect_invalid(f, "no series");
  f = nrme_figure();
  f.values.pop_back();
  expect_invalid(f, "values has 4 groups, the figure names 5");
  f = nrme_figure();
  f.values[2].pop_back();
  expect_invalid(f, "values of group '9 %' has 2 series, the figure names 3");
  f = nrme_figure();
  for (auto& group : f.values)
    for (auto& series : group) series.clear();
  expect_invalid(f, "no values");
  f = nrme_figure();
  f.values[1][2][5] = std::nanf("");
  expect_invalid(f, "NaN or infinity in series 'FP(Vis)+SHR' at group '4 %'");
  f = nrme_figure();
  f.references[0].y = INFINITY;
  expect_invalid(f, "reference 'paper: 0.05 ± ω'");
  f = nrme_figure();
  f.series.resize(8, "more");
  for (auto& group : f.values) group.resize(8, {0.1f});
  expect_invalid(f, "8 series but the palette has 7 colours");
}

TEST(Plot, LinePlotWithNothingToDrawOrMismatchedValuesIsRefused) {
  LinePlotFigure f = learning_curve();
  f.series.clear();
  expect_invalid(f, "no series");
  f = learning_curve();
  f.series[1].y.pop_back();
  expect_invalid(f, "series 'SP 2' has 41 x values and 40 y values");
  f = learning_curve();
  for (auto& s : f.series) s.x.clear(), s.y.clear();
  expect_invalid(f, "no values");
  f = learning_curve();
  f.series[0].y[3] = std::nanf("");
  expect_invalid(f, "NaN or infinity in series 'SP 1' y");
}

TEST(Plot, SettingsOutOfRangeAreRefused) {
  PlotSettings settings;
  settings.width = 0;
  EXPECT_THROW(write_plot(nrme_figure(), out_base("bad-size"), settings), std::invalid_argument);
  settings = {};
  settings.palette[1].g = 300;
  EXPECT_THROW(write_plot(nrme_figure(), out_base("bad-colour"), settings), std::invalid_argument);
}

TEST(Plot, AnUnwritableFolderNamesTheFile) {
  const std::string base = "/nonexistent-shr-folder/fig7";
  try {
    write_plot(nrme_figure(), base);
    ADD_FAILURE() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_TRUE(contains(e.what(), base + ".png"));
  }
}

}  // namespace
}  // namespace shr
