// A fixture for the registration tests: synthetic faces of the default model at up to 45°
// yaw, with the shipped visibility model; skipped where the model's npm package is missing.
#pragma once

#include <gtest/gtest.h>

#include <optional>

#include "shr/registration/hypothesis.h"
#include "shr/registration/visibility.h"
#include "shr/synthetic/synthetic_world.h"
#include "test_support.h"

namespace shr::test {

class SyntheticFaces : public ::testing::Test {
 protected:
  void SetUp() override {
    model_ = test::default_model();
    if (!model_) GTEST_SKIP() << "the default model (npm package) is not available here";
    visibility_ = default_visibility_model();
  }
  Sample sample(uint64_t seed, int index, float occlusion = 0.16f) const {
    SynthConfig c;
    c.occlusion_levels = {occlusion};
    c.pose.yaw_max = 45;
    return synthesize(*model_, "default", c, seed, index);
  }
  RegistrationModel registration_model(const Sample& s) const {
    return RegistrationModel(*model_, model_->shape(s.truth->identity, s.truth->expression));
  }
  std::optional<FaceModel> model_;
  VisibilityModel visibility_;
};

}  // namespace shr::test
