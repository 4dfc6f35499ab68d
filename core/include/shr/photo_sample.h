// A real photo made into a sample the engine registers: the face box (detected, or given),
// the crop a heatmap network sees, and the user's FP-net and NFP-net maps of it
// (torchscript_detector.h). In shr_learn: it needs libtorch.
#pragma once

#include <opencv2/core.hpp>
#include <string>

#include "shr/sample.h"
#include "shr/torchscript_detector.h"

namespace shr {

// The crop of `face_crop_box(face, context)` (face_detection.h), its H_a and H_b, and the
// face box as the ROI (ω), in crop pixels. Throws std::invalid_argument when `fp` is not an
// FP-net or `nfp` not an NFP-net, std::runtime_error when a network fails.
Sample photo_sample(const cv::Mat& rgb, const std::string& id, const cv::Rect& face,
                    const TorchScriptDetector& fp, const TorchScriptDetector& nfp,
                    float context = 1.4f);

}  // namespace shr
