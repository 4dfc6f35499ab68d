// A real photo made into a sample the engine registers: the face box (detected, or given),
// the crop a heatmap network sees, and the user's FP-net and NFP-net maps of it
// (torchscript_detector.h).
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "shr/data/sample.h"
#include "shr/detection/torchscript_detector.h"

namespace shr {

// Throws std::invalid_argument naming the description file when `fp` is not an FP-net or
// `nfp` not an NFP-net.
void check_detector_pair(const TorchScriptDetector& fp, const TorchScriptDetector& nfp);

// Runs both networks on `crop` (image pixels; it may leave the image) of the sample's image
// and gives the sample their maps, whose transforms map onto the sample's image. With a
// `roll` (radians, face_detector.h's face_roll), the square is turned by it about its centre,
// so that a face rolled by that much is upright in the networks' view; the maps' transforms
// carry the rotation (a full affine onto the image). Throws as photo_sample does.
void detect_maps(Sample& sample, const cv::Rect& crop, const TorchScriptDetector& fp,
                 const TorchScriptDetector& nfp, float roll = 0);

// The crop's pixel (u, v) to the image point it shows: the square `crop` turned by `roll`
// about its centre (the identity's offset for roll 0).
Eigen::Matrix<float, 2, 3> crop_to_image(const cv::Rect& crop, float roll);

// The whole photo, FP-net's and NFP-net's maps of its `crop` (network_crop,
// face_detection.h), and the landmark box (given, or predicted from a face box) as the ROI
// (ω): all in the photo's own pixels, so that a registration, a trace and the viewer speak
// of the photo, not of the networks' crop. Throws as
// check_detector_pair does, std::invalid_argument for an empty box, std::runtime_error when a
// network fails.
Sample photo_sample(const cv::Mat& rgb, const std::string& id, const cv::Rect2f& landmark_box,
                    const cv::Rect& crop, const TorchScriptDetector& fp,
                    const TorchScriptDetector& nfp, float roll = 0);

}  // namespace shr
