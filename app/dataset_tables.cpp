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

// One line of the landmark table: a method's faces at one occlusion level (those it found),
// and its failures over all the level's faces, a face it did not find being one.
void print_landmark_line(int level, const std::string& method, const std::vector<const LandmarkErrors*>& faces,
                         const std::function<const Eigen::VectorXf&(const LandmarkErrors&)>& errors, int all_faces) {
  std::vector<Eigen::VectorXf> per_face;
  std::vector<std::array<bool, kNumFPs>> occluded;
  int occluded_count = 0;
  for (const LandmarkErrors* f : faces) {
    if (!errors(*f).size()) continue;  // not found by this method
    per_face.push_back(errors(*f)), occluded.push_back(f->occluded);
    occluded_count += static_cast<int>(std::count(f->occluded.begin(), f->occluded.end(), true));
  }
  const int found = static_cast<int>(per_face.size());
  std::printf("%7d%%  %-26s %5d of %-5d", level, method.c_str(), found, all_faces);
  if (!found) {
    std::printf("  %8s  %8s %7s  %6s  %6.1f%%\n", "-", "-", "", "-", 100.0);
    return;
  }
  const LandmarkSummary s = summarise_landmarks(per_face, occluded);
  std::printf("  %8.4f  ", s.nme);
  if (s.occluded_nme) std::printf("%8.4f (%5d)", *s.occluded_nme, occluded_count);
  else std::printf("%8s %7s", "-", "");
  std::printf("  %5.1f%%  %6.1f%%\n", 100.0 * s.failures,
              100.0 * failures_over_all_faces(s.failures, found, all_faces - found));
}

// What the networks' crops (as each sample's provenance says) and dlib's boxes were, over the
// table's faces.
void print_box_rules(const std::vector<const LandmarkErrors*>& faces, int not_found, const std::string& crop,
                     bool dlib) {
  int own = 0, oracle = 0;
  for (const LandmarkErrors* f : faces) own += f->box_from.empty(), oracle += f->box_from == "truth";
  const int n = static_cast<int>(faces.size()), cropped = n - own - oracle;
  const std::string rule = crop == "truth" ? crop_rule("truth") : crop_rule("detector", crop);
  if (own == n) std::printf("crops: the samples' own maps");
  else if (oracle == n - own) std::printf("crops: %s", crop_rule("truth").c_str());
  else std::printf("crops: %s", rule.c_str());
  if (not_found) std::printf(" (%d of %d faces not found)", not_found, n + not_found);
  if (oracle && cropped) std::printf("; %d faces by the TRUE LANDMARKS (oracle)", oracle);
  if (own && own < n) std::printf("; %d faces came with their own maps", own);
  std::printf("\n");
  if (!dlib) return;
  if (crop == "truth") std::printf("dlib's box: TRUE LANDMARKS (oracle)\n");
  else
    std::printf("dlib's box: its HOG face detector's (image upsampled %dx), chosen by the same rule, on the faces "
                "the networks' face detector found; a face it misses is not found for dlib. dlib on the detector's "
                "box: its predictor on the networks' face box, moved into dlib's convention (side %.3g, drop %.3g)\n",
                kDlibUpsample, kDlibLandmarkSide, kDlibLandmarkDrop);
}

// By occlusion level, the faces registered and the faces the face detector did not find.
struct Level {
  std::vector<SampleFigures> rows;
  int not_found = 0;
  int all() const { return static_cast<int>(rows.size()) + not_found; }
};

