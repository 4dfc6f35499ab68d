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
#include "shr/evaluation/evaluation.h"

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
  c.add_option("--face-detector", o.face_detector,
               "The face detector: yunet (YuNet 2022mar, shipped), haar (OpenCV's Haar cascade, "
               "--cascade), dlib-hog (dlib's HOG detector), or a YuNet FILE.onnx")
      ->check(CLI::Validator(
          [](const std::string& name) {
            return is_face_detector_name(name) ? std::string() : "not " + std::string(kFaceDetectorChoices);
          },
          "DETECTOR"))
      ->capture_default_str();
  c.add_option("--cascade", o.cascade, "The Haar cascade (XML) of --face-detector haar")->capture_default_str();
  CLI::Option* face = c.add_option("--face", o.face,
                                   "Of a photo's faces, the K-th the detector found (0: its most "
                                   "confident); by default each face (register, maps) or the "
                                   "largest (the viewer)")
                          ->check(CLI::Range(0, 10000));
  c.add_flag("--largest", o.largest, "Of a photo's faces, only the largest")->excludes(face);
  c.add_flag("--upright", o.upright,
             "Turn the networks' crop by the face's in-plane rotation, from the eyes the face "
             "detector gives (YuNet), so that the networks see the face upright (the shipped "
             "networks were trained on unturned crops: docs/face-detection.md measures both)");
  c.add_flag("--flip-test", o.flip_test,
             "Also run the networks on the mirrored crop and average each landmark's two maps "
             "(test-time augmentation: twice the networks' time; docs/fp-net.md measures it)");
  c.add_option("--crop", o.crop,
               "Of dataset entries with ground truth: crop around the face detector's face that "
               "matches the annotation (none: the face is not found, counted, not registered), or "
               "around the true landmarks (an oracle: no user has them)")
      ->check(CLI::IsMember({"detector", "truth"}))
      ->capture_default_str();
}

std::string crop_rule(const std::string& crop, const std::string& face_detector) {
  if (crop == "truth") return "TRUE LANDMARKS (oracle)";
  char rule[256];
  std::snprintf(rule, sizeof rule,
                "face detector (%s): the face whose landmark box overlaps the true one best, IoU >= "
                "%.2g; none: not found",
                face_detector.c_str(), kMatchingIou);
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
    fp_ = std::make_unique<TorchScriptDetector>(options_.fp_net, options_.flip_test);
    nfp_ = std::make_unique<TorchScriptDetector>(options_.nfp_net, options_.flip_test);
    check_detector_pair(*fp_, *nfp_);
  });
}

const TorchScriptDetector& DetectorContext::fp() { return load(), *fp_; }
const TorchScriptDetector& DetectorContext::nfp() { return load(), *nfp_; }

const FaceDetector& DetectorContext::face_detector() {
  std::call_once(detector_loaded_, [this] {
    face_detector_ = make_face_detector(options_.face_detector, options_.cascade);
  });
  return *face_detector_;
}

namespace {

nlohmann::json box_json(const cv::Rect2f& b) { return {b.x, b.y, b.width, b.height}; }

// The detector's faces: its box, score and points, and the landmark box by its offsets.
nlohmann::json faces_json(const std::vector<FaceDetection>& faces, FaceBoxOffsets offsets) {
  nlohmann::json list = nlohmann::json::array();
  for (const FaceDetection& f : faces) {
    nlohmann::json points = nlohmann::json::array();
    for (const cv::Point2f& p : f.points) points.push_back({p.x, p.y});
    list.push_back({{"box", box_json(f.box)},
                    {"score", f.score},
                    {"points", points},
                    {"landmark_box", box_json(landmark_box_of_face(f.box, offsets))}});
  }
  return list;
}

// The detection of `faces` that matches the annotation (matching_face), if any.
std::optional<FaceDetection> matching_detection(const std::vector<FaceDetection>& faces, FaceBoxOffsets offsets,
                                                const cv::Rect2f& truth) {
  std::vector<cv::Rect2f> boxes;
  for (const FaceDetection& f : faces) boxes.push_back(f.box);
  const std::optional<cv::Rect2f> box = matching_face(boxes, offsets, truth);
  if (!box) return std::nullopt;
  return faces[static_cast<size_t>(std::find(boxes.begin(), boxes.end(), *box) - boxes.begin())];
}

std::string found_count(size_t n) {
  return n == 1 ? "1 face" : std::to_string(n) + " faces";
}

}  // namespace

