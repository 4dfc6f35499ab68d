#include "shr/detection/photo_sample.h"

#include <nlohmann/json.hpp>
#include <cmath>
#include <opencv2/imgproc.hpp>
#include <stdexcept>

#include "shr/data/face_detection.h"

namespace shr {

void check_detector_pair(const TorchScriptDetector& fp, const TorchScriptDetector& nfp) {
  if (!fp.description().fp)
    throw std::invalid_argument(fp.path() + ": describes an NFP-net, not an FP-net");
  if (nfp.description().fp)
    throw std::invalid_argument(nfp.path() + ": describes an FP-net, not an NFP-net");
}

Eigen::Matrix<float, 2, 3> crop_to_image(const cv::Rect& crop, float roll) {
  const float c = std::cos(roll), s = std::sin(roll), half = 0.5f * static_cast<float>(crop.width);
  Eigen::Matrix<float, 2, 3> m;
  m.leftCols<2>() << c, -s, s, c;
  const Eigen::Vector2f centre(static_cast<float>(crop.x) + half, static_cast<float>(crop.y) + half);
  m.col(2) = centre - m.leftCols<2>() * Eigen::Vector2f(half, half);
  return m;
}

void detect_maps(Sample& s, const cv::Rect& crop, const TorchScriptDetector& fp,
                 const TorchScriptDetector& nfp, float roll) {
  check_detector_pair(fp, nfp);
  if (!std::isfinite(roll)) throw std::invalid_argument("the crop's roll is not finite");
  const Eigen::Matrix<float, 2, 3> to_image = crop_to_image(crop, roll);
  cv::Mat pixels;
  if (roll == 0) {
    pixels = crop_with_border(s.image, crop);  // whole pixels: no resampling
  } else {
    cv::Mat m(2, 3, CV_64F);
    for (int r = 0; r < 2; ++r)
      for (int k = 0; k < 3; ++k) m.at<double>(r, k) = to_image(r, k);
    cv::warpAffine(s.image, pixels, m, crop.size(), cv::INTER_LINEAR | cv::WARP_INVERSE_MAP,
                   cv::BORDER_CONSTANT, cv::Scalar::all(0));
  }
  const auto onto_image = [&](ConfidenceMaps maps) {
    const Eigen::Matrix<float, 2, 3> to_crop = maps.map_to_image;
    maps.map_to_image.leftCols<2>() = to_image.leftCols<2>() * to_crop.leftCols<2>();
    maps.map_to_image.col(2) = to_image.leftCols<2>() * to_crop.col(2) + to_image.col(2);
    return maps;
  };
  DetectorOutput fp_out = fp.run(pixels);
  s.fp_maps = onto_image(std::move(fp_out.maps));
  s.fp_feature = std::move(fp_out.feature);
  s.nfp_maps = onto_image(nfp.run(pixels).maps);
  nlohmann::json p = nlohmann::json::parse(s.provenance, nullptr, false);
  if (!p.is_object()) p = nlohmann::json::object();
  p["maps"] = {{"fp_net", fp.path()},
               {"nfp_net", nfp.path()},
               {"crop", {crop.x, crop.y, crop.width, crop.height}}};
  if (roll != 0) p["maps"]["crop_roll"] = roll;
  if (fp.flip_test()) p["maps"]["flip_test"] = true;
  if (!fp.description().visibility.empty()) p["maps"]["visibility"] = fp.description().visibility;
  if (!fp.description().references.empty()) p["maps"]["references"] = fp.description().references;
  if (!fp.description().policy.empty()) p["maps"]["policy"] = fp.description().policy;
  s.provenance = p.dump();
}

Sample photo_sample(const cv::Mat& rgb, const std::string& id, const cv::Rect2f& box,
                    const cv::Rect& crop, const TorchScriptDetector& fp,
                    const TorchScriptDetector& nfp, float roll) {
  if (!(box.width >= 1 && box.height >= 1)) throw std::invalid_argument("the face box is empty");
  Sample s;
  s.id = id;
  s.image = rgb.clone();
  detect_maps(s, crop, fp, nfp, roll);
  s.roi = box;
  return s;
}

}  // namespace shr
