#include "shr/data/corrections.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <iterator>
#include <opencv2/imgcodecs.hpp>
#include <unistd.h>

#include "shr/data/ibug_pts.h"
#include "shr/data/sample_io.h"
#include "shr/evaluation/evaluation.h"
#include "shr/registration/registration_setup.h"
#include "shr/synthetic/synthetic_world.h"
#include "test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;

constexpr int kEyeCentre = 7;  // r_eye_centre: the mean of 300-W points 38, 39, 41, 42

std::string contents(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

GroundTruth truth_of_ibug(const Eigen::Matrix2Xf& ibug) {
  GroundTruth t;
  t.fps = fps_from_ibug68(ibug);
  t.nfps = nfps_from_ibug68(ibug);
  return t;
}

// 68 distinct points inside a 200x200 image.
Eigen::Matrix2Xf some_ibug68() {
  Eigen::Matrix2Xf p(2, kNumIbug);
  for (int i = 0; i < kNumIbug; ++i) p.col(i) << 20.0f + 2 * i, 40.0f + i;
  return p;
}

TEST(Corrections, AMoveOfTheChinMovesItsFpAndItsNfp) {
  GroundTruth t = truth_of_ibug(some_ibug68());
  apply_edit(t, {{true, kChinFp}, Eigen::Vector2f(50, 60)}, {200, 200});
  EXPECT_EQ(t.fps.col(kChinFp), Eigen::Vector2f(50, 60));
  EXPECT_EQ(t.nfps.col(8), Eigen::Vector2f(50, 60)) << "NFP 8 is 300-W point 9, the chin";
  EXPECT_EQ(t.fps.col(0), fps_from_ibug68(some_ibug68()).col(0)) << "the others stay";
}

TEST(Corrections, ToggleMarksOccludedThenVisible) {
  GroundTruth t = truth_of_ibug(some_ibug68());
  ASSERT_FALSE(t.fp_visibility);
  apply_edit(t, {{true, 3}, std::nullopt}, {200, 200});
  ASSERT_TRUE(t.fp_visibility);
  EXPECT_TRUE(t.fp_visibility->externally_occluded[3]);
  EXPECT_TRUE(is_occluded(t, {true, 3}));
  EXPECT_FALSE(is_occluded(t, {true, 4}));
  t.fp_visibility->self_occluded[5] = true;  // hidden by the head: visible once toggled
  apply_edit(t, {{true, 5}, std::nullopt}, {200, 200});
  EXPECT_FALSE(is_occluded(t, {true, 5}));
  apply_edit(t, {{false, 20}, std::nullopt}, {200, 200});  // the nose tip's NFP
  EXPECT_TRUE(is_occluded(t, {true, kNoseTipFp})) << "the nose tip's FP is the same point";
}

TEST(Corrections, UndoAndRedoReplayTheEdits) {
  const GroundTruth original = truth_of_ibug(some_ibug68());
  Corrections c(original, {200, 200});
  EXPECT_FALSE(c.undo());
  c.add({{true, 2}, Eigen::Vector2f(10, 10)});
  c.add({{true, 2}, Eigen::Vector2f(30, 40)});
  c.add({{true, 2}, std::nullopt});
  EXPECT_EQ(c.applied(), 3);
  EXPECT_TRUE(c.undo());
  EXPECT_FALSE(is_occluded(c.truth(), {true, 2}));
  EXPECT_EQ(c.truth().fps.col(2), Eigen::Vector2f(30, 40));
  EXPECT_TRUE(c.undo());
  EXPECT_EQ(c.truth().fps.col(2), Eigen::Vector2f(10, 10));
  EXPECT_TRUE(c.undo());
  EXPECT_EQ(c.truth().fps, original.fps);
  EXPECT_EQ(c.redoable(), 3);
  EXPECT_TRUE(c.redo());
  EXPECT_TRUE(c.redo());
  EXPECT_EQ(c.truth().fps.col(2), Eigen::Vector2f(30, 40));
  c.add({{false, 0}, Eigen::Vector2f(5, 5)});  // a new edit drops what could be redone
  EXPECT_EQ(c.redoable(), 0);
  EXPECT_FALSE(c.redo());
  EXPECT_EQ(c.applied(), 3);
  EXPECT_EQ(c.truth().nfps.col(0), Eigen::Vector2f(5, 5));
}

TEST(Corrections, BadEditsAreRefusedAndChangeNothing) {
  Corrections c(truth_of_ibug(some_ibug68()), {200, 100});
  const GroundTruth before = c.truth();
  EXPECT_EQ(test::error_message([&] { c.add({{true, 19}, Eigen::Vector2f(1, 1)}); }),
            "FP 19: no such landmark");
  EXPECT_NE(test::error_message([&] { c.add({{false, 3}, Eigen::Vector2f(50, 120)}); })
                .find("NFP 3: (50.000000, 120.000000) lies outside the 200x100 image"),
            std::string::npos);
  EXPECT_NE(test::error_message([&] { c.add({{true, 1}, Eigen::Vector2f(NAN, 1)}); }),
            "(no error)");
  EXPECT_EQ(c.applied(), 0);
  EXPECT_EQ(c.truth().fps, before.fps);
}

TEST(Corrections, TheIbugPointsOfAMovedCentreAllShift) {
  const Eigen::Matrix2Xf ibug = some_ibug68();
  GroundTruth t = truth_of_ibug(ibug);
  t.fps.col(kEyeCentre) += Eigen::Vector2f(3, 4);
  const Eigen::Matrix2Xf out = corrected_ibug68(ibug, t);
  for (int i = 0; i < kNumIbug; ++i) {
    const bool of_the_eye = i + 1 == 38 || i + 1 == 39 || i + 1 == 41 || i + 1 == 42;
    EXPECT_TRUE(out.col(i).isApprox(ibug.col(i) + (of_the_eye ? Eigen::Vector2f(3, 4)
                                                              : Eigen::Vector2f::Zero())))
        << "300-W point " << i + 1;
  }
}

// A 300-W entry: NAME.pts beside NAME.png, in the scratch folder.
fs::path write_300w_entry(const fs::path& dir, const Eigen::Matrix2Xf& ibug) {
  cv::imwrite((dir / "face.png").string(), cv::Mat(200, 200, CV_8UC3, cv::Scalar(90, 90, 90)));
  const fs::path pts = dir / "face.pts";
  write_pts(pts.string(), ibug);
  return pts;
}

TEST(Corrections, A300wEntryIsWrittenInItsFormatAndItsOriginalKept) {
  const auto dir = test::scratch_dir();
  const fs::path pts = write_300w_entry(dir, some_ibug68());
  const std::string original_text = contents(pts);
  EXPECT_EQ(original_text.rfind("version: 1\nn_points:  68\n{\n21.000 41.000\n", 0), 0u);
  const Sample s = read_dataset_entry(pts.string());
  EXPECT_FALSE(is_corrected(pts.string()));

  Corrections c(*s.truth, s.image.size());
  const Eigen::Vector2f eye = s.truth->fps.col(kEyeCentre) + Eigen::Vector2f(3, 4);
  c.add({{true, kEyeCentre}, eye});
  save_correction(pts.string(), c.truth());
  EXPECT_EQ(contents(dir / "face.orig.pts"), original_text);
  EXPECT_TRUE(is_corrected(pts.string()));
  EXPECT_EQ(list_dataset(dir.string()), std::vector<std::string>{pts.string()})
      << "the kept original is no entry";
  const Sample corrected = read_dataset_entry(pts.string());
  EXPECT_TRUE(corrected.truth->fps.col(kEyeCentre).isApprox(eye, 1e-4f));
  EXPECT_TRUE(read_pts(pts.string()).col(37).isApprox(some_ibug68().col(37) + Eigen::Vector2f(3, 4)));

  c.add({{false, 0}, Eigen::Vector2f(1, 2)});  // a second save keeps the first original
  save_correction(pts.string(), c.truth());
  EXPECT_EQ(contents(dir / "face.orig.pts"), original_text);
  EXPECT_TRUE(read_pts(pts.string()).col(0).isApprox(Eigen::Vector2f(1, 2), 1e-4f));
  EXPECT_NEAR(read_dataset_entry(pts.string()).roi.x, 1.0f, 1e-3f) << "the ROI follows the landmarks";
}

// The annotators' attack: links at a .pts correction's temporary names (NAME.tmp-PID-N, as
// the writer used to name them) and at its kept original's name, to a victim outside. The
// original landmarks are kept in a file of their own, or the correction is refused; the
// victim is never written.
TEST(Corrections, ACorrectionNeitherFollowsNorKeepsLinks) {
  const auto dir = test::scratch_dir();
  const fs::path victim = dir / "victim.txt";
  test::write_text(victim, "the victim's");
  fs::create_directory(dir / "ds");
  const fs::path pts = write_300w_entry(dir / "ds", some_ibug68());
  const std::string original = contents(pts);
  for (const std::string name : {"face.pts", "face.orig.pts"})
    for (int n = 0; n < 64; ++n)
      fs::create_symlink(victim, (dir / "ds" / name).string() + ".tmp-" + std::to_string(::getpid()) +
                                     "-" + std::to_string(n));
  GroundTruth truth = read_dataset_entry(pts.string()).truth.value();
  truth.fps.col(kEyeCentre) += Eigen::Vector2f(3, 4);
  save_correction(pts.string(), truth);
  EXPECT_EQ(contents(victim), "the victim's");
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(pts)));
  EXPECT_TRUE(fs::is_regular_file(fs::symlink_status(dir / "ds" / "face.orig.pts")));
  EXPECT_EQ(contents(dir / "ds" / "face.orig.pts"), original);

  // A link where the original is to be kept: refused, and nothing is written.
  fs::remove(dir / "ds" / "face.orig.pts");
  fs::create_symlink(victim, dir / "ds" / "face.orig.pts");
  const std::string before = contents(pts);
  const std::string error = test::error_message([&] { save_correction(pts.string(), truth); });
  EXPECT_NE(error.find("face.orig.pts: is not a file of the original landmarks (a symbolic link)"),
            std::string::npos)
      << error;
  EXPECT_EQ(contents(pts), before);
  EXPECT_EQ(contents(victim), "the victim's");
  EXPECT_FALSE(is_corrected(pts.string())) << "a link is no kept original";
}

