// The sample format on disk. A dataset is one folder; each sample is an entry of files that
// share its id:
//   ID.json      everything but pixels (format "shr-sample", version kSampleFormatVersion):
//                image size, ROI, map files and their map-to-image transform, ground truth,
//                provenance
//   ID.png       the image (or ID.jpg; the JSON names it)
//   ID.fp.npy    H_a as float32 [19, H, W]  (optional)
//   ID.nfp.npy   H_b as float32 [21, H, W]  (optional)
// A folder of 300-W files (NAME.pts beside NAME.jpg) is read as a dataset too.
// Every reader throws std::runtime_error naming the file and the field that is wrong.
// The files an entry names resolve inside its folder: an absolute path or one with ".." is
// refused (a dataset from elsewhere is untrusted) unless the environment variable
// SHR_ALLOW_OUTSIDE_PATHS is 1.
#pragma once

#include <string>
#include <vector>

#include "shr/data/sample.h"

namespace shr {

inline constexpr int kSampleFormatVersion = 1;
inline constexpr char kAllowOutsidePaths[] = "SHR_ALLOW_OUTSIDE_PATHS";

// Writes the sample's entry into `dir` (which must exist); returns the JSON's path. Each file
// is written atomically and the JSON last, after removing an old one: a writer killed
// part-way leaves no entry, and files that dataset_folder.h finds, never a mixed one.
std::string write_sample(const std::string& dir, const Sample& sample);

// Replaces the ground truth in an entry's JSON document (atomically), leaving the rest of it
// and the files it names as they are; throws naming the file when it is no sample.
void write_sample_truth(const std::string& json_path, const GroundTruth& truth);

// Whether a reader decodes an entry's image. Registering a sample that has its maps never
// looks at its pixels: Skipped leaves Sample::image empty (the file must still exist), which
// spares a batch registration the PNG decode (7 % of its time, measured).
enum class ImagePixels { Decoded, Skipped };

// Reads one entry from its JSON document (and the files it names).
Sample read_sample(const std::string& json_path, ImagePixels pixels = ImagePixels::Decoded);

// The entries of a dataset folder, sorted: the JSON documents whose "format" is "shr-sample"
// (and any .json that is not valid JSON, so that reading it reports why), else the .pts
// files; never the originals that corrections keep (corrections.h). Throws when the folder
// does not exist or holds neither.
std::vector<std::string> list_dataset(const std::string& dir);

// Reads an entry listed by list_dataset (a .json or a .pts path; a .pts entry, which has no
// maps, always decodes its image).
Sample read_dataset_entry(const std::string& path, ImagePixels pixels = ImagePixels::Decoded);

// The id of an entry (list_dataset's) without reading its maps or pixels: its JSON's "id", the
// name of a .pts without its extension (as the readers give it). Throws as the readers do.
std::string entry_id(const std::string& path);

// The image file an entry (list_dataset's) reads its pixels from, without reading them: the
// file its JSON names, or the photo beside a .pts. Throws as the readers do.
std::string entry_image(const std::string& path);

}  // namespace shr
