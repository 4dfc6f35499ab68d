// shr annotations export|import: a dataset's landmarks to and from the annotation tools
// annotators use (CVAT for images 1.1 XML, labelme JSON), the tools' edits coming back as
// corrections of the entries' ground truth (corrections.h: the original kept, atomic writes).
#include <cstdio>
#include <filesystem>
#include <map>
#include <stdexcept>

#include "batch_errors.h"
#include "commands.h"
#include "shr/common/atomic_file.h"
#include "shr/data/corrections.h"
#include "shr/data/cvat_xml.h"
#include "shr/data/labelme_json.h"
#include "shr/data/review_flags.h"
#include "shr/data/sample_io.h"

namespace shr::app {

namespace {

namespace fs = std::filesystem;

struct ExportOptions {
  std::string dataset, format, out, flagged;
  bool all = false;
};

// The entries to export: every one, or those the review CSV flags (by id, the entry's name).
std::vector<std::string> exported_entries(const ExportOptions& o) {
  const std::vector<std::string> entries = list_dataset(o.dataset);
  if (o.all) return entries;
  std::map<std::string, std::string> by_id;
  for (const std::string& e : entries) by_id[fs::path(e).stem().string()] = e;
  std::vector<std::string> flagged;
  for (const auto& [id, flag] : read_review_flags(o.flagged)) {
    if (!flag.flagged) continue;
    const auto entry = by_id.find(id);
    if (entry == by_id.end())
      throw std::runtime_error(o.flagged + ": flags sample '" + id + "', which " + o.dataset + " does not hold");
    flagged.push_back(entry->second);
  }
  return flagged;
}

void warn_outside(const std::string& entry, const ImageAnnotation& a) {
  int outside = 0;
  for (const AnnotatedPoint& p : a.points) outside += !on_image(p.at, a.size);
  if (outside)
    std::fprintf(stderr, "warning: %s: %d landmarks lie outside the image; import refuses them "
                 "until they are moved onto it\n", entry.c_str(), outside);
}

void export_annotations(const ExportOptions& o) {
  const std::vector<std::string> entries = exported_entries(o);
  std::vector<ImageAnnotation> images;
  std::vector<std::string> image_files;
  BatchErrors errors;
  for (const std::string& entry : entries) {
    errors.attempt(entry, [&] {
      images.push_back(entry_annotation(entry));
      image_files.push_back(entry_image(entry));
      warn_outside(entry, images.back());
    });
  }
  if (o.format == "cvat") {
    // A missing folder is created, as for labelme's folder of files.
    if (const fs::path folder = fs::path(o.out).parent_path(); !folder.empty()) fs::create_directories(folder);
    write_file_atomically(o.out, [&](std::ostream& out) { out << cvat_xml(images); });
  } else {
    fs::create_directories(o.out);
    const std::vector<std::string> dataset = list_dataset(o.dataset);
    for (size_t i = 0; i < images.size(); ++i) {
      const std::string image_path = fs::relative(fs::absolute(image_files[i]), fs::absolute(o.out)).string();
      const fs::path file = fs::path(o.out) / fs::path(images[i].image).replace_extension(".json");
      // A sample's ID.json sits beside its ID.png: an export into the dataset must not replace it.
      for (const std::string& entry : dataset)
        if (fs::exists(file) && fs::equivalent(file, entry))
          throw std::runtime_error("--out " + o.out + ": " + file.string() + " is an entry of the dataset");
      write_file_atomically(file.string(), [&](std::ostream& out) { out << labelme_json(images[i], image_path); });
    }
  }
  std::printf("wrote %zu images (%zu landmarks each) to %s\n", images.size(),
              annotation_labels().size(), o.out.c_str());
  errors.check(entries.size(), "entries");
}

// The annotations of PATH with the file each came from: a CVAT .xml, a labelme .json, or a
// folder of labelme .json files.
std::vector<std::pair<std::string, ImageAnnotation>> read_annotations(const std::string& path) {
  std::vector<std::pair<std::string, ImageAnnotation>> out;
  if (fs::is_directory(path)) {
    std::vector<std::string> files;
    for (const auto& f : fs::directory_iterator(path))
      if (f.is_regular_file() && f.path().extension() == ".json") files.push_back(f.path().string());
    std::sort(files.begin(), files.end());
    if (files.empty()) throw std::runtime_error(path + ": holds no labelme .json files");
    for (const std::string& f : files) out.emplace_back(f, read_labelme_json(f));
  } else if (fs::path(path).extension() == ".xml") {
    for (ImageAnnotation& a : read_cvat_xml(path)) out.emplace_back(path, std::move(a));
  } else if (fs::path(path).extension() == ".json") {
    out.emplace_back(path, read_labelme_json(path));
  } else {
    throw std::runtime_error(path + ": not a CVAT .xml, a labelme .json or a folder of them");
  }
  return out;
}

void import_annotations(const std::string& path, const std::string& dataset) {
  const std::map<std::string, std::string> entries = entries_by_image(dataset);
  // Every image is checked against its entry before any entry changes.
  std::vector<std::pair<std::string, AnnotationCorrection>> corrections;
  std::map<std::string, std::string> file_of_image;  // two edits of one image: neither is applied
  for (const auto& [file, a] : read_annotations(path)) {
    const auto entry = entries.find(a.image);
    if (entry == entries.end())
      throw std::runtime_error(file + ": " + a.where + ": the image " + a.image + " is not in " + dataset);
    if (const auto [first, added] = file_of_image.emplace(a.image, file); !added)
      throw std::runtime_error(file + ": " + a.where + ": the image " + a.image + " is given twice (" + first->second +
                               " gives it too)");
    corrections.emplace_back(entry->second, annotation_correction(entry->second, a, file));
  }
  int changed = 0;
  for (const auto& [entry, c] : corrections) {
    if (!c.changed()) continue;
    save_correction(entry, c.truth);
    ++changed;
    std::printf("%s: %d landmarks moved (mean %.2f px, largest %.2f px), %d occluded flags changed\n",
                entry.c_str(), c.changes.moved, c.changes.mean_move, c.changes.largest_move,
                c.changes.toggled);
  }
  std::printf("%zu images read, %d entries corrected, %zu unchanged\n", corrections.size(), changed,
              corrections.size() - static_cast<size_t>(changed));
}

}  // namespace

void add_annotations_command(CLI::App& cli) {
  CLI::App* a = cli.add_subcommand(
      "annotations", "Hand a dataset's landmarks to annotation tools (CVAT, labelme) and take "
                     "their edits back as corrections of the ground truth");
  a->require_subcommand(1);

  auto o = std::make_shared<ExportOptions>();
  CLI::App* e = a->add_subcommand(
      "export", "Write the 19 FPs and the 19 NFPs that are no FP of each entry, named as the "
                "layouts name them, with their occluded flags: one CVAT for images 1.1 XML file, "
                "or one labelme JSON per image");
  e->add_option("DATASET", o->dataset, "Dataset folder (the sample format, or 300-W .pts files)")
      ->required();
  e->add_option("--format", o->format, "cvat or labelme")
      ->required()
      ->check(CLI::IsMember({"cvat", "labelme"}));
  e->add_option("--out", o->out, "The XML file (cvat), or the folder of JSON files (labelme)")
      ->required();
  CLI::Option* flagged = e->add_option(
      "--flagged", o->flagged, "A review CSV (shr-studio --review): only the samples it flags");
  CLI::Option* all = e->add_flag("--all", o->all, "Every entry (each needs ground truth); one of --all and --flagged is required");
  flagged->excludes(all);
  e->callback([o] {
    if (!o->all && o->flagged.empty()) throw CLI::RequiredError("--flagged or --all");
    export_annotations(*o);
  });

  auto path = std::make_shared<std::string>(), dataset = std::make_shared<std::string>();
  CLI::App* i = a->add_subcommand(
      "import", "Apply each image's points as a correction of its entry (the original kept "
                "beside it as NAME.orig.EXT), printing what moved; nothing changes when any "
                "image is malformed or not in the dataset");
  i->add_option("PATH", *path, "A CVAT .xml, a labelme .json, or a folder of labelme .json files")
      ->required();
  i->add_option("DATASET", *dataset, "The dataset folder the images are of")->required();
  i->callback([path, dataset] { import_annotations(*path, *dataset); });
}

}  // namespace shr::app
