// Helpers of the viewer's tests.
#pragma once

#include <gtest/gtest.h>

#include <memory>

#include "shr/ui/sample_source.h"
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

}  // namespace shr::test
