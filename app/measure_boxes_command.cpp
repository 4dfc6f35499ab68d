// shr measure-boxes DATASET...: where each face detector's box lies on the true landmark box
// (face_detection.h's FaceBoxOffsets), the measurement behind kCascadeLandmarkSide/Drop and
// kDlibLandmarkSide/Drop. Run it on the train split: the offsets map boxes in the evaluation.
#include <cstdio>
#include <functional>

#include "commands.h"
#include "detector_input.h"
#include "progress.h"
#include "shr/baselines/dlib_face_detector.h"
#include "shr/common/parallel.h"
#include "shr/data/sample_io.h"

namespace shr::app {

namespace {

using Boxes = std::vector<std::pair<cv::Rect2f, cv::Rect2f>>;  // (face box, true landmark box)

// A detector's faces matched to the annotations by the raw face box (offsets yet unknown: a
// face box is near enough its landmark box for kMatchingIou), and their offsets.
void measure(const char* name, const std::vector<Sample>& faces,
             const std::function<std::vector<cv::Rect2f>(const cv::Mat&)>& detect, int threads) {
  std::vector<std::optional<std::pair<cv::Rect2f, cv::Rect2f>>> found(faces.size());
  Progress progress(name, static_cast<int>(faces.size()));
  parallel_for(static_cast<int>(faces.size()), threads, [&](int i) {
    const cv::Rect2f truth = landmark_roi(faces[i].truth->fps, faces[i].truth->nfps);
    if (const auto face = matching_face(detect(faces[i].image), FaceBoxOffsets{}, truth))
      found[i] = std::make_pair(*face, truth);
    progress.advance();
  });
  progress.finish();
  Boxes pairs;
  for (const auto& f : found)
    if (f) pairs.push_back(*f);
  if (pairs.empty()) {
    std::printf("%-8s found none of %zu faces\n", name, faces.size());
    return;
  }
  const FaceBoxOffsets o = measure_face_box_offsets(pairs);
  std::printf("%-8s found %zu of %zu faces: landmark box side %.3f face box sides, centre %.3f sides lower\n",
              name, pairs.size(), faces.size(), o.side, o.drop);
}

}  // namespace

void add_measure_boxes_command(CLI::App& cli) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto split = std::make_shared<SplitOptions>();
  auto cascade = std::make_shared<std::string>(default_face_cascade());
  auto threads = std::make_shared<int>(2);
  CLI::App* c = cli.add_subcommand(
      "measure-boxes",
      "Measure where OpenCV's cascade and dlib's HOG detector put their face boxes relative to "
      "the true landmark box, on dataset folders with ground truth (use --split train)");
  c->add_option("DATASET", *inputs, "Dataset folders (300-W .pts, or the sample format)")->required();
  add_split_options(*c, *split);
  c->add_option("--cascade", *cascade, "OpenCV face cascade (XML)")->capture_default_str();
  c->add_option("--threads", *threads, "Faces at once")->check(CLI::Range(1, 256))->capture_default_str();
  c->callback([inputs, split, cascade, threads] {
    std::vector<Sample> faces;
    for (const std::string& e : entries_in_split(*inputs, *split)) {
      Sample s = read_dataset_entry(e);
      if (!s.truth || s.image.empty()) throw std::runtime_error(e + ": no landmarks or no image to measure on");
      faces.push_back(std::move(s));
    }
    measure("cascade", faces, [&](const cv::Mat& rgb) {
      const std::vector<cv::Rect> found = detect_faces(rgb, *cascade);
      return std::vector<cv::Rect2f>(found.begin(), found.end());
    }, *threads);
    measure("dlib", faces, [](const cv::Mat& rgb) { return detect_dlib_faces(rgb); }, *threads);
  });
}

}  // namespace shr::app