void print_landmark_table(const std::map<int, Level>& by_level, const std::vector<std::string>& policies,
                          const std::string& crop) {
  std::vector<const LandmarkErrors*> all;
  int not_found = 0;
  for (const auto& [level, l] : by_level) {
    not_found += l.not_found;
    for (const SampleFigures& r : l.rows)
      if (r.landmarks) all.push_back(&*r.landmarks);
  }
  if (all.empty()) return;
  std::printf("\nlandmarks: the 19 FPs' NME over sqrt(w h) of the true landmark box, of the faces each method "
              "found; FP-net+SHR puts the registered model's projection where an FP is judged occluded\n");
  print_box_rules(all, not_found, crop, all.front()->dlib_ran());
  std::printf("%-9s %-26s %-14s  %8s  %-16s  %-7s %s\n", "occluded", "method", "faces found", "NME",
              "NME occluded FPs", "failure", "failure, all faces (NME > 0.04 or not found)");
  for (const auto& [level, l] : by_level) {
    std::vector<const LandmarkErrors*> faces;
    for (const SampleFigures& r : l.rows)
      if (r.landmarks) faces.push_back(&*r.landmarks);
    if (faces.empty() && !l.not_found) continue;
    const int n = static_cast<int>(faces.size()) + l.not_found;
    print_landmark_line(level, "FP-net", faces, [](const LandmarkErrors& e) -> const Eigen::VectorXf& { return e.fp_net; }, n);
    for (size_t k = 0; k < policies.size(); ++k)
      print_landmark_line(level, policies.size() > 1 ? "FP-net+SHR " + policies[k] : "FP-net+SHR", faces,
                          [k](const LandmarkErrors& e) -> const Eigen::VectorXf& { return e.shr[k]; }, n);
    if (all.front()->dlib_ran())  // of the faces the networks' face detector found
      print_landmark_line(level, "dlib (68-point predictor)", faces,
                          [](const LandmarkErrors& e) -> const Eigen::VectorXf& { return e.dlib; },
                          static_cast<int>(faces.size()));
    if (std::any_of(faces.begin(), faces.end(), [](const LandmarkErrors* f) { return f->dlib_on_detector.size() > 0; }))
      print_landmark_line(level, "dlib on the detector's box", faces,
                          [](const LandmarkErrors& e) -> const Eigen::VectorXf& { return e.dlib_on_detector; },
                          static_cast<int>(faces.size()));
  }
}

void print_table(const std::map<int, Level>& by_level, const std::vector<std::string>& policies) {
  std::vector<std::string> columns{"FP(All)", "FP(Vis)"};
  for (const std::string& p : policies) columns.push_back(policies.size() > 1 ? "+" + p : "+SHR");
  const int width = 9 * static_cast<int>(columns.size());
  std::printf("\n%-9s %-11s %-*s  %-*s  %9s  %s\n", "occluded", "faces found", width, "mean score s",
              width, "mean NRME", "fallback", "judged occluded: precision recall");
  std::printf("%-9s %-10s ", "", "");
  for (int twice = 0; twice < 2; ++twice) {
    std::printf(" ");
    for (const std::string& c : columns) std::printf(" %8s", c.c_str());
  }
  std::printf("\n");
  for (const auto& [level, l] : by_level) {
    const std::vector<SampleFigures>& rows = l.rows;
    if (rows.empty()) {
      std::printf("%7d%%  %4d of %-4d (none found)\n", level, 0, l.all());
      continue;
    }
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
    std::printf("%7d%%  %4zu of %-4d", level, rows.size(), l.all());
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
void print_fp_visibility(const std::map<int, Level>& by_level) {
  std::printf("\nvisibility per FP: precision / recall of 'occluded' (\"-\": none judged / none occluded)\n%-3s %-16s",
              "FP", "name");
  for (const auto& entry : by_level) std::printf(" %13d%%", entry.first);
  std::printf("\n");
  for (int k = 0; k < kNumFPs; ++k) {
    std::printf("%-3d %-16s", k, std::string(fp_layout()[k].name).c_str());
    for (const auto& [level, l] : by_level) {
      OcclusionDecisions d;
      for (const SampleFigures& r : l.rows)
        if (r.visibility) d += (*r.visibility)[k];
      std::printf(" %6s /%6s", percent(d.precision()).c_str(), percent(d.recall()).c_str());
    }
    std::printf("\n");
  }
}

}  // namespace

void check_all_registered(const std::vector<ShardSample>& samples) {
  const auto failed = std::count_if(samples.begin(), samples.end(),
                                    [](const ShardSample& s) { return !s.figures && !s.not_found; });
  if (failed) throw std::runtime_error(std::to_string(failed) + " samples could not be registered");
}

void print_dataset_tables(const std::vector<ShardSample>& samples, const std::vector<std::string>& policies,
                          const std::string& crop, bool per_fp) {
  std::map<int, Level> by_level;
  for (const ShardSample& s : samples) {
    if (s.figures) by_level[occlusion_percent(s.figures->occlusion)].rows.push_back(*s.figures);
    if (s.not_found) ++by_level[occlusion_percent(*s.not_found)].not_found;
  }
  print_table(by_level, policies);
  print_landmark_table(by_level, policies, crop);
  if (per_fp) print_fp_visibility(by_level);
}

}  // namespace shr::app
