// shr maps PHOTO... --fp-net FP.json --nfp-net NFP.json --out DIR: real photos into samples.
// Each photo's face is found (or given with --box), cropped with context, and run through the
// user's FP-net and NFP-net (TorchScript, torchscript_detector.h); the crop and its maps are
// written as a sample that `shr register` and `shr-studio` open.
#include <cstdio>
#include <filesystem>
#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <nlohmann/json.hpp>

#include "command_line.h"
#include "commands.h"
#include "shr/face_detection.h"
#include "shr/photo_sample.h"
#include "shr/sample_io.h"
#include "shr/torchscript_detector.h"

namespace shr::app {

namespace {

struct MapsOptions {
  std::vector<std::string> photos;
  std::string fp_net, nfp_net, out, cascade = default_face_cascade();
  std::vector<int> box;
  float context = 1.4f;
};

cv::Mat read_rgb(const std::string& path) {
  const cv::Mat bgr = cv::imread(path, cv::IMREAD_COLOR);
  if (bgr.empty()) throw std::runtime_error(path + ": cannot read the image (missing, or not an image)");
  cv::Mat rgb;
  cv::cvtColor(bgr, rgb, cv::COLOR_BGR2RGB);
  return rgb;
}

// One photo into a sample; throws naming the photo when there is no face.
Sample sample_of(const std::string& photo, const MapsOptions& o, const TorchScriptDetector& fp,
                 const TorchScriptDetector& nfp) {
  const cv::Mat image = read_rgb(photo);
  cv::Rect face;
  if (!o.box.empty()) {
    face = cv::Rect(o.box[0], o.box[1], o.box[2], o.box[3]);
  } else if (const auto found = detect_face(image, o.cascade)) {
    face = *found;
  } else {
    throw std::runtime_error(photo + ": no face found (give its box with --box X Y W H)");
  }
  const cv::Rect crop = face_crop_box(face, o.context);
  Sample s = photo_sample(image, std::filesystem::path(photo).stem().string(), face, crop, fp, nfp);
  s.provenance = nlohmann::json{{"made_by", "shr maps"},
                                {"photo", photo},
                                {"face", {face.x, face.y, face.width, face.height}},
                                {"face_from", o.box.empty() ? "detected" : "given"},
                                {"crop", {crop.x, crop.y, crop.width, crop.height}},
                                {"fp_net", o.fp_net},
                                {"nfp_net", o.nfp_net},
                                {"command", command_line()}}
                     .dump();
  return s;
}

}  // namespace

void add_maps_command(CLI::App& cli) {
  auto o = std::make_shared<MapsOptions>();
  CLI::App* c = cli.add_subcommand(
      "maps",
      "Turn photos into samples: find the face (OpenCV's cascade, or --box), crop it, run your "
      "FP-net and NFP-net (TorchScript with a shr-detector description) and write the crop "
      "with its maps H_a and H_b to DIR, for shr register and shr-studio");
  c->add_option("PHOTO", o->photos, "Photos (PNG, JPEG, ...)")->required();
  c->add_option("--fp-net", o->fp_net, "The FP-net's description (shr-detector JSON, net fp)")->required();
  c->add_option("--nfp-net", o->nfp_net, "The NFP-net's description (shr-detector JSON, net nfp)")->required();
  c->add_option("--out", o->out, "Dataset folder to write the samples to")->required();
  c->add_option("--box", o->box, "The face's box X Y W H in photo pixels (instead of detecting it)")
      ->expected(4);
  c->add_option("--context", o->context, "Crop side as a multiple of the face box's larger side")
      ->check(CLI::Range(1.0f, 4.0f))
      ->capture_default_str();
  c->add_option("--cascade", o->cascade, "OpenCV face cascade (XML)")->capture_default_str();
  c->callback([o] {
    const TorchScriptDetector fp(o->fp_net), nfp(o->nfp_net);
    check_detector_pair(fp, nfp);  // once, before any photo
    std::filesystem::create_directories(o->out);
    int written = 0, failed = 0;
    for (const std::string& photo : o->photos) {
      try {
        const std::string path = write_sample(o->out, sample_of(photo, *o, fp, nfp));
        std::printf("%s -> %s\n", photo.c_str(), path.c_str());
        ++written;
      } catch (const std::exception& e) {
        std::fprintf(stderr, "shr: %s\n", e.what());
        ++failed;
      }
      std::fflush(stdout);
    }
    std::printf("wrote %d samples to %s%s\n", written, o->out.c_str(),
                failed ? (", " + std::to_string(failed) + " photos failed").c_str() : "");
    if (failed) throw CLI::RuntimeError(1);
  });
}

}  // namespace shr::app
