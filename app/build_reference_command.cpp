// shr build-reference DATASET... --out FILE: the reference database for SP shape retrieval,
// optionally with FP-net's retrieval layer chosen first by the paper's LDA criterion.
#include <cstdio>

#include "commands.h"
#include "dataset_loading.h"
#include "detector_input.h"
#include "learning.h"
#include "progress.h"
#include "shr/data/sample_io.h"
#include "shr/model/face_model_io.h"
#include "shr/registration/sensible_points.h"

namespace shr::app {

namespace {

struct BuildReferenceOptions {
  std::vector<std::string> datasets;
  std::string out, feature = "auto";
  bool choose_layer = false;
  int max_references = 0;
  DetectorOptions detectors;
  SplitOptions split;
};

}  // namespace

void add_build_reference_command(CLI::App& cli) {
  auto o = std::make_shared<BuildReferenceOptions>();
  CLI::App* c = cli.add_subcommand(
      "build-reference",
      "Build the reference database for robust shape retrieval: the retrieval feature and true "
      "FPs of every sample with ground truth (entries without maps get the networks'); with "
      "--choose-layer, first pick FP-net's retrieval layer by LDA over 45 head-pose classes");
  c->add_option("DATASET", o->datasets, "Dataset folders")->required();
  c->add_option("--out", o->out, "Database file to write (JSON)")->required();
  c->add_option("--feature", o->feature,
                "fp-net (FP-net's layer, as the paper), map-window (cut from the maps), or auto: "
                "fp-net when every sample has FP-net's feature")
      ->check(CLI::IsMember({"auto", "fp-net", "map-window"}))
      ->capture_default_str();
  c->add_flag("--choose-layer", o->choose_layer,
              "Choose --fp-net's retrieval layer by the LDA criterion (saves the network)");
  c->add_option("--max-references", o->max_references,
                "Keep at most this many references, evenly spread over the entries (0: all; "
                "the layer choice still sees every entry)")
      ->check(CLI::NonNegativeNumber);
  add_detector_options(*c, o->detectors);
  add_split_options(*c, o->split);
  c->callback([o] {
    const std::vector<std::string> entries = entries_in_split(o->datasets, o->split);
    if (o->choose_layer) learning().choose_feature_layer(entries, o->detectors.fp_net);
    DetectorContext detectors(o->detectors);
    BatchErrors errors;
    std::vector<std::string> kept = entries;
    if (o->max_references > 0 && static_cast<int>(entries.size()) > o->max_references) {
      kept.clear();
      for (int i = 0; i < o->max_references; ++i)
        kept.push_back(entries[static_cast<size_t>(i) * entries.size() / o->max_references]);
    }
    const std::vector<Sample> samples =
        read_all(kept, "maps", [&](const std::string& e) { return detectors.read(e); }, errors);
    std::string feature = o->feature;
    if (feature == "auto") {
      feature = "fp-net";
      for (const Sample& s : samples)
        if (!s.fp_feature.size()) feature = "map-window";
    }
    const ReferenceDatabase db = build_reference_database(samples, feature);
    save_reference_database(db, o->out);
    std::printf("wrote %d references (feature %s) to %s\n", db.size(), feature.c_str(), o->out.c_str());
    errors.check(kept.size(), "entries");
  });
}

}  // namespace shr::app
