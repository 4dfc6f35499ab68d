// The result of one shard of a dataset run (`shr register DATA --shard I/N --json FILE`), and
// the merge of a run's shards (`shr merge`) into what one run over the whole dataset gives:
// the same tables, the same rows in the same order.
//
// {"format": "shr-shard", "version": 1,
//  "shard": "I/N",
//  "metadata": [["tool", "..."], ...],     what made it (results.h's Metadata), in order
//  "policies": ["network", ...],           the +SHR columns
//  "crop": "yunet",                        the networks' crop rule: "truth", or the face detector
//  "listing": {"entries": E, "hash": H},   the dataset's entries (every shard's) and the
//                                          FNV-1a of their file names, 16 hex digits
//  "samples": [                            the shard's entries, in the listing's order
//    {"entry": K, "error": "..."},         K: the entry's place in the listing; not registered
//    {"entry": K, "not_found": OCCLUSION}, the face detector found no face (counted at its level)
//    {"entry": K, "figures": {"occlusion", "score": [...], "error": [... or null],
//     "fallback", "visibility": null or 19 x [tp, fp, fn, tn],
//     "landmarks": null or {"fp_net": [19], "dlib": [] or [19], "dlib_on_detector": [] or [19],
//                           "shr": [[19], ...],
//                           "occluded": [19 booleans], "box_from", "crop_from_truth",
//                           "dlib_missed"},
//     "rows": [results.h's rows, every field, numbers exact]}}]}
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "shr/common/shard.h"
#include "shr/evaluation/results.h"
#include "shr/evaluation/sample_figures.h"

namespace shr {

// An entry of the listing: its figures, or why it could not be registered.
struct ShardSample {
  int entry = 0;
  std::optional<SampleFigures> figures;
  std::string error;
  std::optional<float> not_found;  // the face detector found no face: the face's occluded share
};

struct ShardResult {
  Shard shard;
  Metadata metadata;
  std::vector<std::string> policies;
  std::string crop;
  int entries = 0;
  std::string listing_hash;
  std::vector<ShardSample> samples;
};

// results.h's rows of the registered samples, in the order given.
std::vector<ResultRow> sample_rows(const std::vector<ShardSample>& samples);

// The FNV-1a of a listing's file names (not their folder), in its order.
std::string listing_hash(const std::vector<std::string>& entries);

std::string shard_result_json(const ShardResult& result);
// Throws std::runtime_error naming `file` and the field that is missing or malformed.
ShardResult parse_shard_result(const std::string& text, const std::string& file);
ShardResult read_shard_result(const std::string& file);

// The samples of every shard of one run, in the listing's order, and what the shards share
// (the metadata, the command each ran aside). Throws std::runtime_error naming the file and
// what differs when the shards are not each shard of one run exactly once (another count,
// a shard missing or given twice, another setting, policy, crop rule or listing).
struct MergedShards {
  Metadata metadata;  // the first shard's (its "command" is that shard's)
  std::vector<std::string> policies;
  std::string crop;
  std::vector<ShardSample> samples;
};
MergedShards merge_shards(const std::vector<ShardResult>& shards, const std::vector<std::string>& files);

}  // namespace shr
