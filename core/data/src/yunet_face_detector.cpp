// YuNet through cv::FaceDetectorYN. One cv::FaceDetectorYN runs one image at a time (its
// network keeps the input), so a detector keeps a pool: a thread takes a free one or makes
// one, and gives it back.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <opencv2/imgproc.hpp>
#include <opencv2/objdetect/face.hpp>
#include <sstream>
#include <stdexcept>

#include "shr/common/asset_dir.h"
#include "shr/common/input_file.h"
#include "shr/common/limits.h"
#include "shr/common/sha256.h"
#include "shr/data/face_detector.h"

namespace shr {

namespace fs = std::filesystem;

std::string default_yunet_model() {
  return (fs::path(asset_dir()) / "face_detector" / "face_detection_yunet_2022mar.onnx").string();
}

namespace {

// YuNet's ONNX files are well under a megabyte; anything far larger is not one.
constexpr size_t kMaxYuNetFileBytes = size_t{64} << 20;

// The digest SHA256SUMS beside `file` gives it, or "" when there is no such line.
std::string recorded_digest(const fs::path& file) {
  std::ifstream sums(file.parent_path() / "SHA256SUMS");
  std::string line;
  while (std::getline(sums, line)) {
    std::istringstream words(line);
    std::string digest, name;
    if (words >> digest >> name && (name == file.filename().string() || name == "*" + file.filename().string()))
      return digest;
  }
  return "";
}

class YuNetFaceDetector : public FaceDetector {
 public:
  YuNetFaceDetector(std::string onnx, YuNetSettings settings)
      : path_(std::move(onnx)), settings_(settings) {
    const std::optional<std::string> bytes = read_input_file(path_, kMaxYuNetFileBytes, "a YuNet model");
    if (!bytes) throw std::runtime_error(path_ + ": cannot read the face detector's model (missing, or not permitted)");
    const std::string recorded = recorded_digest(path_);
    if (!recorded.empty() && sha256_hex(*bytes) != recorded)
      throw std::runtime_error(path_ + ": its sha256 is not the one SHA256SUMS beside it records (" +
                               recorded.substr(0, 12) + "...): the file is damaged or another file");
    if (path_ == default_yunet_model() && recorded.empty())
      throw std::runtime_error(path_ + ": the shipped face detector's SHA256SUMS is missing or does not name it");
    give_back(make());  // a file that is not YuNet fails here, not at the first photo
  }

  std::vector<FaceDetection> detect(const cv::Mat& rgb) const override {
    if (rgb.empty() || rgb.type() != CV_8UC3)
      throw std::invalid_argument("face detection takes an RGB image (8 bits, 3 channels)");
    cv::Ptr<cv::FaceDetectorYN> net = take();
    std::vector<FaceDetection> faces = run(*net, rgb, settings_.input_side);
    if (faces.empty() && std::max(rgb.cols, rgb.rows) > settings_.input_side)
      faces = run(*net, rgb, settings_.second_pass_side);
    give_back(net);
    return faces;
  }
  std::string name() const override { return path_ == default_yunet_model() ? "yunet" : path_; }
  FaceBoxOffsets offsets() const override { return kYuNetOffsets; }

 private:
  cv::Ptr<cv::FaceDetectorYN> make() const {
    cv::Ptr<cv::FaceDetectorYN> net;
    try {
      net = cv::FaceDetectorYN::create(path_, "", cv::Size(64, 64), settings_.score_threshold,
                                       settings_.nms_threshold);
      cv::Mat out;
      net->detect(cv::Mat(64, 64, CV_8UC3, cv::Scalar::all(0)), out);
      if (!out.empty() && (out.cols != 15 || out.type() != CV_32F)) throw std::runtime_error("");
    } catch (const std::exception& e) {
      throw std::runtime_error(path_ + ": not a YuNet face detector OpenCV can run (an ONNX file with "
                               "YuNet's outputs; OpenCV says: " + first_line(e.what()) + ")");
    }
    return net;
  }

  static std::string first_line(const std::string& what) {
    std::string s = what.substr(0, what.find('\n'));
    return s.empty() ? "its outputs are not YuNet's" : s;
  }

  // The faces at `side` pixels on the photo's larger side (never scaled up), in photo pixels.
  static std::vector<FaceDetection> run(cv::FaceDetectorYN& net, const cv::Mat& rgb, int side) {
    const double scale = std::min(1.0, static_cast<double>(side) / std::max(rgb.cols, rgb.rows));
    cv::Mat scaled = rgb, bgr;  // scaled first: a big photo's channels are swapped once it is small
    if (scale < 1) cv::resize(rgb, scaled, cv::Size(), scale, scale, cv::INTER_AREA);
    cv::cvtColor(scaled, bgr, cv::COLOR_RGB2BGR);
    net.setInputSize(bgr.size());
    cv::Mat out;
    net.detect(bgr, out);
    std::vector<FaceDetection> faces;
    const float back = static_cast<float>(1 / scale);
    for (int i = 0; i < out.rows; ++i) {
      const float* v = out.ptr<float>(i);
      if (!std::isfinite(v[0] + v[1] + v[2] + v[3] + v[14]) || v[2] <= 0 || v[3] <= 0) continue;
      FaceDetection f{{v[0] * back, v[1] * back, v[2] * back, v[3] * back}, {}, v[14]};
      for (int k = 0; k < 5; ++k) f.points.emplace_back(v[4 + 2 * k] * back, v[5 + 2 * k] * back);
      faces.push_back(std::move(f));
    }
    return faces;
  }

  cv::Ptr<cv::FaceDetectorYN> take() const {
    {
      std::lock_guard lock(mutex_);
      if (!pool_.empty()) {
        cv::Ptr<cv::FaceDetectorYN> net = pool_.back();
        pool_.pop_back();
        return net;
      }
    }
    return make();
  }
  void give_back(cv::Ptr<cv::FaceDetectorYN> net) const {
    std::lock_guard lock(mutex_);
    pool_.push_back(std::move(net));
  }

  std::string path_;
  YuNetSettings settings_;
  mutable std::mutex mutex_;
  mutable std::vector<cv::Ptr<cv::FaceDetectorYN>> pool_;
};

}  // namespace

std::unique_ptr<FaceDetector> yunet_face_detector(const std::string& onnx, YuNetSettings settings) {
  return std::make_unique<YuNetFaceDetector>(onnx, settings);
}

}  // namespace shr
