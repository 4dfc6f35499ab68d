// shr-studio: the SHR Studio viewer. Opens a window on a dataset folder, a photo or the
// synthetic world, or with --render-to draws the same view into a PNG with no display at all.
#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <memory>

#include "detector_input.h"
#include "environment.h"
#include "model_options.h"
#include "shr/baselines/dlib_baseline.h"
#include "shr/common/version.h"
#include "shr/data/image_file.h"
#include "shr/model/face_model_io.h"
#include "shr/ui/headless.h"
#include "shr/ui/layers.h"
#include "shr/ui/review.h"
#include "shr/ui/session.h"
#include "shr/ui/view_request.h"
#include "shr/ui/window.h"
#include "usage_error.h"

namespace {

// Where flags and notes go: the folder's shr-review.csv, or beside a single file.
std::string review_file_for(const std::string& input) {
  if (std::filesystem::is_directory(input)) return (std::filesystem::path(input) / "shr-review.csv").string();
  return input + ".shr-review.csv";
}

// --move's values: a name, or a move number from 1 in plain digits ("12abc" is no move).
// Whether the number is within the registration's moves is known only once it has run.
const CLI::Validator kMoveValue(
    [](std::string& s) -> std::string {
      if (s == "initial" || s == "best" || s == "fp-all" || s == "fp-vis") return {};
      const bool number = !s.empty() && s.size() <= 9 && s.find_first_not_of("0123456789") ==
                          std::string::npos && std::stoi(s) >= 1;
      return number ? "" : "--move takes initial, best, fp-all, fp-vis or a move number, not '" + s + "'";
    },
    "MOVE");

const CLI::Validator kLandmarkValue(
    [](std::string& s) -> std::string {
      return shr::ui::landmark_from_name(s)
                 ? ""
                 : "--inspect takes fp:K (K 0-18) or nfp:K (K 0-20), not '" + s + "'";
    },
    "LANDMARK");

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{
      "SHR Studio viewer: a face image, its confidence maps, its ground truth, and SHR's "
      "registration of the face model replayed move by move with what core computed at each "
      "(the state's samples, the sampling lines, the retrieved shapes, what-ifs); for a "
      "dataset, a table of every sample's scores and errors with flags and notes.\n"
      "INPUT may be a photo: its face is found, FP-net and NFP-net give its maps and SHR "
      "registers the face model to it (--model; the default face unless named), drawn as the "
      "hypothesis's mesh over the whole photo with the face box; a 300-W folder's entries get "
      "the networks' maps too, and --model registers them with that model.\n"
      "With no INPUT it shows the synthetic world's built-in sample: the default face "
      "(MediaPipe's canonical mesh) at yaw 35, pitch -8, roll 6, with 16% of the face occluded.",
      "shr-studio"};
  std::string dataset;
  shr::app::ModelOptions model;
  std::string render_to, layer = "none";
  int width = 1280, height = 720, sample = 0, map_index = 0;
  std::string move = "initial";
  std::string policy = "network", session_path;
  uint64_t seed = shr::ui::kDefaultSampleSeed;
  bool no_panels = false;
  std::string inspect, references, review_csv;
  bool table = false, play = false, dlib = false;
  int timed_frames = 0;
  cli.add_option("INPUT", dataset,
                 "A dataset folder (the sample format, or 300-W .pts files), a sample, or a photo");
  shr::app::DetectorOptions detector_options;
  shr::app::add_detector_options(cli, detector_options);
  shr::app::add_model_options(cli, model);
  cli.add_option("--seed", seed, "Seed of the synthetic world (without DATASET)")
      ->capture_default_str();
  cli.add_option("--sample", sample,
                 "Index of the sample to show first (0 to the count less 1; out of range: an "
                 "error, exit code 2 with --render-to)")
      ->capture_default_str();
  cli.add_option("--map", layer,
                 "Map layer: none, fp, nfp (one map, --map-index), fp-all, nfp-all, nfp-sum")
      ->check(CLI::IsMember({"none", "fp", "nfp", "fp-all", "nfp-all", "nfp-sum"}))
      ->capture_default_str();
  cli.add_option("--map-index", map_index,
                 "Which FP or NFP map --map fp|nfp shows (0 to the sample's map count less 1: "
                 "H_a 0-18, H_b 0-20)");
  cli.add_option("--move", move,
                 "The hypothesis to show: initial, best, fp-all or fp-vis (the baselines), or a "
                 "move number of the registration (1 to N*T1*T2; out of range: an error)")
      ->check(kMoveValue)
      ->capture_default_str();
  cli.add_option("--policy", policy,
                 "What moves the SPs: network (the shipped policy networks), greedy or random")
      ->check(CLI::IsMember(shr::policy_kind_names()))
      ->capture_default_str();
  std::string compare;
  cli.add_option("--compare", compare,
                 "Overlay another hypothesis of the sample (orange): previous (move t-1), fp-all, "
                 "fp-vis, initial, best, or a policy (network, greedy, random: the same move of "
                 "the sample registered by that policy)")
      ->check(CLI::IsMember({"previous", "fp-all", "fp-vis", "initial", "best", "network",
                             "greedy", "random"}));
  for (const shr::ui::LayerRow& row : shr::ui::layer_table())
    if (row.flag) cli.add_flag(row.flag, row.flag_help);  // --shaded, --descriptors, ...
  cli.add_option("--inspect", inspect,
                 "List one landmark's samples and bits in the inspector (top right): fp:K (0-18) or "
                 "nfp:K (0-20)")
      ->check(kLandmarkValue);
  cli.add_option("--references", references,
                 "Reference database for SP retrieval on turned faces (shr build-reference); "
                 "without one the SPs start by reprojection");
  cli.add_flag("--table", table,
               "Show the dataset table (F2): every sample of DATASET registered in the background, "
               "with its scores and errors, failures, flags and notes");
  cli.add_flag("--dlib", dlib,
               "Give the table dlib's NME too: its 68-point predictor (libdlib-data) on its own "
               "detector's box, as `shr register --dlib` measures it (slower rows)");
  cli.add_option("--review", review_csv,
                 "The CSV that keeps the table's flags and notes (written as they change, read "
                 "back on opening; default: DATASET/shr-review.csv)");
  cli.add_option("--session", session_path,
                 "Restore a saved session (Ctrl+S in the window saves one, here or to "
                 "shr-studio.session.json); options given as well override it");
  cli.add_option("--render-to", render_to,
                 "Render the view to this PNG through headless EGL (no display needed) and exit");
  cli.add_option("--width", width, "Window or image width in pixels")
      ->check(CLI::Range(1, 8192))
      ->capture_default_str();
  cli.add_option("--height", height, "Window or image height in pixels")
      ->check(CLI::Range(1, 8192))
      ->capture_default_str();
  cli.add_flag("--no-panels", no_panels, "Hide the side panel (Tab toggles it in the window)");
  cli.add_flag("--play", play,
               "Start playing the moves (Space pauses); with --time-frames, each timed frame "
               "shows the next move");
  cli.add_option("--time-frames", timed_frames,
                 "With --render-to: also draw this many more frames and print the mean frame time")
      ->check(CLI::Range(0, 10000));
  cli.set_version_flag("--version", shr::shr_version_string(), "The version and the commit it was built from");
  cli.footer(shr::app::environment_help());
  try {
    cli.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return shr::app::exit_status(cli, e);
  }

