#include "shr/model/shape_fitting.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <Eigen/QR>
#include <cmath>
#include <random>

#include "shr/model/face_model_io.h"
#include "shr/data/sample.h"
#include "shr/model/projected_model.h"
#include "test_support.h"

namespace shr {
namespace {

constexpr float kDeg = static_cast<float>(M_PI) / 180.0f;

// A head-like ellipsoid grid (latitude -70..60°, azimuth -150..150°, 5° apart) with a nose
// ridge in front, the landmark table of a face on it (contour NFPs on candidate lines of
// constant latitude from the cheek round to the back), and random smooth identity (6) and
// expression (3) bases of displacement fields quadratic and cubic in x and y: fields a
// weak-perspective pose cannot imitate over the face (no constant or linear part; z, nearly
// constant there, takes no part), apart from each other, so the coefficients are
// identifiable from the 40 landmarks.
class EllipsoidHead {
 public:
  static constexpr int kRows = 27, kCols = 61;
  static int at(float lat, float az) {
    return static_cast<int>(std::lround((lat + 70) / 5)) * kCols +
           static_cast<int>(std::lround((az + 150) / 5));
  }

  static FaceModel model() {
    FaceModel m;
    m.name = m.source = "ellipsoid head";
    m.mean.resize(3, kRows * kCols + 4);
    for (int r = 0; r < kRows; ++r) {
      for (int c = 0; c < kCols; ++c) {
        const float lat = (-70.0f + 5 * r) * kDeg, az = (-150.0f + 5 * c) * kDeg;
        m.mean.col(r * kCols + c) << 75 * std::sin(az) * std::cos(lat), 100 * std::sin(lat),
            90 * std::cos(az) * std::cos(lat);
      }
    }
    const int ridge = kRows * kCols;  // nose ridge, top to tip
    for (int k = 0; k < 4; ++k) m.mean.col(ridge + k) << 0, 30 - 12 * k, 92 + 6 * k;
    m.triangles.resize(3, 2 * (kRows - 1) * (kCols - 1));
    int t = 0;
    for (int r = 0; r + 1 < kRows; ++r) {
      for (int c = 0; c + 1 < kCols; ++c) {
        const int a = r * kCols + c;
        m.triangles.col(t++) << a, a + kCols, a + 1;
        m.triangles.col(t++) << a + 1, a + kCols, a + kCols + 1;
      }
    }
    auto& fp = m.landmarks.fp;
    fp = {{{at(30, -40)}, {at(35, -25)}, {at(30, -10)}, {at(30, 10)}, {at(35, 25)},
           {at(30, 40)}, {at(15, -40)}, {at(15, -30), at(20, -25)}, {at(15, -15)},
           {at(15, 15)}, {at(15, 30), at(20, 25)}, {at(15, 40)}, {at(-10, -10)},
           {ridge + 3}, {at(-10, 10)}, {at(-30, -20)}, {at(-30, 0), at(-35, 0)},
           {at(-30, 20)}, {at(-65, 0)}}};
    for (int i = 0; i < 17; ++i) {
      // Jaw 1-17: up the subject's right at 0° latitude, down to the chin at -65°, up again.
      const float lat = -65.0f + 65.0f * std::abs(i - 8) / 8.0f;
      const float side = i < 8 ? -1.0f : 1.0f;
      if (i == 8) {
        m.landmarks.nfp[i] = {at(-65, 0)};
        continue;
      }
      for (float az = 30; az <= 150; az += 5) m.landmarks.nfp[i].push_back(at(lat, side * az));
    }
    for (int k = 0; k < 4; ++k) m.landmarks.nfp[17 + k] = {ridge + k};
    m.identity = basis(m.mean, 6, 4.0f, false, 11);
    m.expression = basis(m.mean, 3, 2.5f, true, 12);
    return m;
  }

