#include "shr/photo_sample.h"

#include <stdexcept>

#include "shr/face_detection.h"

namespace shr {

Sample photo_sample(const cv::Mat& rgb, const std::string& id, const cv::Rect& face,
                    const TorchScriptDetector& fp, const TorchScriptDetector& nfp, float context) {
  if (!fp.description().fp) throw std::invalid_argument("the FP-net's description says it is an NFP-net");
  if (nfp.description().fp) throw std::invalid_argument("the NFP-net's description says it is an FP-net");
  if (face.width < 1 || face.height < 1) throw std::invalid_argument("the face box is empty");
  const cv::Rect crop = face_crop_box(face, context);
  Sample s;
  s.id = id;
  s.image = crop_with_border(rgb, crop);
  s.fp_maps = fp.run(s.image).maps;
  s.nfp_maps = nfp.run(s.image).maps;
  s.roi = cv::Rect2f(face - crop.tl());  // ω from the face box until landmarks are known
  return s;
}

}  // namespace shr
