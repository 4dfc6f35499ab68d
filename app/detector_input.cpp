#include "detector_input.h"

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

#include "command_line.h"
#include "shr/data/image_file.h"
#include "shr/data/sample_io.h"
#include "shr/data/validation_split.h"
#include "shr/detection/photo_sample.h"

namespace shr::app {

namespace fs = std::filesystem;

void add_detector_options(CLI::App& c, DetectorOptions& o) {
  c.add_option("--fp-net", o.fp_net, "FP-net for entries without maps (shr-detector JSON)")
      ->capture_default_str();
  c.add_option("--nfp-net", o.nfp_net, "NFP-net for entries without maps (shr-detector JSON)")
      ->capture_default_str();
  c.add_option("--box", o.box,
               "A photo's landmark box X Y W H (brows to chin, ear to ear), in photo pixels, "
               "instead of detecting the face")
      ->expected(4);
  c.add_option("--context", o.context, "The networks' crop side over the landmark box's larger side")
      ->check(CLI::Range(1.0f, 4.0f))
      ->capture_default_str();
  c.add_option("--cascade", o.cascade, "OpenCV face cascade (XML)")->capture_default_str();
  c.add_option("--crop", o.crop,
               "Of dataset entries with ground truth: crop around the face detector's face that "
               "matches the annotation (the true landmark box where it finds none), or around "
               "the true landmarks (an oracle: no user has them)")
      ->check(CLI::IsMember({"detector", "truth"}))
      ->capture_default_str();
}

std::string crop_rule(const std::string& crop) {
  if (crop == "truth") return "TRUE LANDMARKS (oracle)";
  char rule[160];
  std::snprintf(rule, sizeof rule,
                "face detector (OpenCV cascade): the face whose landmark box overlaps the true one "
                "best, IoU >= %.2g; else the true landmark box",
                kMatchingIou);
  return rule;
}

void add_split_options(CLI::App& c, SplitOptions& o) {
  c.add_option("--split", o.split,
               "Of dataset folders: all entries, or the train or validation split of "
               "shr train-detector (by photo name)")
      ->check(CLI::IsMember({"all", "train", "validation"}))
      ->capture_default_str();
  c.add_option("--validation-fraction", o.validation_fraction, "The split's validation fraction")
      ->check(CLI::Range(0.0f, 0.9f))
      ->capture_default_str();
}

std::vector<std::string> entries_in_split(const std::vector<std::string>& inputs, const SplitOptions& o) {
  std::vector<std::string> entries;
  for (const std::string& in : inputs) {
    if (!fs::is_directory(in)) {
      entries.push_back(in);
      continue;
    }
    for (const std::string& e : list_dataset(in))
      if (o.split == "all" ||
          in_validation_split(fs::path(e).stem().string(), o.validation_fraction) == (o.split == "validation"))
        entries.push_back(e);
  }
  return entries;
}

bool is_photo(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext == ".jpg" || ext == ".jpeg" || ext == ".png" || ext == ".bmp";
}

void DetectorContext::load() {
  std::call_once(loaded_, [this] {
    fp_ = std::make_unique<TorchScriptDetector>(options_.fp_net);
    nfp_ = std::make_unique<TorchScriptDetector>(options_.nfp_net);
    check_detector_pair(*fp_, *nfp_);
  });
}

const TorchScriptDetector& DetectorContext::fp() { return load(), *fp_; }
const TorchScriptDetector& DetectorContext::nfp() { return load(), *nfp_; }

Sample DetectorContext::read(const std::string& path, const std::optional<cv::Rect2f>& given,
                             ImagePixels pixels) {
  const fs::path pts = fs::path(path).replace_extension(".pts");
  if (!is_photo(path) || fs::exists(pts)) {
    const std::string entry = is_photo(path) ? pts.string() : path;
    Sample s = read_dataset_entry(entry, pixels);
    const bool own_maps = s.fp_maps && s.nfp_maps && !options_.replace_maps && !given;
    if (own_maps || !s.truth) return s;
    if (s.image.empty()) s = read_dataset_entry(entry);  // the networks need its pixels
    if (s.image.empty()) return s;
    const cv::Rect2f truth = landmark_roi(s.truth->fps, s.truth->nfps);
    cv::Rect2f box = truth;
    std::string from = "truth";
    if (given) {
      box = *given, from = "given";
    } else if (options_.crop == "detector") {
      const std::vector<cv::Rect> found = detect_faces(s.image, options_.cascade);
      const auto face = matching_face({found.begin(), found.end()}, kCascadeOffsets, truth);
      box = face ? landmark_box_of_face(*face) : truth, from = face ? "detected" : kNoDetection;
    }
    detect_maps(s, network_crop(box, options_.context), fp(), nfp());
    nlohmann::json p = nlohmann::json::parse(s.provenance);  // detect_maps': an object
    p.update({{"landmark_box", {box.x, box.y, box.width, box.height}},
              {"box_from", from},
              {"crop_rule", crop_rule(options_.crop)}});
    s.provenance = p.dump();
    return s;
  }
  const cv::Mat rgb = read_rgb_image(path);
  if (rgb.empty()) throw std::runtime_error(path + ": cannot read the image (missing, or not an image)");
  cv::Rect2f box;
  std::string from = "given";
  if (given) {
    box = *given;
  } else if (!options_.box.empty()) {
    box = cv::Rect2f(options_.box[0], options_.box[1], options_.box[2], options_.box[3]);
    check_landmark_box(box, options_.context, "--box");
  } else if (const auto face = detect_face(rgb, options_.cascade)) {
    box = landmark_box_of_face(*face), from = "detected";
  } else {
    throw NoFaceFound(path + ": no face found (give its landmark box with --box X Y W H)", rgb);
  }
  const cv::Rect crop = network_crop(box, options_.context);
  Sample s = photo_sample(rgb, fs::path(path).stem().string(), box, crop, fp(), nfp());
  nlohmann::json p = nlohmann::json::parse(s.provenance);  // photo_sample's: the maps
  p.update({{"made_by", "shr (photo)"},
            {"photo", path},
            {"landmark_box", {box.x, box.y, box.width, box.height}},
            {"box_from", from},
            {"crop", {crop.x, crop.y, crop.width, crop.height}},
            {"command", command_line()}});
  s.provenance = p.dump();
  return s;
}

}  // namespace shr::app