 private:
  // K orthonormal fields, random mixes of quadratic (identity) or cubic (expression)
  // displacements; component j moves a vertex by (top_mm - j) mm RMS per unit coefficient.
  static LinearBasis basis(const Eigen::Matrix3Xf& mean, int k, float top_mm, bool cubic,
                           uint64_t seed) {
    const Eigen::Index n = mean.cols();
    Eigen::MatrixXf features(n, cubic ? 4 : 3);
    for (Eigen::Index v = 0; v < n; ++v) {
      const float x = mean(0, v) / 75, y = mean(1, v) / 100;
      if (cubic) {
        features.row(v) << x * x * x, y * y * y, x * y * y, x * x * y;
      } else {
        features.row(v) << x * x, y * y, x * y;
      }
    }
    std::mt19937_64 rng(seed);
    std::normal_distribution<float> g;
    Eigen::MatrixXf fields(3 * n, k);
    for (int j = 0; j < k; ++j) {
      Eigen::MatrixXf mix(features.cols(), 3);
      for (Eigen::Index i = 0; i < mix.size(); ++i) mix.data()[i] = g(rng);
      const Eigen::MatrixXf d = (features * mix).transpose();  // 3 x n
      fields.col(j) = Eigen::Map<const Eigen::VectorXf>(d.data(), 3 * n);
    }
    LinearBasis b;
    b.basis = Eigen::HouseholderQR<Eigen::MatrixXf>(fields).householderQ() *
              Eigen::MatrixXf::Identity(3 * n, k);
    b.variance.resize(k);
    for (int j = 0; j < k; ++j) b.variance[j] = std::pow((top_mm - j) * std::sqrt(3.0f * n), 2.0f);
    return b;
  }
};

struct Face {
  Eigen::VectorXf alpha, beta;
  Eigen::Matrix3Xf vertices;
  WeakPerspective pose;
  LandmarkTargets targets;
  float omega = 0;
};

Eigen::VectorXf normal(Eigen::Index n, float sigma, std::mt19937_64& rng) {
  std::normal_distribution<float> g(0.0f, sigma);
  Eigen::VectorXf c(n);
  for (Eigen::Index i = 0; i < n; ++i) c[i] = std::clamp(g(rng), -2.5f * sigma, 2.5f * sigma);
  return c;
}

// A face of known coefficients (alpha ~ N(0, 1), beta ~ N(0, 0.5²)) seen at `angles`, its
// landmarks projected, the contour marched for that pose.
Face known_face(const FaceModel& m, const Eigen::Vector3f& angles, uint64_t seed) {
  std::mt19937_64 rng(seed);
  Face f;
  f.alpha = normal(m.identity->size(), 1.0f, rng);
  f.beta = normal(m.expression->size(), 0.5f, rng);
  f.vertices = m.shape(f.alpha, f.beta);
  f.pose = WeakPerspective::from_angles(2.0f, angles[0], angles[1], angles[2], {320, 240});
  const ProjectedModel p = project_model(m, f.vertices, f.pose);
  f.targets = {p.fps, p.nfps, {}, {}};
  f.omega = std::sqrt(landmark_roi(p.fps, p.nfps).area());
  return f;
}

void add_noise(LandmarkTargets& t, float sigma, uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<float> g(0.0f, sigma);
  for (Eigen::Matrix2Xf* x : {&t.fps, &t.nfps}) {
    for (Eigen::Index i = 0; i < x->size(); ++i) x->data()[i] += g(rng);
  }
}

// The mean distance (mm) between corresponding vertices of a shape and the true one, after
// the similarity transform that best aligns them (Umeyama): one weak-perspective image tells
// neither the head's size (it trades with the camera's scale) nor its depth, and the pose
// absorbs a rotation, so only what the image can tell is scored.
float shape_error(const Eigen::Matrix3Xf& shape, const Eigen::Matrix3Xf& truth) {
  const Eigen::Matrix4f t = Eigen::umeyama(shape, truth, true);
  const Eigen::Matrix3Xf aligned = (t.topLeftCorner<3, 3>() * shape).colwise() + t.topRightCorner<3, 1>();
  return (aligned - truth).colwise().norm().mean();
}

const std::vector<Eigen::Vector3f> kPoses = {{0, 0, 0}, {30, -10, 5}, {-45, 15, -10}, {60, 5, 20}};

// Fits at the four poses with the default settings, with Gaussian noise of `noise` * ω on
// the landmarks: the reprojection error stays within the noise plus what the prior and five
// rounds leave (about 1.3 % of ω on ICT's exact landmarks; 2 % allowed), the pose within 5°, and the shapes' error, summed, below
// `max_shape_ratio` times the mean shape's.
void expect_fits(const FaceModel& m, float noise, float max_shape_ratio, uint64_t seed) {
  float fitted = 0, mean = 0;
  for (size_t i = 0; i < kPoses.size(); ++i) {
    Face f = known_face(m, kPoses[i], seed + i);
    const float sigma = noise * f.omega;
    add_noise(f.targets, sigma, seed + 100 + i);
    const ShapeFit fit = fit_shape(m, f.targets);
    SCOPED_TRACE(testing::Message() << "pose " << kPoses[i].transpose());
    EXPECT_LT(fit.mean_error, 0.02f * f.omega + 1.5f * sigma);
    EXPECT_LT((fit.pose.angles() - kPoses[i]).cwiseAbs().maxCoeff(), 5.0f);
    fitted += shape_error(fit.vertices, f.vertices);
    mean += shape_error(m.mean, f.vertices);
  }
  EXPECT_LT(fitted, max_shape_ratio * mean) << "noise " << noise;
}

// With exact landmarks and almost no prior the alternation's fixed point is the true face;
// it converges linearly (the pose and the shape trade a little each round), hence the many
// rounds. The coefficients themselves are not checked: fields that move a vertex in depth
// are barely seen in one view, so a shape error of a fraction of the mean shape's is what
// exact landmarks can promise.
TEST(ShapeFitting, ExactLandmarksGiveTheKnownPoseAndShape) {
  const FaceModel m = EllipsoidHead::model();
  ShapeFitSettings s;
  s.identity_regulariser = s.expression_regulariser = 1e-4f;
  s.iterations = 300;
  for (size_t i = 0; i < kPoses.size(); ++i) {
    const Face f = known_face(m, kPoses[i], 100 + i);
    const ShapeFit fit = fit_shape(m, f.targets, s);
    SCOPED_TRACE(testing::Message() << "pose " << kPoses[i].transpose());
    EXPECT_LT(fit.mean_error, 0.002f * f.omega);
    EXPECT_LT((fit.pose.angles() - kPoses[i]).cwiseAbs().maxCoeff(), 0.5f);
    EXPECT_NEAR(fit.pose.scale, 2.0f, 0.01f);
    EXPECT_LT(shape_error(fit.vertices, f.vertices), 0.25f * shape_error(m.mean, f.vertices));
  }
}

TEST(ShapeFitting, NoisyLandmarksGiveABoundedError) {
  // 0.5 % of ω is about 1 mm here, a quarter of the shapes' spread.
  expect_fits(EllipsoidHead::model(), 0.005f, 0.85f, 200);
}

TEST(ShapeFitting, ZeroWeightIgnoresACorruptedPoint) {
  const FaceModel m = EllipsoidHead::model();
  Face f = known_face(m, {30, -10, 5}, 400);
  f.targets.fp_weights = Eigen::VectorXf::Ones(kNumFPs);
  f.targets.fp_weights[7] = 0;
  const ShapeFit clean = fit_shape(m, f.targets);
  const Eigen::Vector2f truth = f.targets.fps.col(7);
  f.targets.fps.col(7) += Eigen::Vector2f(60, -45);  // 75 px off
  const ShapeFit fit = fit_shape(m, f.targets);
  EXPECT_EQ(fit.identity, clean.identity);
  EXPECT_EQ(fit.pose.matrix(), clean.pose.matrix());
  EXPECT_EQ(fit.mean_error, clean.mean_error);  // over the 39 points that count
  EXPECT_LT(clean.fp_error[7], 0.02f * f.omega);  // as the other points (defaults)
  EXPECT_NEAR(fit.fp_error[7], 75.0f, 0.02f * f.omega);
  // A missing point (NaN) of weight 0 is the same.
  f.targets.fps.col(7).setConstant(NAN);
  const ShapeFit missing = fit_shape(m, f.targets);
  EXPECT_EQ(missing.identity, clean.identity);
  EXPECT_EQ(missing.mean_error, clean.mean_error);
  EXPECT_TRUE(std::isnan(missing.fp_error[7]));
  // With weight 1 the corrupted point pulls the fit away.
  f.targets.fps.col(7) = truth + Eigen::Vector2f(60, -45);
  f.targets.fp_weights[7] = 1;
  EXPECT_GT(fit_shape(m, f.targets).mean_error, 1.5f * clean.mean_error);
}

TEST(ShapeFitting, FpsAloneFitTooAndAModelWithoutBasesGetsItsPose) {
  FaceModel m = EllipsoidHead::model();
  Face f = known_face(m, {-20, 10, 0}, 500);
  f.targets.nfps.resize(2, 0);
  const ShapeFit fps_only = fit_shape(m, f.targets);
  EXPECT_EQ(fps_only.nfp_error.size(), 0);
  EXPECT_LT(shape_error(fps_only.vertices, f.vertices), shape_error(m.mean, f.vertices));

  m.identity.reset();
  m.expression.reset();
  const auto pose = WeakPerspective::from_angles(1.5f, 40, -5, 8, {200, 180});
  const ProjectedModel p = project_model(m, m.mean, pose);
  const ShapeFit fit = fit_shape(m, {p.fps, p.nfps, {}, {}});
  EXPECT_EQ(fit.identity.size(), 0);
  EXPECT_EQ(fit.expression.size(), 0);
  EXPECT_LT(fit.mean_error, 1e-3f);
  EXPECT_LT((fit.pose.angles() - Eigen::Vector3f(40, -5, 8)).cwiseAbs().maxCoeff(), 0.05f);
  EXPECT_EQ(fit.nfp_vertex, p.nfp_vertex);
}

TEST(ShapeFitting, BadInputSaysWhatIsWrong) {
  const FaceModel m = EllipsoidHead::model();
  const Face f = known_face(m, {0, 0, 0}, 600);
  const auto error = [&](LandmarkTargets t, ShapeFitSettings s = {}) {
    return test::error_message([&] { fit_shape(m, t, s); });
  };
  LandmarkTargets t = f.targets;
  t.fps.resize(2, 0);
  t.nfps.resize(2, 0);
  EXPECT_EQ(error(t), "shape fit: 0 FPs, expected 19");
  t = f.targets;
  t.nfps.resize(2, 20);
  EXPECT_EQ(error(t), "shape fit: 20 NFPs, expected 21 or none");
  t = f.targets;
  t.nfp_weights = Eigen::VectorXf::Ones(19);
  EXPECT_EQ(error(t), "shape fit: NFP weights: 19 given for 21 points");
  t = f.targets;
  t.fps(0, 4) = NAN;
  EXPECT_EQ(error(t), "shape fit: FP 4 is NaN or Inf but has weight 1.000000");
  t = f.targets;
  t.fp_weights = Eigen::VectorXf::Ones(19);
  t.fp_weights[2] = -1;
  EXPECT_EQ(error(t), "shape fit: weights must be finite and >= 0");
  t = f.targets;
  t.nfps.resize(2, 0);
  t.fp_weights = Eigen::VectorXf::Zero(19);
  t.fp_weights.head(3).setOnes();
  EXPECT_EQ(error(t), "shape fit: 3 points of positive weight, at least 4 are needed");
  ShapeFitSettings s;
  s.iterations = 0;
  EXPECT_EQ(error(f.targets, s), "shape fit: iterations must be at least 1");
  s = {};
  s.identity_regulariser = -1;
  EXPECT_EQ(error(f.targets, s), "shape fit: regulariser weights must be >= 0");
}

// The ICT-FaceKit model (60 identity, 15 expression components) with its jaw lines.
class IctShapeFitting : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto path = test::ict_model_path();
    SHR_SKIP_WITHOUT(path, "../shared/models/ict-facekit");
    model_ = load_face_model(path->string());
  }
  std::optional<FaceModel> model_;
};

TEST_F(IctShapeFitting, ExactLandmarksRecoverThePoseAndMuchOfTheShape) {
  expect_fits(*model_, 0.0f, 0.7f, 700);
}

TEST_F(IctShapeFitting, NoisyLandmarksStillBeatTheMeanShape) {
  expect_fits(*model_, 0.02f, 0.85f, 800);
}

}  // namespace
}  // namespace shr
