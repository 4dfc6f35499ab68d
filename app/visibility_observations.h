// A shard's visibility observations (shr train-visibility DATA --shard I/N --observations
// FILE), and their merge into what one run over the whole data observes (--merge FILE...).
//
// FILE is JSON (format "shr-visibility-observations"): the shard, the listing's size, the
// datasets and registration settings, the build, the command, and the name of an .npy beside
// it holding one row per FP map: place in the listing, fp, occluded (0/1), nme, replaced, f1,
// then f2 for each t2 candidate (float32; a place is exact below 2^24 entries).
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "shr/common/shard.h"
#include "shr/registration/visibility.h"

namespace shr::app {

struct ObservedSample {
  int place = 0;  // in the listing of the datasets, one after the other
  std::vector<VisibilityObservation> observations;
};

struct ObservationShard {
  Shard shard;
  int entries = 0;        // in the whole listing
  nlohmann::json run;     // the datasets, the registration settings, the build: the same in every shard
  std::vector<ObservedSample> samples;
};

// Writes FILE and FILE's .npy (FILE with .npy for .json). Throws std::runtime_error naming
// what cannot be written.
void write_observation_shard(const std::string& file, const ObservationShard& shard);

// The samples of every shard of one run, in the listing's order. Throws std::runtime_error
// naming the file: not such a file, a shard of another run, a shard missing or given twice.
std::vector<ObservedSample> merge_observation_shards(const std::vector<std::string>& files);

}  // namespace shr::app
