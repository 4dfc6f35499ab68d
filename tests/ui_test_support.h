// Helpers of the viewer's tests.
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <memory>
#include <opencv2/core.hpp>

#include "shr/ui/sample_source.h"
#include "shr/ui/view_state.h"
#include "test_support.h"

namespace shr::test {

// The viewer's built-in default source (the synthetic world's default sample), or null when
// the default model is not installed.
inline std::unique_ptr<ui::GeneratorSource> default_sample_source() {
  auto model = default_model();
  if (!model) return nullptr;
  return std::make_unique<ui::GeneratorSource>(std::move(*model), "default",
                                               ui::default_generator_config(),
                                               ui::kDefaultSampleSeed);
}

// A fixture: the default source's first sample, loaded and registered.
class DefaultScene : public ::testing::Test {
 protected:
  void SetUp() override {
    source_ = default_sample_source();
    if (!source_) GTEST_SKIP() << "the default model (npm package) is not available here";
    scene_ = source_->load(0);
    ASSERT_TRUE(scene_.registration) << scene_.note;
  }
  std::unique_ptr<ui::GeneratorSource> source_;
  ui::Scene scene_;
};

// The pixels of an RGB frame within 6 levels of `color` in every channel (a layer drawn at
// full opacity keeps its colour).
inline cv::Mat pixels_of(const cv::Mat& rgb, const std::array<float, 3>& color) {
  const cv::Scalar c(255 * color[0], 255 * color[1], 255 * color[2]);
  cv::Mat in;
  cv::inRange(rgb, c - cv::Scalar::all(6), c + cv::Scalar::all(6), in);
  return in;
}

// A view that draws nothing but what a test turns on, its lines at full opacity.
inline ui::ViewState bare_view() {
  ui::ViewState v;
  ui::Layers& l = v.layers;
  l.panels = l.image = l.mesh = l.landmarks = l.sps = l.occluders = false;
  l.mesh_opacity = l.shaded_opacity = 1.0f;
  return v;
}

}  // namespace shr::test
