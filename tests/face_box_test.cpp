// The face box: where a sample's maps were detected (its provenance's landmark box), the
// photo with no face found shown for the user to give one, and the box given by hand read
// back through the source's reader.
#include <gtest/gtest.h>

#include <filesystem>
#include <optional>

#include "shr/data/face_detection.h"
#include "shr/data/sample_io.h"
#include "shr/ui/headless.h"
#include "shr/ui/sample_source.h"
#include "ui_test_support.h"

namespace shr {
namespace {

namespace fs = std::filesystem;

// The boxes of every face the detector found, and the one a click at a point chooses: another
// face's (the smallest holding the point), never the face registered.
TEST(FaceBox, AClickInAnotherDetectedFacesBoxChoosesIt) {
  Sample s;
  s.roi = cv::Rect2f(0, 0, 10, 10);
  s.provenance = R"({"landmark_box": [10, 10, 50, 50], "box_from": "detected", "faces": [
      {"box": [9, 5, 52, 60], "score": 0.9, "landmark_box": [10, 10, 50, 50]},
      {"box": [100, 5, 60, 60], "score": 0.8, "landmark_box": [100, 10, 60, 60]},
      {"box": [120, 20, 20, 20], "score": 0.7, "landmark_box": [120, 20, 20, 20]},
      {"box": [0, 0, 1, 1], "score": 0.7, "landmark_box": [0, 0, -1, 1]}]})";
  EXPECT_EQ(detected_landmark_boxes(s).size(), 3u) << "a malformed box is left out";
  EXPECT_FALSE(other_detected_face_at(s, {30, 30})) << "the face registered";
  EXPECT_EQ(other_detected_face_at(s, {110, 30}), cv::Rect2f(100, 10, 60, 60));
  EXPECT_EQ(other_detected_face_at(s, {125, 25}), cv::Rect2f(120, 20, 20, 20)) << "the smaller of two";
  EXPECT_FALSE(other_detected_face_at(s, {300, 300}));
  s.provenance = R"({"faces": "none"})";
  EXPECT_TRUE(detected_landmark_boxes(s).empty());
}

TEST(FaceBox, IsTheProvenancesLandmarkBoxElseTheRoi) {
  Sample s;
  s.roi = cv::Rect2f(10, 20, 30, 40);
  EXPECT_EQ(face_box(s), s.roi) << "no provenance";
  s.provenance = R"({"landmark_box": [1, 2, 3, 4], "box_from": "detected"})";
  EXPECT_EQ(face_box(s), cv::Rect2f(1, 2, 3, 4));
  s.provenance = R"({"landmark_box": [1, 2, 0, 4]})";
  EXPECT_EQ(face_box(s), s.roi) << "an empty box is no box";
  s.provenance = R"({"landmark_box": [1, "2", 3, 4]})";
  EXPECT_EQ(face_box(s), s.roi) << "a malformed box is no box";
  s.provenance = R"({"landmark_box": [1, 2, 1e39, 4]})";
  EXPECT_EQ(face_box(s), s.roi) << "a box past float's range is no box (was an infinite one)";
  s.provenance = "not json";
  EXPECT_EQ(face_box(s), s.roi);
}

// A reader as the app's: a photo with no face found until it is given a box.
class HandDrawnBox : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::scratch_dir() / "hand_drawn_box";
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    photo_ = cv::Mat(120, 160, CV_8UC3, cv::Scalar(40, 80, 120));
    // A saved sample's entry stands for the photo: the reader below decides what it gives.
    Sample s;
    s.id = "photo";
    s.image = photo_;
    s.roi = cv::Rect2f(0, 0, 160, 120);
    write_sample(dir_.string(), s);
  }
  ui::EntryReader reader() {
    return [this](const std::string& path, const std::optional<cv::Rect2f>& box) {
      given_ = box;
      if (!box) throw NoFaceFound(path + ": no face found", photo_);
      Sample s = read_dataset_entry(path);
      s.provenance = "{\"landmark_box\": [" + std::to_string(box->x) + ", " + std::to_string(box->y) +
                     ", " + std::to_string(box->width) + ", " + std::to_string(box->height) + "]}";
      return s;
    };
  }
  fs::path dir_;
  cv::Mat photo_;
  std::optional<cv::Rect2f> given_;
};

TEST_F(HandDrawnBox, APhotoWithNoFaceIsShownWithANoteAndReadAgainAroundTheBoxGiven) {
  ui::DatasetSource source(dir_.string(), reader());
  const ui::Scene bare = source.load(0);
  EXPECT_FALSE(given_);
  EXPECT_EQ(bare.sample.image.size(), photo_.size()) << "the photo itself, to draw on";
  EXPECT_FALSE(bare.registration);
  EXPECT_NE(bare.note.find("no face found"), std::string::npos) << bare.note;
  EXPECT_NE(bare.note.find("Shift+drag"), std::string::npos) << "says how to give the box";

  ASSERT_TRUE(source.set_face_box(0, cv::Rect2f(30, 20, 60, 70)));
  const ui::Scene boxed = source.load(0);
  ASSERT_TRUE(given_);
  EXPECT_EQ(*given_, cv::Rect2f(30, 20, 60, 70));
  EXPECT_EQ(face_box(boxed.sample), cv::Rect2f(30, 20, 60, 70));
  // The table's worker reads it with the same box.
  source.worker_copy()->load(0);
  EXPECT_EQ(*given_, cv::Rect2f(30, 20, 60, 70));
}

TEST_F(HandDrawnBox, TheViewersRequestReloadsTheSampleAroundTheBox) {
  ui::DatasetSource source(dir_.string(), reader());
  ui::ViewState view;
  view.requests.face_box = cv::Rect2f(30, 20, 60, 70);
  const ui::HeadlessFrame f = ui::render_headless(source, view, 320, 240);
  EXPECT_EQ(f.error, "");
  ASSERT_TRUE(given_);
  EXPECT_EQ(*given_, cv::Rect2f(30, 20, 60, 70));
}

TEST(HandDrawnBoxGenerator, TheSyntheticWorldTakesNoBoxAndSaysSo) {
  auto source = test::default_sample_source();
  if (!source) GTEST_SKIP() << "the default model (npm package) is not available here";
  ui::ViewState view;
  view.layers.panels = false;
  view.requests.face_box = cv::Rect2f(30, 20, 60, 70);
  const ui::HeadlessFrame f = ui::render_headless(*source, view, 320, 240);
  EXPECT_NE(f.error.find("take no face box"), std::string::npos) << f.error;
}

TEST_F(HandDrawnBox, SavedEntriesAreReadAsSavedAndRefuseABox) {
  const std::string entry = list_dataset(dir_.string()).at(0);
  EXPECT_EQ(ui::read_entry_as_saved(entry, std::nullopt).image.size(), photo_.size());
  EXPECT_NE(test::error_message([&] { ui::read_entry_as_saved(entry, cv::Rect2f(1, 2, 3, 4)); })
                .find("needs the detector networks"),
            std::string::npos);
}

}  // namespace
}  // namespace shr
