#include "shr/data/sample_io.h"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <functional>
#include <nlohmann/json.hpp>

#include "json_edit.h"
#include "shr/data/npy.h"
#include "shr/synthetic/synthetic_world.h"
#include "test_support.h"

namespace shr {
namespace {

using nlohmann::json;

// A small synthetic sample of the grid model: fast, and every field filled.
Sample small_sample() {
  const auto model = test::default_model();
  if (!model) return {};
  SynthConfig c;
  c.image = {96, 96};
  c.maps = {24, 24};
  return synthesize(*model, "default", c, 5, 3);
}

void expect_same_maps(const std::optional<ConfidenceMaps>& a,
                      const std::optional<ConfidenceMaps>& b) {
  ASSERT_EQ(a.has_value(), b.has_value());
  if (!a) return;
  ASSERT_EQ(a->count(), b->count());
  EXPECT_EQ(a->map_to_image, b->map_to_image);
  for (int k = 0; k < a->count(); ++k)
    EXPECT_EQ(cv::norm(a->maps[k], b->maps[k], cv::NORM_INF), 0.0) << k;
}

TEST(SampleIo, RoundTripsASyntheticSample) {
  const Sample s = small_sample();
  if (s.image.empty()) GTEST_SKIP() << "the default model (npm package) is not available here";
  const auto dir = test::scratch_dir();
  const std::string path = write_sample(dir.string(), s);
  EXPECT_EQ(path, (dir / "000003.json").string());
  const Sample r = read_sample(path);
  EXPECT_EQ(r.id, s.id);
  EXPECT_EQ(cv::norm(r.image, s.image, cv::NORM_INF), 0.0);  // PNG is lossless
  expect_same_maps(r.fp_maps, s.fp_maps);
  expect_same_maps(r.nfp_maps, s.nfp_maps);
  EXPECT_EQ(r.roi, s.roi);
  ASSERT_TRUE(r.truth && s.truth);
  EXPECT_EQ(r.truth->fps, s.truth->fps);
  EXPECT_EQ(r.truth->nfps, s.truth->nfps);
  EXPECT_EQ(r.truth->fp_visibility->self_occluded, s.truth->fp_visibility->self_occluded);
  EXPECT_EQ(r.truth->fp_visibility->externally_occluded,
            s.truth->fp_visibility->externally_occluded);
  EXPECT_EQ(r.truth->nfp_visibility->externally_occluded,
            s.truth->nfp_visibility->externally_occluded);
  ASSERT_EQ(r.truth->occluders.size(), s.truth->occluders.size());
  EXPECT_EQ(r.truth->occluders[0].rect, s.truth->occluders[0].rect);
  EXPECT_EQ(r.truth->occluders[0].texture, s.truth->occluders[0].texture);
  ASSERT_TRUE(r.truth->pose.has_value());
  EXPECT_EQ(r.truth->pose->camera.matrix(), s.truth->pose->camera.matrix());
  EXPECT_EQ(r.truth->pose->yaw, s.truth->pose->yaw);
  EXPECT_EQ(r.truth->expression, s.truth->expression);
  EXPECT_EQ(r.truth->model, "default");
  EXPECT_EQ(json::parse(r.provenance)["seed"], 5);
}

TEST(SampleIo, SkippingPixelsReadsAllButTheImage) {
  const Sample s = small_sample();
  if (s.image.empty()) GTEST_SKIP() << "the default model (npm package) is not available here";
  const auto dir = test::scratch_dir();
  const std::string path = write_sample(dir.string(), s);
  const Sample r = read_sample(path, ImagePixels::Skipped);
  EXPECT_TRUE(r.image.empty());
  EXPECT_EQ(r.id, s.id);
  EXPECT_EQ(r.roi, s.roi);
  expect_same_maps(r.fp_maps, s.fp_maps);
  expect_same_maps(r.nfp_maps, s.nfp_maps);
  ASSERT_TRUE(r.truth.has_value());
  EXPECT_TRUE(r.truth->fps.isApprox(s.truth->fps));
  // The image must still be there: an entry that lost it is no sample.
  std::filesystem::remove(dir / (s.id + ".png"));
  try {
    read_sample(path, ImagePixels::Skipped);
    FAIL() << "no error";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find(s.id + ".png"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not exist"), std::string::npos) << e.what();
  }
}

TEST(SampleIo, MapsAreWhatNumpyLoadsAsKxHxW) {
  const Sample s = small_sample();
  if (s.image.empty()) GTEST_SKIP() << "the default model (npm package) is not available here";
  const auto dir = test::scratch_dir();
  write_sample(dir.string(), s);
  const NpyArray a = read_npy((dir / "000003.fp.npy").string());
  EXPECT_EQ(a.shape, (std::vector<size_t>{19, 24, 24}));
  EXPECT_FLOAT_EQ(a.data[2 * 24 * 24 + 5 * 24 + 7],
                  s.fp_maps->maps[2].at<float>(5, 7));  // [k, y, x]
}

// Writes the sample, edits its JSON document, and returns what reading it says.
std::string error_after(const std::function<void(json&)>& edit) {
  const Sample s = small_sample();
  const auto dir = test::scratch_dir();
  const std::string path = write_sample(dir.string(), s);
  json doc = json::parse(std::ifstream(path));
  edit(doc);
  std::ofstream(path) << doc.dump();
  return test::error_message([&] { read_sample(path); });
}

TEST(SampleIo, MalformedEntriesNameTheFileAndTheField) {
  if (small_sample().image.empty())
    GTEST_SKIP() << "the default model (npm package) is not available here";
  const std::pair<std::function<void(json&)>, std::string> cases[] = {
      {[](json& d) { d["truth"].erase("fp"); }, "000003.json: field 'truth.fp' is missing"},
      {[](json& d) {
         d["truth"]["fp"][4] = {1, "x"};
       },
       "field 'truth.fp[4]' is not an [x, y] pair"},
      {[](json& d) { d["truth"]["nfp"].erase(3); },
       "field 'truth.nfp' must be a list of 21 [x, y] points"},
      {[](json& d) { d["version"] = 2; }, "field 'version' is 2; this build reads versions 1 to 1"},
      {[](json& d) { d["format"] = "other"; }, "field 'format' is not \"shr-sample\""},
      {[](json& d) { d["roi"]["width"] = -3; },
       "field 'roi' must have a positive width and height"},
      {[](json& d) { d["image"]["width"] = 95; }, "field 'image' says 95x96, the file is 96x96"},
      {[](json& d) { d["image"]["file"] = "nothere.png"; }, "field 'image.file' names"},
      {[](json& d) { d["maps"]["fp"]["file"] = "000003.nfp.npy"; },
       "field 'maps.fp.file' holds an array of shape [21, 24, 24], expected [19, H, W]"},
      {[](json& d) {
         d["maps"]["fp"]["map_to_image"] = {{0, 0, 1}, {0, 0, 1}};
       },
       "the map-to-image transform is singular"},
      {[](json& d) {
         d["truth"]["pose"]["rotation"][0] = {2, 0, 0};
       },
       "field 'truth.pose.rotation' is not a rotation"},
      {[](json& d) {
         d["truth"]["pose"]["rotation"] = {{1, 0, 0}, {0, 1, 0}, {0, 0, -1}};  // a mirror
       },
       "field 'truth.pose.rotation' is a reflection (determinant -1), not a rotation"},
      {[](json& d) { d["truth"]["pose"]["scale"] = 0; },
       "000003.json: truth.pose.scale must be positive and finite"},
      {[](json& d) { d["truth"]["fp_visibility"]["self_occluded"][0] = 1; },
       "field 'truth.fp_visibility.self_occluded[0]' is a number, not a boolean"},
      {[](json& d) { d["truth"]["occluders"][0].erase("width"); },
       "field 'truth.occluders[0].width' is missing"},
  };
  for (const auto& [edit, expected] : cases) {
    const std::string error = error_after(edit);
    EXPECT_NE(error.find(expected), std::string::npos)
        << "expected: " << expected << "\n     got: " << error;
  }
}

// A truth made otherwise than by the reader (the Python module's) is checked as the reader
// checks a file's.
TEST(SampleTruth, ATruthThatIsNoFacesNamesTheField) {
  GroundTruth t;
  t.fps = Eigen::Matrix2Xf::Zero(2, kNumFPs);
  t.nfps = Eigen::Matrix2Xf::Zero(2, kNumNFPs);
  const auto error = [&](const std::function<void(GroundTruth&)>& edit) {
    GroundTruth bad = t;
    edit(bad);
    return test::error_message([&] { validate(bad); });
  };
  EXPECT_EQ(error([](GroundTruth&) {}), "(no error)");
  EXPECT_EQ(error([](GroundTruth& b) { b.fps(1, 3) = NAN; }),
            "truth.fps point 3 is not finite or lies outside +-1000000 pixels");
  EXPECT_EQ(error([](GroundTruth& b) { b.nfps(0, 20) = 2e6f; }),
            "truth.nfps point 20 is not finite or lies outside +-1000000 pixels");
  EXPECT_EQ(error([](GroundTruth& b) { b.identity = Eigen::VectorXf::Constant(3, INFINITY); }),
            "truth.identity holds NaN or Inf");
  PoseTruth mirror;
  mirror.camera.rotation = Eigen::Vector3f(1, 1, -1).asDiagonal();
  EXPECT_EQ(error([&](GroundTruth& b) { b.pose = mirror; }),
            "truth.pose.rotation is a reflection (determinant -1), not a rotation");
  PoseTruth flat;
  flat.camera.scale = 0;
  EXPECT_EQ(error([&](GroundTruth& b) { b.pose = flat; }),
            "truth.pose.scale must be positive and finite");
}

// A NUL byte would cut the file names where the OS reads them.
TEST(SampleIo, AnIdWithANulByteNamesNoFile) {
  const auto dir = test::scratch_dir();
  Sample s;
  s.id = std::string("a\0b", 3);
  EXPECT_EQ(test::error_message([&] { write_sample(dir.string(), s); }),
            "sample id 'a\\x00b' cannot name a file");
  EXPECT_TRUE(std::filesystem::is_empty(dir));
}

TEST(SampleIo, MapsPastTheMapSideCapAreRefused) {
  const Sample s = small_sample();
  if (s.image.empty()) GTEST_SKIP() << "the default model (npm package) is not available here";
  const auto dir = test::scratch_dir();
  const std::string path = write_sample(dir.string(), s);
  write_npy((dir / "wide.fp.npy").string(), {{19, 1, 600}, std::vector<float>(19 * 600, 0.0f)});
  EXPECT_EQ(test::error_after_edit(
                path, [](json& d) { d["maps"]["fp"]["file"] = "wide.fp.npy"; },
                [](const std::string& p) { read_sample(p); }),
            path + ": field 'maps.fp' " + (dir / "wide.fp.npy").string() +
                ": maps of 600x1 pixels; at most 512 a side are read");
}

TEST(SampleIo, NotJsonAndEmptyFolders) {
  const auto dir = test::scratch_dir();
  test::write_text(dir / "x.json", "{\"format\": \"shr-sample\", ");
  EXPECT_NE(test::error_message([&] {
              read_sample((dir / "x.json").string());
            }).find("x.json: not valid JSON"),
            std::string::npos);
  const auto empty = dir / "empty";
  std::filesystem::create_directories(empty);
  test::write_text(empty / "notes.json", "{\"other\": 1}");
  EXPECT_THROW(list_dataset(empty.string()), std::runtime_error);
  EXPECT_THROW(list_dataset((dir / "missing").string()), std::runtime_error);
}

TEST(SampleIo, ListsOnlySampleDocumentsSorted) {
  const Sample s = small_sample();
  if (s.image.empty()) GTEST_SKIP() << "the default model (npm package) is not available here";
  const auto dir = test::scratch_dir();
  Sample b = s;
  b.id = "000001";
  write_sample(dir.string(), s);
  write_sample(dir.string(), b);
  test::write_text(dir / "dataset.json", "{\"format\": \"shr-dataset\"}");
  test::write_text(dir / "notes.json", "{\"note\": \"not a sample\"}");
  test::write_text(dir / "000009.json",
                   "{\"format\": \"shr-sam");  // broken: listed, to be reported
  const auto entries = list_dataset(dir.string());
  ASSERT_EQ(entries.size(), 3u);
  EXPECT_EQ(std::filesystem::path(entries[0]).filename(), "000001.json");
  EXPECT_EQ(std::filesystem::path(entries[2]).filename(), "000009.json");
}

}  // namespace
}  // namespace shr