TEST(Corrections, A300wEntryRefusesOcclusionFlagsAndOtherFilesAreNoEntries) {
  const auto dir = test::scratch_dir();
  const fs::path pts = write_300w_entry(dir, some_ibug68());
  const std::string before = contents(pts);
  GroundTruth t = read_dataset_entry(pts.string()).truth.value();
  EXPECT_FALSE(keeps_occlusion_flags(pts.string()));
  apply_edit(t, {{true, 1}, std::nullopt}, {200, 200});
  EXPECT_EQ(test::error_message([&] { save_correction(pts.string(), t); }),
            pts.string() + ": a 300-W .pts file keeps no occlusion flags");
  EXPECT_EQ(contents(pts), before);
  EXPECT_FALSE(fs::exists(dir / "face.orig.pts"));
  EXPECT_EQ(test::error_message([&] { save_correction((dir / "face.png").string(), t); }),
            (dir / "face.png").string() + ": only a sample .json or a 300-W .pts can be corrected");
}

// A sample JSON corrected, read back and registered again: the registration's figures
// against the corrected truth change as the correction says.
TEST(Corrections, ASampleJsonRoundTripChangesTheReRegistration) {
  const auto model = test::default_model();
  if (!model) GTEST_SKIP() << "the default model (npm package) is not available here";
  SynthConfig config;
  config.occlusion_levels = {0.16f};
  const auto dir = test::scratch_dir();
  const std::string entry = write_sample(dir.string(), synthesize(*model, "default", config, 41, 0));
  const std::string original_text = contents(entry);
  RegistrationSetup setup{{}, {PolicyKind::Greedy}};
  RefinementParams params;
  params.iterations = 1;
  params.steps = 5;
  const auto register_entry = [&] {
    const Sample s = read_dataset_entry(entry);
    const RegistrationModel m = setup.model_for(s);
    GreedyPolicy greedy;
    const Trace t = refine(setup.input_for(s, m), greedy, params);
    return std::make_pair(t, evaluate(s, m, t));
  };
  const auto [trace, before] = register_entry();
  // The FP FP-net missed most, corrected to where FP-net found it; a visible FP marked hidden.
  int worst = 0, shown = -1;
  before.fp_net_errors.maxCoeff(&worst);
  for (int k = 0; k < kNumFPs && shown < 0; ++k)
    if (!before.occluded[k] && k != worst) shown = k;
  ASSERT_GT(before.fp_net_errors[worst], 0.01f);
  ASSERT_GE(shown, 0);
  const Sample s = read_dataset_entry(entry);
  Corrections c(*s.truth, s.image.size());
  c.add({{true, worst}, trace.detected_fps.col(worst)});
  c.add({{true, shown}, std::nullopt});
  save_correction(entry, c.truth());

  EXPECT_EQ(contents(kept_original_path(entry)), original_text);
  EXPECT_EQ(kept_original_path(entry), (dir / "000000.orig.json").string());
  EXPECT_EQ(list_dataset(dir.string()), std::vector<std::string>{entry});
  const auto [trace_after, after] = register_entry();
  EXPECT_LT(after.fp_net_errors[worst], 1e-5f) << "the truth is where FP-net put it";
  EXPECT_TRUE(after.occluded[shown]);
  EXPECT_EQ(after.occluded[worst], before.occluded[worst]);
  EXPECT_EQ(read_sample(entry).fp_maps->maps[0].size(), s.fp_maps->maps[0].size())
      << "the maps it names are untouched";
}

}  // namespace
}  // namespace shr
