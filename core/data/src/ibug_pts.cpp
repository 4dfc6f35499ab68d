#include "shr/data/ibug_pts.h"

#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "shr/common/atomic_file.h"
#include "shr/common/excerpt.h"
#include "shr/common/input_file.h"
#include "shr/common/limits.h"
#include "shr/data/image_file.h"

namespace shr {

namespace {

std::string trim(const std::string& s) {
  const size_t a = s.find_first_not_of(" \t\r\n");
  if (a == std::string::npos) return {};
  return s.substr(a, s.find_last_not_of(" \t\r\n") - a + 1);
}

}  // namespace

Eigen::Matrix2Xf read_pts(const std::string& path, int expected) {
  const std::optional<std::string> text = read_input_file(path, limits::kMaxPtsFileBytes, "a .pts file");
  if (!text) throw std::runtime_error(path + ": cannot open");
  std::istringstream in(*text);
  std::vector<Eigen::Vector2f> points;
  int declared = -1;
  std::string line;
  for (int number = 1; std::getline(in, line); ++number) {
    line = trim(line);
    if (line.empty() || line == "{" || line == "}" || line.rfind("version:", 0) == 0) continue;
    const std::string where = path + ":" + std::to_string(number) + ": ";
    if (line.rfind("n_points:", 0) == 0) {
      try {
        declared = std::stoi(line.substr(9));
      } catch (const std::exception&) {
        throw std::runtime_error(where + "bad n_points");
      }
      continue;
    }
    std::istringstream s(line);
    Eigen::Vector2f p;
    std::string rest;
    if (!(s >> p.x() >> p.y()) || (s >> rest) || !p.allFinite()) {
      throw std::runtime_error(where + "expected two numbers, got '" + excerpt(line) + "'");
    }
    points.emplace_back(p - Eigen::Vector2f::Ones());  // 1-based pixel centres
  }
  if (declared >= 0 && declared != static_cast<int>(points.size())) {
    throw std::runtime_error(path + ": n_points says " + std::to_string(declared) +
                             ", the file has " + std::to_string(points.size()));
  }
  if (static_cast<int>(points.size()) != expected) {
    throw std::runtime_error(path + ": " + std::to_string(points.size()) + " points, expected " +
                             (expected == kNumIbug ? "the 68 of the iBUG markup" : std::to_string(expected)));
  }
  Eigen::Matrix2Xf out(2, expected);
  for (int i = 0; i < expected; ++i) out.col(i) = points[i];
  return out;
}

void write_pts(const std::string& path, const Eigen::Matrix2Xf& points) {
  if (points.cols() == 0 || !points.allFinite())
    throw std::invalid_argument(path + ": a .pts file takes one or more finite points");
  write_file_atomically(path, [&](std::ostream& out) {
    out << "version: 1\nn_points:  " << points.cols() << "\n{\n";
    char line[64];
    for (Eigen::Index i = 0; i < points.cols(); ++i) {
      std::snprintf(line, sizeof line, "%.3f %.3f\n", points(0, i) + 1.0f, points(1, i) + 1.0f);
      out << line;
    }
    out << "}\n";
  });
}

std::string pts_image(const std::string& pts_path) {
  namespace fs = std::filesystem;
  for (const char* ext : {".jpg", ".jpeg", ".png", ".JPG", ".PNG"}) {
    const fs::path image = fs::path(pts_path).replace_extension(ext);
    if (fs::exists(image)) return image.string();
  }
  throw std::runtime_error(pts_path + ": no image beside it (" +
                           fs::path(pts_path).stem().string() + ".jpg or .png)");
}

Sample read_pts_sample(const std::string& pts_path) {
  const Eigen::Matrix2Xf ibug = read_pts(pts_path);
  Sample s;
  s.id = std::filesystem::path(pts_path).stem().string();
  const std::string image = pts_image(pts_path);
  s.image = read_rgb_image(image);
  if (s.image.empty()) throw std::runtime_error(image + ": not an image OpenCV can read");
  GroundTruth truth;
  truth.fps = fps_from_ibug68(ibug);
  truth.nfps = nfps_from_ibug68(ibug);
  s.roi = landmark_roi(truth.fps, truth.nfps);
  s.truth = std::move(truth);
  s.provenance = R"({"source": "300-W .pts"})";
  return s;
}

}  // namespace shr
