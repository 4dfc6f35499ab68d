// Faces a tiny heatmap network learns in a few epochs, for the detector tests: a face-like
// layout (FPs in rows, NFPs along a jaw) shifted by `dx` and squeezed sideways by `squeeze`
// (a stand-in for a head turn), each FP a bright dot of its own colour on a dark photo.
#pragma once

#include <opencv2/imgproc.hpp>
#include <string>

#include "shr/data/sample.h"

namespace shr::test {

inline Sample dot_face(int index, float dx, float squeeze = 1.0f) {
  Sample s;
  s.id = "dots_" + std::to_string(index);
  s.image = cv::Mat(160, 160, CV_8UC3, cv::Scalar(30, 30, 30));
  GroundTruth t;
  t.fps.resize(2, kNumFPs);
  t.nfps.resize(2, kNumNFPs);
  for (int k = 0; k < kNumFPs; ++k)
    t.fps.col(k) << 75.0f + dx + squeeze * (12.0f * (k % 6) - 30), 50.0f + 12.0f * (k / 6);
  for (int k = 0; k < kNumNFPs; ++k)
    t.nfps.col(k) << 80.0f + dx + squeeze * (4.0f * k - 40), 110.0f - 0.1f * (k - 10) * (k - 10);
  for (int k = 0; k < kNumFPs; ++k)
    cv::circle(s.image, cv::Point(cvRound(t.fps(0, k)), cvRound(t.fps(1, k))), 2,
               cv::Scalar(255, 40 + 11 * k, 255 - 11 * k), cv::FILLED);
  s.truth = t;
  s.roi = landmark_roi(t.fps, t.nfps);
  return s;
}

}  // namespace shr::test
