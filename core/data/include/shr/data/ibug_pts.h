// 300-W / iBUG landmark files (.pts) and the photos beside them.
#pragma once

#include <Eigen/Core>
#include <string>

#include "shr/data/sample.h"

namespace shr {

// The points of a .pts file, with or without the standard header
// ("version: 1", "n_points: N", "{" ... "}"), converted from the file's 1-based pixel
// coordinates to ours (origin at the top-left pixel's centre); `expected` of them (the 68 of
// the iBUG markup unless told: FP-net+SHR's 19 FPs are written as .pts files too). Throws
// std::runtime_error naming the file and the line on anything malformed.
Eigen::Matrix2Xf read_pts(const std::string& path, int expected = kNumIbug);

// Writes points (ours, 0-based; any positive count, n_points says it) as a 300-W .pts file
// (the header, 1-based coordinates), atomically; throws std::runtime_error naming the file
// when it cannot be written, std::invalid_argument when a point is not finite.
void write_pts(const std::string& path, const Eigen::Matrix2Xf& points);

// The photo beside NAME.pts: NAME.jpg, .jpeg or .png; throws std::runtime_error naming the
// .pts file when there is none.
std::string pts_image(const std::string& pts_path);

// A Sample from NAME.pts and the image beside it (NAME.jpg, .jpeg or .png): ground-truth FPs
// and NFPs, the ROI from them, no maps, pose or visibility.
Sample read_pts_sample(const std::string& pts_path);

}  // namespace shr