Sample DetectorContext::read(const std::string& path, const std::optional<cv::Rect2f>& given,
                             ImagePixels pixels) {
  const fs::path pts = fs::path(path).replace_extension(".pts");
  if (!is_photo(path) || fs::exists(pts)) {
    const std::string entry = is_photo(path) ? pts.string() : path;
    Sample s = read_dataset_entry(entry, pixels);
    const bool own_maps = s.fp_maps && s.nfp_maps && !options_.replace_maps && !given;
    if (own_maps || !s.truth) return s;
    const bool detect = !given && options_.crop == "detector";
    if (detect && box_from(s) == kNoDetection && !options_.replace_maps)
      throw NoFaceFound(entry + ": no face found (when its maps were made; --replace-maps looks again)",
                        s.image, occluded_fraction(s));
    if (s.image.empty()) s = read_dataset_entry(entry);  // the networks need its pixels
    if (s.image.empty()) return s;
    const cv::Rect2f truth = landmark_roi(s.truth->fps, s.truth->nfps);
    cv::Rect2f box = truth;
    std::string from = "truth";
    std::vector<FaceDetection> found;
    float roll = 0;
    if (given) {
      box = *given, from = "given";
    } else if (detect) {
      found = face_detector().detect(s.image);
      const auto face = matching_detection(found, face_detector().offsets(), truth);
      if (!face)
        throw NoFaceFound(entry + ": no face found (" + face_detector().name() + " found " +
                              found_count(found.size()) + ", none the annotation's)",
                          s.image, occluded_fraction(s));
      box = landmark_box_of_face(face->box, face_detector().offsets()), from = "detected";
      roll = crop_roll(face);
    }
    detect_maps(s, network_crop(box, options_.context), fp(), nfp(), roll);
    nlohmann::json p = nlohmann::json::parse(s.provenance);  // detect_maps': an object
    p.update({{"landmark_box", box_json(box)},
              {"box_from", from},
              {"crop_rule", crop_rule(options_.crop, options_.face_detector)}});
    if (detect)
      p.update({{"face_detector", face_detector().name()}, {"faces", faces_json(found, face_detector().offsets())}});
    s.provenance = p.dump();
    return s;
  }
  const cv::Mat rgb = photo_pixels(path);
  const std::string stem = fs::path(path).stem().string();
  // A box given by hand keeps the list of the detector's faces, for the viewer to draw.
  if (given) return photo_face(path, rgb, face_detector().detect(rgb), *given, "given", std::nullopt, stem);
  if (!options_.box.empty()) {
    const cv::Rect2f box(options_.box[0], options_.box[1], options_.box[2], options_.box[3]);
    check_landmark_box(box, options_.context, "--box");
    return photo_face(path, rgb, {}, box, "given", std::nullopt, stem);
  }
  const std::vector<FaceDetection> faces = photo_faces(path, rgb);
  FaceDetection face = *largest_face(faces);
  if (options_.face) {
    if (*options_.face >= static_cast<int>(faces.size()))
      throw NoFaceFound(path + ": --face " + std::to_string(*options_.face) + ": " + face_detector().name() +
                            " found " + found_count(faces.size()) + " (0 to " + std::to_string(faces.size() - 1) + ")",
                        rgb);
    face = faces[static_cast<size_t>(*options_.face)];
  }
  return photo_face(path, rgb, faces, landmark_box_of_face(face.box, face_detector().offsets()), "detected", face, stem);
}

std::vector<Sample> DetectorContext::read_every_face(const std::string& photo) {
  if (!is_photo(photo) || fs::exists(fs::path(photo).replace_extension(".pts")) || options_.face ||
      options_.largest || !options_.box.empty())
    return {read(photo)};
  const cv::Mat rgb = photo_pixels(photo);
  const std::vector<FaceDetection> faces = photo_faces(photo, rgb);
  const std::string stem = fs::path(photo).stem().string();
  std::vector<Sample> samples;
  for (size_t k = 0; k < faces.size(); ++k)
    samples.push_back(photo_face(photo, rgb, faces, landmark_box_of_face(faces[k].box, face_detector().offsets()),
                                 "detected", faces[k], faces.size() == 1 ? stem : stem + "_face" + std::to_string(k)));
  return samples;
}

Sample DetectorContext::photo_face(const std::string& path, const cv::Mat& rgb, const std::vector<FaceDetection>& faces,
                                   const cv::Rect2f& box, const std::string& from,
                                   const std::optional<FaceDetection>& face, const std::string& id) {
  const cv::Rect crop = network_crop(box, options_.context);
  Sample s = photo_sample(rgb, id, box, crop, fp(), nfp(), crop_roll(face));
  nlohmann::json p = nlohmann::json::parse(s.provenance);  // photo_sample's: the maps
  p.update({{"made_by", "shr (photo)"},
            {"photo", path},
            {"landmark_box", box_json(box)},
            {"box_from", from},
            {"crop", {crop.x, crop.y, crop.width, crop.height}},
            {"command", command_line()}});
  if (!faces.empty()) {
    p["face_detector"] = face_detector().name();
    p["faces"] = faces_json(faces, face_detector().offsets());
  }
  if (face) p["face"] = faces_json({*face}, face_detector().offsets()).front();
  s.provenance = p.dump();
  return s;
}

cv::Mat DetectorContext::photo_pixels(const std::string& path) {
  cv::Mat rgb = read_rgb_image(path);
  if (rgb.empty()) throw std::runtime_error(path + ": cannot read the image (missing, or not an image)");
  return rgb;
}

std::vector<FaceDetection> DetectorContext::photo_faces(const std::string& path, const cv::Mat& rgb) {
  std::vector<FaceDetection> faces = face_detector().detect(rgb);
  if (faces.empty())
    throw NoFaceFound(path + ": no face found by " + face_detector().name() +
                          " (give its landmark box with --box X Y W H)",
                      rgb);
  return faces;
}

float DetectorContext::crop_roll(const std::optional<FaceDetection>& face) const {
  return options_.upright && face ? face_roll(*face) : 0.0f;
}

}  // namespace shr::app
