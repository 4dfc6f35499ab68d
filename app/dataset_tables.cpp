#include "dataset_tables.h"

#include <algorithm>
#include <cstdio>
#include <functional>
#include <map>
#include <stdexcept>

#include "detector_input.h"
#include "percent.h"
#include "shr/baselines/dlib_baseline.h"
#include "shr/baselines/dlib_face_detector.h"
#include "shr/evaluation/summary.h"

namespace shr::app {

namespace {

// One line of the landmark table: a method's faces at one occlusion level, and how many of
// them it was given the true landmark box for.
void print_landmark_line(int level, const std::string& method,
                         const std::vector<const LandmarkErrors*>& faces,
                         const std::function<const Eigen::VectorXf&(const LandmarkErrors&)>& errors,
                         bool LandmarkErrors::*from_truth) {
  std::vector<Eigen::VectorXf> per_face;
  std::vector<std::array<bool, kNumFPs>> occluded;
  int occluded_count = 0, true_boxes = 0;
  for (const LandmarkErrors* f : faces) {
    per_face.push_back(errors(*f)), occluded.push_back(f->occluded);
    occluded_count += static_cast<int>(std::count(f->occluded.begin(), f->occluded.end(), true));
    true_boxes += f->*from_truth;
  }
  const LandmarkSummary s = summarise_landmarks(per_face, occluded);
  std::printf("%7d%%  %-26s %6zu  %8.4f  ", level, method.c_str(), faces.size(), s.nme);
  if (s.occluded_nme) std::printf("%8.4f (%5d)", *s.occluded_nme, occluded_count);
  else std::printf("%8s %7s", "-", "");
  std::printf("  %6.1f%%%13d\n", 100.0 * s.failures, true_boxes);
}

// What the networks' crops (as each sample's provenance says) and dlib's boxes were, over the
// table's faces.
void print_box_rules(const std::vector<const LandmarkErrors*>& faces, const std::string& crop, bool dlib) {
  int own = 0, oracle = 0, fell_back = 0, dlib_truth = 0;
  for (const LandmarkErrors* f : faces) {
    own += f->box_from.empty(), oracle += f->box_from == "truth", fell_back += f->box_from == kNoDetection;
    dlib_truth += f->dlib_from_truth;
  }
  const int n = static_cast<int>(faces.size()), cropped = n - own - oracle;
  if (own == n) std::printf("crops: the samples' own maps");
  else if (oracle == n - own) std::printf("crops: %s", crop_rule("truth").c_str());
  else std::printf("crops: %s (%d of %d faces fell back to the true box)", crop_rule("detector").c_str(), fell_back, cropped);
  if (oracle && cropped) std::printf("; %d faces by the TRUE LANDMARKS (oracle)", oracle);
  if (own && own < n) std::printf("; %d faces came with their own maps", own);
  std::printf("\n");
  if (!dlib) return;
  if (crop == "truth") {
    std::printf("dlib's box: TRUE LANDMARKS (oracle)\n");
  } else {
    std::printf("dlib's box: its HOG face detector's (image upsampled %dx), chosen by the same rule; "
                "else the true box by its offsets (side %.3g, drop %.3g): %d of %d faces missed\n",
                kDlibUpsample, kDlibLandmarkSide, kDlibLandmarkDrop, dlib_truth, n);
  }
}

void print_landmark_table(const std::map<int, std::vector<SampleFigures>>& by_level,
                          const std::vector<std::string>& policies, const std::string& crop) {
  std::vector<const LandmarkErrors*> all;
  for (const auto& [level, rows] : by_level)
    for (const SampleFigures& r : rows)
      if (r.landmarks) all.push_back(&*r.landmarks);
  if (all.empty()) return;
  std::printf("\nlandmarks: the 19 FPs' NME over sqrt(w h) of the true landmark box; FP-net+SHR "
              "puts the registered model's projection where an FP is judged occluded\n");
  print_box_rules(all, crop, all.front()->dlib.size() > 0);
  std::printf("%-9s %-26s %6s  %8s  %-16s  %s  %s\n", "occluded", "method", "faces", "NME",
              "NME occluded FPs", "failure (NME > 0.04)", "true box");
  for (const auto& [level, rows] : by_level) {
    std::vector<const LandmarkErrors*> faces;
    for (const SampleFigures& r : rows)
      if (r.landmarks) faces.push_back(&*r.landmarks);
    if (faces.empty()) continue;
    const auto crop = &LandmarkErrors::crop_from_truth;
    print_landmark_line(level, "FP-net", faces, [](const LandmarkErrors& e) -> const Eigen::VectorXf& { return e.fp_net; }, crop);
    for (size_t k = 0; k < policies.size(); ++k)
      print_landmark_line(level, policies.size() > 1 ? "FP-net+SHR " + policies[k] : "FP-net+SHR", faces,
                          [k](const LandmarkErrors& e) -> const Eigen::VectorXf& { return e.shr[k]; }, crop);
    if (faces.front()->dlib.size())
      print_landmark_line(level, "dlib (68-point predictor)", faces,
                          [](const LandmarkErrors& e) -> const Eigen::VectorXf& { return e.dlib; },
                          &LandmarkErrors::dlib_from_truth);
  }
}

void print_table(const std::map<int, std::vector<SampleFigures>>& by_level,
                 const std::vector<std::string>& policies) {
  std::vector<std::string> columns{"FP(All)", "FP(Vis)"};
  for (const std::string& p : policies) columns.push_back(policies.size() > 1 ? "+" + p : "+SHR");
  const int width = 9 * static_cast<int>(columns.size());
  std::printf("\n%-9s %7s  %-*s  %-*s  %9s  %s\n", "occluded", "samples", width, "mean score s",
              width, "mean NRME", "fallback", "judged occluded: precision recall");
  std::printf("%-9s %7s ", "", "");
  for (int twice = 0; twice < 2; ++twice) {
    std::printf(" ");
    for (const std::string& c : columns) std::printf(" %8s", c.c_str());
  }
  std::printf("\n");
  for (const auto& [level, rows] : by_level) {
    const size_t n = columns.size();
    std::vector<double> score(n), error(n);
    std::vector<int> known(n);
    int fallbacks = 0;
    std::optional<OcclusionDecisions> visibility;
    for (const SampleFigures& r : rows) {
      for (size_t c = 0; c < n; ++c) {
        score[c] += r.score[c];
        if (r.error[c]) error[c] += *r.error[c], ++known[c];
      }
      fallbacks += r.fallback;
      if (r.visibility)
        for (const OcclusionDecisions& d : *r.visibility) (visibility ? *visibility : visibility.emplace()) += d;
    }
    std::printf("%7d%%  %7zu  ", level, rows.size());
    for (size_t c = 0; c < n; ++c) std::printf(" %8.4f", score[c] / rows.size());
    std::printf(" ");
    for (size_t c = 0; c < n; ++c) {
      if (known[c]) {
        std::printf(" %8.4f", error[c] / known[c]);
      } else {
        std::printf(" %8s", "-");
      }
    }
    std::printf("  %9d", fallbacks);
    if (visibility)
      std::printf("  %9s %6s", percent(visibility->precision()).c_str(), percent(visibility->recall()).c_str());
    std::printf("\n");
  }
  std::printf("(fallback: faces with fewer than 4 FPs judged visible, or degenerate ones, where FP(Vis) "
              "and +SHR are FP(All))\n");
}

// Each FP's precision and recall of "occluded" at each occlusion level.
void print_fp_visibility(const std::map<int, std::vector<SampleFigures>>& by_level) {
  std::printf("\nvisibility per FP: precision / recall of 'occluded' (\"-\": none judged / none occluded)\n%-3s %-16s",
              "FP", "name");
  for (const auto& [level, rows] : by_level) std::printf(" %13d%%", level);
  std::printf("\n");
  for (int k = 0; k < kNumFPs; ++k) {
    std::printf("%-3d %-16s", k, std::string(fp_layout()[k].name).c_str());
    for (const auto& [level, rows] : by_level) {
      OcclusionDecisions d;
      for (const SampleFigures& r : rows)
        if (r.visibility) d += (*r.visibility)[k];
      std::printf(" %6s /%6s", percent(d.precision()).c_str(), percent(d.recall()).c_str());
    }
    std::printf("\n");
  }
}

}  // namespace

void check_all_registered(const std::vector<ShardSample>& samples) {
  const auto failed = std::count_if(samples.begin(), samples.end(), [](const ShardSample& s) { return !s.figures; });
  if (failed) throw std::runtime_error(std::to_string(failed) + " samples could not be registered");
}

void print_dataset_tables(const std::vector<ShardSample>& samples, const std::vector<std::string>& policies,
                          const std::string& crop, bool per_fp) {
  std::map<int, std::vector<SampleFigures>> by_level;
  for (const ShardSample& s : samples)
    if (s.figures) by_level[occlusion_percent(s.figures->occlusion)].push_back(*s.figures);
  print_table(by_level, policies);
  print_landmark_table(by_level, policies, crop);
  if (per_fp) print_fp_visibility(by_level);
}

}  // namespace shr::app
