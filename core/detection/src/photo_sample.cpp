#include "shr/detection/photo_sample.h"

#include <nlohmann/json.hpp>
#include <stdexcept>

#include "shr/data/face_detection.h"

namespace shr {

void check_detector_pair(const TorchScriptDetector& fp, const TorchScriptDetector& nfp) {
  if (!fp.description().fp)
    throw std::invalid_argument(fp.path() + ": describes an NFP-net, not an FP-net");
  if (nfp.description().fp)
    throw std::invalid_argument(nfp.path() + ": describes an FP-net, not an NFP-net");
}

void detect_maps(Sample& s, const cv::Rect& crop, const TorchScriptDetector& fp,
                 const TorchScriptDetector& nfp) {
  check_detector_pair(fp, nfp);
  const cv::Mat pixels = crop_with_border(s.image, crop);
  const auto onto_image = [&](ConfidenceMaps maps) {
    maps.map_to_image.col(2) += Eigen::Vector2f(static_cast<float>(crop.x), static_cast<float>(crop.y));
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
  if (!fp.description().visibility.empty()) p["maps"]["visibility"] = fp.description().visibility;
  if (!fp.description().references.empty()) p["maps"]["references"] = fp.description().references;
  if (!fp.description().policy.empty()) p["maps"]["policy"] = fp.description().policy;
  s.provenance = p.dump();
}

Sample photo_sample(const cv::Mat& rgb, const std::string& id, const cv::Rect2f& box,
                    const cv::Rect& crop, const TorchScriptDetector& fp,
                    const TorchScriptDetector& nfp) {
  if (!(box.width >= 1 && box.height >= 1)) throw std::invalid_argument("the face box is empty");
  Sample s;
  s.id = id;
  s.image = rgb.clone();
  detect_maps(s, crop, fp, nfp);
  s.roi = box;
  return s;
}

}  // namespace shr
