// shr maps INPUT... --out DIR: photos (and dataset folders) into samples with FP-net's and
// NFP-net's maps. A photo's face is found (or given with --box), cropped as the networks were
// trained to see it, and written as the crop with its maps; an entry of a dataset with
// ground truth (300-W .pts, or samples from shr occlude) keeps its image and truth and gets
// the maps of the crop of the detected face that matches its annotation (--crop, as
// detector_input.h says). `shr register` and `shr-studio` open the result.
#include <cstdio>
#include <filesystem>

#include "commands.h"
#include "detector_input.h"
#include "progress.h"
#include "shr/data/dataset_folder.h"
#include "shr/data/sample_io.h"

namespace shr::app {

namespace {

struct MapsOptions {
  DetectorOptions detectors;
  SplitOptions split;
  std::vector<std::string> inputs;
  std::string out;
};

}  // namespace

void add_maps_command(CLI::App& cli) {
  auto o = std::make_shared<MapsOptions>();
  CLI::App* c = cli.add_subcommand(
      "maps",
      "Turn photos, or dataset folders with ground truth, into samples with the maps H_a and "
      "H_b of FP-net and NFP-net (the shipped ones, or yours: TorchScript with a shr-detector "
      "description), for shr register and shr-studio");
  c->add_option("INPUT", o->inputs, "Photos (PNG, JPEG, ...) or dataset folders")->required();
  c->add_option("--out", o->out, "Dataset folder to write the samples to")->required();
  add_split_options(*c, o->split);
  add_detector_options(*c, o->detectors);
  c->callback([o] {
    o->detectors.replace_maps = true;
    DetectorContext detectors(o->detectors);
    detectors.fp();  // the networks load (or fail) once, before any photo
    const std::vector<std::string> entries = entries_in_split(o->inputs, o->split);
    check_dataset_output_folder("--out", o->out);
    std::filesystem::create_directories(o->out);
    Progress progress("maps", static_cast<int>(entries.size()));
    int written = 0, failed = 0;
    for (const std::string& e : entries) {
      try {
        write_sample(o->out, detectors.read(e));
        ++written;
      } catch (const std::exception& ex) {
        std::fprintf(stderr, "\nshr: %s\n", ex.what());
        ++failed;
      }
      progress.advance();
    }
    progress.finish();
    std::printf("wrote %d samples to %s%s\n", written, o->out.c_str(),
                failed ? (", " + std::to_string(failed) + " inputs failed").c_str() : "");
    if (failed) throw CLI::RuntimeError(1);
  });
}

}  // namespace shr::app