  try {
    shr::ui::Session session;
    if (!session_path.empty()) session = shr::ui::load_session(session_path);
    const auto given = [&](const char* name) { return cli.get_option(name)->count() > 0; };
    if (given("INPUT")) session.dataset = dataset;
    if (given("--model")) session.model = model.model;
    if (given("--landmarks")) session.landmarks = model.landmarks;
    if (given("--seed")) session.seed = seed;
    if (given("--references")) session.references = references;
    shr::ui::ViewState& view = session.view;
    for (const shr::ui::LayerRow& row : shr::ui::layer_table())
      if (row.flag && given(row.flag)) view.layers.*row.shown = true;
    if (no_panels) view.layers.panels = false;
    if (table) view.review.table = true;
    // Real data: where the face was found (or given) matters as much as the mesh.
    if (given("INPUT")) view.layers.face_box = true;
    if (play) view.playback.playing = true;
    if (given("--inspect")) view.nav.inspect = shr::ui::landmark_from_name(inspect);  // checked
    if (given("--sample")) view.nav.sample_index = sample;
    if (given("--map")) view.layers.map = *shr::ui::map_layer_from_name(layer);  // CLI11 checked it
    if (given("--map-index")) view.layers.map_index = map_index;
    if (given("--policy")) view.nav.policy = *shr::policy_kind_from_name(policy);
    if (const auto other = shr::policy_kind_from_name(compare)) {
      view.compare = {shr::ui::CompareWith::OtherPolicy, *other};
    } else if (given("--compare")) {
      view.compare.with = *shr::ui::compare_from_name(compare);  // CLI11 checked it
    }
    if (move == "best") {
      view.nav.move = shr::ui::kMoveBest;
    } else if (move == "fp-all" || move == "fp-vis") {
      view.nav.move = move == "fp-all" ? shr::ui::kMoveFpAll : shr::ui::kMoveFpVis;
    } else if (given("--move") && move != "initial") {
      view.nav.move = std::stoi(move) - 1;  // kMoveValue checked the digits
    } else if (given("--move")) {
      view.nav.move = -1;
    }
    std::unique_ptr<shr::ui::SampleSource> source;
    if (session.dataset.empty()) {
      source = std::make_unique<shr::ui::GeneratorSource>(
          shr::load_face_model(session.model, session.landmarks), session.model,
          session.generator, session.seed);
    } else {
      auto detectors = std::make_shared<shr::app::DetectorContext>(detector_options);
      source = std::make_unique<shr::ui::DatasetSource>(
          session.dataset, [detectors](const std::string& path, const std::optional<cv::Rect2f>& box) {
            return detectors->read(path, box);
          });
      if (dlib) {
        auto predictor = std::make_shared<const shr::DlibShapePredictor>();
        const bool oracle = detector_options.crop == "truth";
        source->set_landmark_baseline(
            [predictor, oracle](const shr::Sample& s) { return shr::dlib_baseline(s, *predictor, oracle).fps; });
      }
    }
    // A dataset's samples name their own models; --model registers them with another (their
    // true meshes keep their own).
    const bool named_model =
        !session.dataset.empty() && (given("--model") || session.model != "default");
    if (!session.references.empty() || named_model) {
      shr::RegistrationSettings settings;
      settings.references = session.references;
      if (named_model) settings.model = session.model;
      source->engine().setup = std::make_shared<const shr::RegistrationSetup>(settings);
    }
    source->engine().policy = view.nav.policy;  // what the table registers with
    if (!session.dataset.empty()) {
      const std::string csv = review_csv.empty()
                                  ? review_file_for(session.dataset)
                                  : review_csv;
      source->attach_review(std::make_unique<shr::ui::DatasetReview>(source->worker_copy(), csv));
    }
    if (!render_to.empty()) {
      const shr::ui::HeadlessFrame frame =
          shr::ui::render_headless(*source, view, width, height, timed_frames);
      // Not the view asked for: no picture of another one.
      if (!frame.request_error.empty()) {
        std::fprintf(stderr, "shr-studio: %s\n", frame.request_error.c_str());
        return 2;
      }
      shr::write_image_atomically(render_to, frame.image);
      std::printf("wrote %s (%dx%d)\n", render_to.c_str(), width, height);
      if (timed_frames > 0) {
        std::printf("%d frames: %.2f ms a frame (%.0f frames per second)\n", timed_frames,
                    frame.frame_ms, 1000.0 / frame.frame_ms);
      }
      if (!frame.error.empty()) throw std::runtime_error(frame.error);
      return 0;
    }
    const std::string save_to = session_path.empty() ? "shr-studio.session.json" : session_path;
    shr::ui::run_window(*source, view, width, height, [&](const shr::ui::ViewState& now) {
      shr::ui::Session saved = session;
      saved.view = now;
      if (const shr::SynthConfig* generator = source->generator_config()) saved.generator = *generator;
      shr::ui::save_session(save_to, saved);
      return "saved session to " + save_to;
    });
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "shr-studio: %s\n", e.what());
    return 1;
  }
}
