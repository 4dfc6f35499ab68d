// shr dataset list|validate DIR: what a dataset folder holds, and whether all of it reads.
#include <cstdio>

#include "batch_errors.h"
#include "commands.h"
#include "progress.h"
#include "shr/data/corrections.h"
#include "shr/data/dataset_folder.h"
#include "shr/data/sample_io.h"

namespace shr::app {

namespace {

template <int N>
int count_hidden(const std::optional<Visibility<N>>& v, bool external) {
  if (!v) return 0;
  const auto& flags = external ? v->externally_occluded : v->self_occluded;
  return static_cast<int>(std::count(flags.begin(), flags.end(), true));
}

std::string maps_text(const Sample& s) {
  if (!s.fp_maps && !s.nfp_maps) return "-";
  const cv::Size size = s.fp_maps ? s.fp_maps->size() : s.nfp_maps->size();
  return std::to_string(s.fp_maps ? s.fp_maps->count() : 0) + "+" +
         std::to_string(s.nfp_maps ? s.nfp_maps->count() : 0) + "@" + std::to_string(size.width) +
         "x" + std::to_string(size.height);
}

void list(const std::string& dir) {
  const std::vector<std::string> entries = list_dataset(dir);
  std::printf("%-14s %-9s %-12s %6s %6s %6s %8s %8s %7s\n", "id", "image", "maps", "yaw", "pitch",
              "roll", "FP self", "FP ext", "occl.%");
  BatchErrors errors;
  for (const std::string& path : entries) {
    Sample s;
    if (!errors.attempt(path, [&] { s = read_dataset_entry(path); })) continue;
    const auto& t = s.truth;
    char pose[32] = "     -      -      -";
    if (t && t->pose)
      std::snprintf(pose, sizeof pose, "%6.1f %6.1f %6.1f", t->pose->yaw, t->pose->pitch,
                    t->pose->roll);
    float covered = 0;
    if (t) {
      for (const Occluder& o : t->occluders) covered += o.rect.area();
    }
    const std::string image = std::to_string(s.image.cols) + "x" + std::to_string(s.image.rows);
    std::printf("%-14s %-9s %-12s %s %8d %8d %7.1f\n", s.id.c_str(), image.c_str(),
                maps_text(s).c_str(), pose, t ? count_hidden(t->fp_visibility, false) : 0,
                t ? count_hidden(t->fp_visibility, true) : 0, 100.0f * covered / s.roi.area());
  }
  std::printf("%zu samples in %s\n", entries.size(), dir.c_str());
  errors.check(entries.size(), "samples");
}

// Outside the image is legal (a cropped face), but worth a warning: most tools will clip.
int landmarks_outside(const Sample& s) {
  if (!s.truth) return 0;
  int n = 0;
  for (const Eigen::Matrix2Xf* p : {&s.truth->fps, &s.truth->nfps}) {
    for (Eigen::Index i = 0; i < p->cols(); ++i) n += !on_image(p->col(i), s.image.size());
  }
  return n;
}

void validate_dataset(const std::string& dir) {
  const std::vector<std::string> entries = list_dataset(dir);
  Progress progress("validate", static_cast<int>(entries.size()));
  BatchErrors errors;
  int warned = 0;
  for (const std::string& path : entries) {
    errors.attempt(path, [&] {
      const Sample s = read_dataset_entry(path);
      if (const int n = landmarks_outside(s)) {
        std::fprintf(stderr, "warning: %s: %d ground-truth landmarks outside the image\n",
                     path.c_str(), n);
        ++warned;
      }
    });
    progress.advance();
  }
  progress.finish();
  // What an interrupted write left: no entry names these files, so no read above met them.
  const std::vector<std::string> leftovers = torn_write_leftovers(dir);
  for (const std::string& f : leftovers)
    std::fprintf(stderr, "error: %s: left by an interrupted write (no entry names it); write the "
                 "sample again or remove the file\n", f.c_str());
  std::printf("%zu samples, %d bad, %d with warnings, %zu files left by interrupted writes\n",
              entries.size(), errors.count(), warned, leftovers.size());
  errors.check(entries.size(), "samples of " + dir);
  if (!leftovers.empty())
    throw std::runtime_error(dir + ": " + std::to_string(leftovers.size()) +
                             " files left by interrupted writes (see above)");
}

}  // namespace

void add_dataset_command(CLI::App& cli) {
  auto dir = std::make_shared<std::string>();
  CLI::App* d = cli.add_subcommand(
      "dataset", "Inspect a dataset folder (the sample format, or 300-W .pts files)");
  d->require_subcommand(1);
  CLI::App* l = d->add_subcommand("list", "One line per sample: image, maps, pose, occlusion");
  l->add_option("DIR", *dir, "Dataset folder")->required();
  l->callback([dir] { list(*dir); });
  CLI::App* v =
      d->add_subcommand("validate", "Read every sample fully; report each that is malformed");
  v->add_option("DIR", *dir, "Dataset folder")->required();
  v->callback([dir] { validate_dataset(*dir); });
}

}  // namespace shr::app
