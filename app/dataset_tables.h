// The tables `shr register` prints of a dataset, by occlusion level (scores and NRME, the
// landmarks' NME, with --per-fp each FP's visibility), from its samples' figures: the same
// for one run and for the merge of its shards (`shr merge`).
#pragma once

#include <string>
#include <vector>

#include "shr/evaluation/shard_result.h"

namespace shr::app {

// Throws std::runtime_error saying how many samples could not be registered, if any.
void check_all_registered(const std::vector<ShardSample>& samples);

// `crop`: the networks' crop rule the samples were registered with: "truth", or the face
// detector's name (DetectorOptions::crop and face_detector).
void print_dataset_tables(const std::vector<ShardSample>& samples, const std::vector<std::string>& policies,
                          const std::string& crop, bool per_fp);

}  // namespace shr::app
