// shr maps INPUT... --out DIR: photos (and dataset folders) into samples with FP-net's and
// NFP-net's maps. A photo's face is found (or given with --box), cropped as the networks were
// trained to see it, and written as the crop with its maps; an entry of a dataset with
// ground truth (300-W .pts, or samples from shr occlude) keeps its image and truth and gets
// the maps of the crop of the detected face that matches its annotation (--crop, as
// detector_input.h says); where the face detector finds none, it is written without maps,
// marked not found (its provenance's box_from), so that the tables of `shr register`, `shr
// report` and `shr ablation` count it. A photo gives a sample per face (--face, --largest:
// one). `shr register` and `shr-studio` open the result. With --shard I/N
// it does the entries of shard I alone: N jobs writing into one folder write what one does.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "commands.h"
#include "detector_input.h"
#include "output_folder.h"
#include "progress.h"
#include "shard_option.h"
#include "shr/common/json_file.h"
#include "shr/common/tool_provenance.h"
#include "shr/data/dataset_folder.h"
#include "shr/data/sample_io.h"

namespace shr::app {

namespace {

struct MapsOptions {
  DetectorOptions detectors;
  SplitOptions split;
  std::vector<std::string> inputs;
  std::string out;
  std::optional<Shard> shard;
};

// OUT/dataset.json, before any sample: the folder is a dataset from the start, so that the
// jobs of a sharded run that start later write into it too (check_dataset_output_folder). The
// same document from every shard: nothing in it is a shard's.
void write_dataset_document(const MapsOptions& o, const CLI::App& command) {
  const nlohmann::json doc = {{"format", "shr-dataset"},
                              {"version", kSampleFormatVersion},
                              {"generator", "shr maps"},
                              {"tool", tool_provenance()},
                              {"from", o.inputs},
                              {"split", o.split.split},
                              {"fp_net", o.detectors.fp_net},
                              {"nfp_net", o.detectors.nfp_net},
                              {"crop", crop_rule(o.detectors.crop, o.detectors.face_detector)},
                              {"options", recorded_options(command)}};
  write_json_file((std::filesystem::path(o.out) / "dataset.json").string(), doc, 1);
}

// An annotated entry whose face the detector did not find: as it is, without maps, marked so.
Sample not_found_sample(const std::string& entry, const std::string& face_detector) {
  const std::filesystem::path pts = std::filesystem::path(entry).replace_extension(".pts");
  Sample s = read_dataset_entry(is_photo(entry) ? pts.string() : entry);
  s.fp_maps.reset(), s.nfp_maps.reset(), s.fp_feature.resize(0);
  nlohmann::json p = nlohmann::json::parse(s.provenance, nullptr, false);
  if (!p.is_object()) p = nlohmann::json::object();
  p.erase("maps");
  p.update({{"box_from", kNoDetection}, {"face_detector", face_detector}});
  s.provenance = p.dump();
  return s;
}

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
  add_shard_option(*c, o->shard,
                   "Only the entries of shard I of N (0 <= I < N; an entry is in the shard its "
                   "sample id's FNV-1a hash modulo N says, a photo by its file name): N jobs "
                   "with one --out write what one job writes");
  c->callback([o, c] {
    o->detectors.replace_maps = true;
    DetectorContext detectors(o->detectors);
    detectors.fp();  // the networks load (or fail) once, before any photo
    const std::vector<std::string> all = entries_in_split(o->inputs, o->split);
    std::vector<std::string> entries;
    for (int place : entries_of(all, o->shard, 1)) entries.push_back(all[place]);
    if (o->shard)
      std::printf("shard %s: %zu of the inputs' %zu entries\n", shard_text(*o->shard).c_str(),
                  entries.size(), all.size());
    const bool fresh = is_fresh_output_folder("--out", o->out);
    auto lock = lock_output_folder("--out", o->out, *c);
    check_dataset_output_folder("--out", o->out);
    write_dataset_document(*o, *c);
    Progress progress("maps", static_cast<int>(entries.size()));
    int written = 0, failed = 0, not_found = 0;
    for (const std::string& e : entries) {
      try {
        for (const Sample& s : detectors.read_every_face(e)) write_sample(o->out, s), ++written;
      } catch (const NoFaceFound& missed) {
        if (!missed.occlusion) {
          std::fprintf(stderr, "\nshr: %s\n", missed.what());
          ++failed;
        } else {
          write_sample(o->out, not_found_sample(e, detectors.face_detector().name()));
          ++written, ++not_found;
        }
      } catch (const std::exception& ex) {
        std::fprintf(stderr, "\nshr: %s\n", ex.what());
        ++failed;
      }
      progress.advance();
    }
    progress.finish();
    lock.reset();
    if (written == 0 && fresh) remove_if_nothing_written(o->out);
    std::printf("wrote %d samples to %s%s%s\n", written, o->out.c_str(),
                not_found ? (" (" + std::to_string(not_found) + " without maps: no face found)").c_str() : "",
                failed ? (", " + std::to_string(failed) + " inputs failed").c_str() : "");
    if (failed) throw CLI::RuntimeError(1);
  });
}

}  // namespace shr::app
