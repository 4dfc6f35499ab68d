// shr measure-boxes DATASET...: the detection report. For each face detector and each dataset
// folder (an occlusion level of shr occlude, say): the annotated faces it finds, misses, the
// other boxes it gives, where its box puts the true landmark box (face_detection.h's
// FaceBoxOffsets: the measurement behind each detector's offsets; run it on the train split),
// and its time per photo on one core.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <opencv2/core.hpp>

#include "commands.h"
#include "detector_input.h"
#include "progress.h"
#include "shr/baselines/face_detectors.h"
#include "shr/common/parallel.h"
#include "shr/data/sample_io.h"

namespace shr::app {

namespace {

struct FaceResult {
  std::optional<std::pair<cv::Rect2f, cv::Rect2f>> found;  // (face box, true landmark box)
  int others = 0;
  double ms = 0;
};

float quantile(std::vector<float> v, double q) {
  std::sort(v.begin(), v.end());
  return v[static_cast<size_t>(q * (v.size() - 1) + 0.5)];
}

// One detector on one folder's faces.
std::vector<FaceResult> detect_all(const std::string& folder, const FaceDetector& detector,
                                   const std::vector<Sample>& faces, int threads) {
  std::vector<FaceResult> results(faces.size());
  Progress progress(detector.name() + " on " + folder, static_cast<int>(faces.size()));
  parallel_for(static_cast<int>(faces.size()), threads, [&](int i) {
    const cv::Rect2f truth = landmark_roi(faces[i].truth->fps, faces[i].truth->nfps);
    const auto start = std::chrono::steady_clock::now();
    const std::vector<FaceDetection> found = detector.detect(faces[i].image);
    results[i].ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    for (const FaceDetection& f : found) {
      if (!results[i].found && box_finds_face(f.box, truth)) results[i].found = std::make_pair(f.box, truth);
      else ++results[i].others;
    }
    progress.advance();
  });
  progress.finish();
  return results;
}

// A line of the report.
void report(const std::string& folder, const std::string& detector, const std::vector<FaceResult>& results) {
  std::vector<std::pair<cv::Rect2f, cv::Rect2f>> pairs;
  std::vector<float> sides, drops, ms;
  int others = 0;
  for (const FaceResult& r : results) {
    others += r.others, ms.push_back(static_cast<float>(r.ms));
    if (!r.found) continue;
    pairs.push_back(*r.found);
    const FaceBoxOffsets one = measure_face_box_offsets({*r.found});
    sides.push_back(one.side), drops.push_back(one.drop);
  }
  const int n = static_cast<int>(results.size()), found = static_cast<int>(pairs.size());
  std::printf("%-28s %-9s %4d of %4d (%5.1f %%)  missed %4d  other boxes %4d  ", folder.c_str(),
              detector.c_str(), found, n, 100.0 * found / std::max(n, 1), n - found, others);
  if (found) {
    const FaceBoxOffsets o = measure_face_box_offsets(pairs);
    std::printf("side %.3f (%.3f-%.3f)  drop %.3f (%.3f-%.3f)  ", o.side, quantile(sides, 0.25),
                quantile(sides, 0.75), o.drop, quantile(drops, 0.25), quantile(drops, 0.75));
  } else {
    std::printf("%-25s  %-25s  ", "side -", "drop -");
  }
  std::printf("%6.1f ms (%.1f-%.1f)\n", quantile(ms, 0.5), quantile(ms, 0.1), quantile(ms, 0.9));
}

}  // namespace

void add_measure_boxes_command(CLI::App& cli) {
  auto inputs = std::make_shared<std::vector<std::string>>();
  auto split = std::make_shared<SplitOptions>();
  auto detectors = std::make_shared<std::vector<std::string>>(std::vector<std::string>{"yunet", "haar", "dlib-hog"});
  auto cascade = std::make_shared<std::string>(default_face_cascade());
  auto threads = std::make_shared<int>(2);
  auto yunet = std::make_shared<YuNetSettings>();
  CLI::App* c = cli.add_subcommand(
      "measure-boxes",
      "The detection report: per face detector and dataset folder, the annotated faces found "
      "(a box whose centre is inside the true landmark box and whose side is 0.5-2.5 times the "
      "box's) and missed, the other boxes, where the box puts the landmark box (the medians "
      "and quartiles of the landmark box's side in face box sides and of its centre's drop "
      "below the box's centre, in sides: the detector's offsets, to measure on --split train), "
      "and milliseconds per photo on one core (median, 10th-90th percentile)");
  c->add_option("DATASET", *inputs, "Dataset folders (300-W .pts, or the sample format), each reported on its own")
      ->required();
  add_split_options(*c, *split);
  c->add_option("--face-detector", *detectors, "The detectors to report on: yunet, haar, dlib-hog, FILE.onnx")
      ->capture_default_str();
  c->add_option("--cascade", *cascade, "The Haar cascade (XML) of haar")->capture_default_str();
  c->add_option("--yunet-score", yunet->score_threshold, "YuNet's score threshold")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  c->add_option("--yunet-side", yunet->input_side, "YuNet's input: the photo's larger side scaled to this")
      ->check(CLI::Range(64, 4096))
      ->capture_default_str();
  c->add_option("--threads", *threads, "Photos at once (each detection runs on one core)")
      ->check(CLI::Range(1, 256))
      ->capture_default_str();
  c->callback([inputs, split, detectors, cascade, threads, yunet] {
    cv::setNumThreads(1);
    std::printf("%-28s %-9s %-22s  %-11s  %-16s  %-25s  %-25s  %s\n", "folder", "detector", "faces found",
                "missed", "other boxes", "landmark box side", "drop", "time per photo");
    std::vector<std::unique_ptr<FaceDetector>> made;
    for (const std::string& d : *detectors) made.push_back(make_face_detector(d, *cascade, *yunet));
    std::vector<std::vector<FaceResult>> all(made.size());
    for (const std::string& folder : *inputs) {
      std::vector<Sample> faces;
      for (const std::string& e : entries_in_split({folder}, *split)) {
        Sample s = read_dataset_entry(e);
        if (!s.truth || s.image.empty()) throw std::runtime_error(e + ": no landmarks or no image to measure on");
        faces.push_back(std::move(s));
      }
      std::filesystem::path p(folder);
      if (p.filename().empty()) p = p.parent_path();
      const std::string name = p.filename().string();
      for (size_t d = 0; d < made.size(); ++d) {
        const std::vector<FaceResult> results = detect_all(name, *made[d], faces, *threads);
        report(name, made[d]->name(), results);
        all[d].insert(all[d].end(), results.begin(), results.end());
      }
    }
    if (inputs->size() > 1)
      for (size_t d = 0; d < made.size(); ++d) report("all", made[d]->name(), all[d]);
  });
}

}  // namespace shr::app
