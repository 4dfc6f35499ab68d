#include "shr/photo_sample.h"

#include <stdexcept>

#include "shr/face_detection.h"

namespace shr {

void check_detector_pair(const TorchScriptDetector& fp, const TorchScriptDetector& nfp) {
  if (!fp.description().fp)
    throw std::invalid_argument(fp.path() + ": describes an NFP-net, not an FP-net");
  if (nfp.description().fp)
    throw std::invalid_argument(nfp.path() + ": describes an FP-net, not an NFP-net");
}

Sample photo_sample(const cv::Mat& rgb, const std::string& id, const cv::Rect& face,
                    const cv::Rect& crop, const TorchScriptDetector& fp,
                    const TorchScriptDetector& nfp) {
  check_detector_pair(fp, nfp);
  if (face.width < 1 || face.height < 1) throw std::invalid_argument("the face box is empty");
  Sample s;
  s.id = id;
  s.image = crop_with_border(rgb, crop);
  s.fp_maps = fp.run(s.image).maps;
  s.nfp_maps = nfp.run(s.image).maps;
  s.roi = cv::Rect2f(face - crop.tl());  // ω from the face box until landmarks are known
  return s;
}

}  // namespace shr
