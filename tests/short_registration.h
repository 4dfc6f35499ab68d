// A fixture of the evaluation's tests: a synthetic face (16 % occluded) registered by the greedy
// policy in one short iteration, whose trace the tests then set by hand.
#pragma once

#include <gtest/gtest.h>

#include <optional>

#include "shr/registration/registration_setup.h"
#include "shr/synthetic/synthetic_world.h"
#include "test_support.h"

namespace shr::test {

class ShortRegistration : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!default_model()) GTEST_SKIP() << "the default model (npm package) is not available here";
    SynthConfig c;
    c.occlusion_levels = {0.16f};
    sample_ = synthesize(*default_model(), "default", c, 41, 0);
    model_.emplace(setup_.model_for(sample_));
    RefinementParams p;
    p.iterations = 1;
    p.steps = 5;
    GreedyPolicy greedy;
    trace_ = refine(setup_.input_for(sample_, *model_), greedy, p);
  }
  RegistrationSetup setup_{{}, {PolicyKind::Greedy}};
  Sample sample_;
  std::optional<RegistrationModel> model_;
  Trace trace_;
};

}  // namespace shr::test
