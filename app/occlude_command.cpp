// shr occlude DATASET --level L --out DIR: the paper's Fig. 4 patches over every sample with
// ground truth (a 300-W folder, say), for measuring detectors and SHR under occlusion on real
// photos. Entry i gets the patches of seed (--seed, i): the same command, the same patches.
#include <cstdio>
#include <filesystem>
#include <nlohmann/json.hpp>

#include "batch_errors.h"
#include "command_line.h"
#include "commands.h"
#include "detector_input.h"
#include "output_folder.h"
#include "progress.h"
#include "shr/common/json_file.h"
#include "shr/common/tool_provenance.h"
#include "shr/data/occluders.h"
#include "shr/data/dataset_folder.h"
#include "shr/data/sample_io.h"

namespace shr::app {

void add_occlude_command(CLI::App& cli) {
  struct Options {
    std::string dataset, out;
    float level = 0.09f;
    OccluderSettings patches;
    uint64_t seed = 1;
    SplitOptions split;
  };
  auto o = std::make_shared<Options>();
  CLI::App* c = cli.add_subcommand(
      "occlude",
      "Draw the paper's occluding patches (a fraction of each face ROI; solid, noise or face-crop "
      "textures) over every sample of a dataset with ground truth, mark the landmarks they "
      "cover, and write the occluded samples (without maps: run your detector again)");
  c->add_option("DATASET", o->dataset, "Dataset folder (the sample format, or 300-W .pts files)")
      ->required();
  c->add_option("--out", o->out, "Folder to write the occluded samples to")->required();
  c->add_option("--level", o->level, "Fraction of the face ROI covered (the paper: 0.01 to 0.25)")
      ->check(CLI::Range(0.0f, 1.0f))
      ->capture_default_str();
  c->add_option("--patches", o->patches.count, "Patches sharing that area")
      ->check(CLI::Range(1, 16))
      ->capture_default_str();
  c->add_option("--aspect-max", o->patches.aspect_max, "Patch aspect ratios in [1/A, A]")
      ->check(CLI::Range(1.0f, 8.0f))
      ->capture_default_str();
  c->add_option("--seed", o->seed, "Seed of the patches")->capture_default_str();
  add_split_options(*c, o->split);
  c->callback([o, c] {
    const std::vector<std::string> entries = entries_in_split({o->dataset}, o->split);
    const bool fresh = is_fresh_output_folder("--out", o->out);
    auto lock = lock_output_folder("--out", o->out, *c);
    check_dataset_output_folder("--out", o->out);
    write_json_file((std::filesystem::path(o->out) / "dataset.json").string(),
                    {{"format", "shr-dataset"},
                     {"version", kSampleFormatVersion},
                     {"generator", "shr occlude"},
                     {"tool", tool_provenance()},
                     {"from", o->dataset},
                     {"options", recorded_options(*c)}},
                    1);
    Progress progress("occlude", static_cast<int>(entries.size()));
    BatchErrors errors;
    int written = 0;
    for (size_t i = 0; i < entries.size(); ++i) {
      written += errors.attempt(entries[i], [&] {
        Sample s = read_dataset_entry(entries[i]);
        occlude_sample(s, o->level, o->patches, o->seed * 1000003u + i);
        s.provenance = nlohmann::json{{"made_by", "shr occlude"},
                                      {"from", entries[i]},
                                      {"level", o->level},
                                      {"seed", o->seed},
                                      {"command", command_line()}}
                           .dump();
        write_sample(o->out, s);
      });
      progress.advance();
    }
    progress.finish();
    lock.reset();
    if (written == 0 && fresh) remove_if_nothing_written(o->out);
    std::printf("wrote %d occluded samples (%.0f%% of each face ROI) to %s\n", written,
                100.0 * o->level, o->out.c_str());
    errors.check(entries.size(), "entries");
  });
}

}  // namespace shr::app
