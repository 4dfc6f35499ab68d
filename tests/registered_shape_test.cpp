#include "shr/registration/registered_shape.h"

#include <gtest/gtest.h>

#include <random>

#include "shr/model/face_model_io.h"
#include "shr/registration/refinement.h"
#include "shr/registration/trace_io.h"
#include "test_support.h"

namespace shr {
namespace {

// A face of the ICT model with a known identity, seen at a known pose: its FPs are the
// detections, those of the nose and mouth are judged occluded.
class RegisteredShapeTest : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto path = test::ict_model_path();
    SHR_SKIP_WITHOUT(path, "../shared/models/ict-facekit");
    model_ = load_face_model(path->string());
    std::mt19937 rng(3);
    std::normal_distribution<float> unit;
    Eigen::VectorXf alpha(model_->identity->size());
    for (auto& a : alpha) a = 1.5f * unit(rng);
    pose_ = WeakPerspective::from_angles(2.5f, 20, -5, 4, {320, 300});
    truth_ = pose_.project(model_->fp_points(model_->shape(alpha)));
    trace_.sp_fps = {6, 11, 18};
    trace_.detected_fps = truth_;
    trace_.visible.fill(true);
    for (int k = 12; k <= 17; ++k) trace_.visible[k] = false;
    trace_.init.positions = Eigen::Matrix2Xf(2, 3);
    for (int j = 0; j < 3; ++j) trace_.init.positions.col(j) = truth_.col(trace_.sp_fps[j]);
    trace_.best.valid = true;
  }
  float hidden_error(const Eigen::Matrix2Xf& fps) const {
    float e = 0;
    for (int k = 12; k <= 17; ++k) e += (fps.col(k) - truth_.col(k)).norm();
    return e / 6;
  }
  std::optional<FaceModel> model_;
  WeakPerspective pose_;
  Eigen::Matrix2Xf truth_;
  Trace trace_;
};

// The hidden FPs come from the visible ones and the SPs: the personalised shape puts them
// nearer their true place than the mean shape fitted to the same points does.
TEST_F(RegisteredShapeTest, PutsTheHiddenFPsNearerThanTheMeanShape) {
  const RegistrationModel mean(*model_, model_->mean);
  Eigen::Matrix2Xf x(2, kNumFPs);
  Eigen::Matrix3Xf y(3, kNumFPs);
  int n = 0;
  for (int k = 0; k < kNumFPs; ++k)
    if (trace_.visible[k]) x.col(n) = truth_.col(k), y.col(n++) = mean.fps.col(k);
  trace_.best.pose = fit_weak_perspective(x.leftCols(n), y.leftCols(n));
  const float mean_error = hidden_error(registered_fps(mean, trace_));
  trace_.shape = fit_registered_shape(mean, trace_, RefinementParams{}.shape);
  ASSERT_TRUE(trace_.shape.has_value());
  EXPECT_EQ(trace_.shape->identity.size(), model_->identity->size());
  const float fitted_error = hidden_error(registered_fps(mean, trace_));
  EXPECT_LT(fitted_error, 0.97f * mean_error) << "pixels; the mean shape's: " << mean_error;
  EXPECT_GT(mean_error, 1.0f) << "the identity is far enough from the mean to tell";
}

TEST_F(RegisteredShapeTest, TooFewPointsFitNothingAndTheTraceKeepsTheFit) {
  const RegistrationModel mean(*model_, model_->mean);
  Trace few = trace_;
  few.visible.fill(false);
  EXPECT_FALSE(fit_registered_shape(mean, few).has_value()) << "3 SPs alone";
  trace_.shape = fit_registered_shape(mean, trace_);
  ASSERT_TRUE(trace_.shape.has_value());
  trace_.fp_all.valid = trace_.fp_vis.valid = trace_.initial.valid = true;
  trace_.init.median = Eigen::Matrix2Xf(2, 0);
  const auto path = test::scratch_dir() / "shape.trace.json";
  write_trace(path.string(), trace_);
  const Trace r = read_trace(path.string());
  ASSERT_TRUE(r.shape.has_value());
  EXPECT_TRUE(r.shape->identity.isApprox(trace_.shape->identity, 1e-5f));
  EXPECT_TRUE(r.shape->fps.isApprox(trace_.shape->fps, 1e-5f));
  EXPECT_EQ(r.shape->expression.size(), trace_.shape->expression.size());
}

}  // namespace
}  // namespace shr
