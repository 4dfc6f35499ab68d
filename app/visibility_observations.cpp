#include "visibility_observations.h"

#include <algorithm>
#include <filesystem>
#include <stdexcept>

#include "command_line.h"
#include "shr/common/json_file.h"
#include "shr/data/npy.h"

namespace shr::app {

namespace {

namespace fs = std::filesystem;

constexpr const char* kFormat = "shr-visibility-observations";
constexpr size_t kColumns = 6 + kVisibilityT2Steps;
constexpr int kMaxExactPlace = 1 << 24;

fs::path npy_beside(const std::string& file) { return fs::path(file).replace_extension(".npy"); }

struct ReadShard {
  ObservationShard shard;
  std::string file;
};

ReadShard read_shard(const std::string& file) {
  const JsonDocument doc = read_json_file(file, "visibility observations");
  const JsonValue root = doc.root();
  check_format(root, kFormat, 1);
  ReadShard r;
  r.file = file;
  try {
    r.shard.shard = parse_shard(root.at("shard").text());
  } catch (const std::invalid_argument& e) {
    root.at("shard").fail(e.what());
  }
  r.shard.entries = root.at("entries").integer(0, kMaxExactPlace);
  r.shard.run = root.at("run").raw();
  const std::string name = root.at("observations").text();
  if (fs::path(name).filename() != name) root.at("observations").fail("names a file outside its folder");
  const NpyArray rows = read_npy((fs::path(file).parent_path() / name).string());
  if (rows.shape.size() != 2 || rows.shape[1] != kColumns)
    throw std::runtime_error(name + ": not rows of " + std::to_string(kColumns) + " columns");
  for (size_t i = 0; i < rows.shape[0]; ++i) {
    const float* row = rows.data.data() + i * kColumns;
    const int place = static_cast<int>(row[0]), fp = static_cast<int>(row[1]);
    if (row[0] != place || place < 0 || place >= r.shard.entries || row[1] != fp || fp < 0 || fp >= kNumFPs)
      throw std::runtime_error(name + ": row " + std::to_string(i) + " has no valid place and FP");
    if (r.shard.samples.empty() || r.shard.samples.back().place != place) r.shard.samples.push_back({place, {}});
    VisibilityObservation o;
    o.fp = fp, o.occluded = row[2] != 0, o.nme = row[3], o.replaced = row[4], o.f1 = row[5];
    std::copy(row + 6, row + kColumns, o.f2.begin());
    r.shard.samples.back().observations.push_back(o);
  }
  return r;
}

}  // namespace

void write_observation_shard(const std::string& file, const ObservationShard& s) {
  if (s.entries >= kMaxExactPlace)
    throw std::runtime_error("visibility observations: more than 2^24 entries in one listing");
  NpyArray rows;
  for (const ObservedSample& sample : s.samples)
    for (const VisibilityObservation& o : sample.observations) {
      rows.data.insert(rows.data.end(), {static_cast<float>(sample.place), static_cast<float>(o.fp),
                                         o.occluded ? 1.0f : 0.0f, o.nme, o.replaced, o.f1});
      rows.data.insert(rows.data.end(), o.f2.begin(), o.f2.end());
    }
  rows.shape = {rows.data.size() / kColumns, kColumns};
  const fs::path npy = npy_beside(file);
  write_npy(npy.string(), rows);
  const nlohmann::json doc = {{"format", kFormat},
                              {"version", 1},
                              {"shard", shard_text(s.shard)},
                              {"entries", s.entries},
                              {"run", s.run},
                              {"samples", s.samples.size()},
                              {"observations", npy.filename().string()},
                              {"command", command_line()}};
  write_json_file(file, doc, 1);
}

std::vector<ObservedSample> merge_observation_shards(const std::vector<std::string>& files) {
  std::vector<ReadShard> shards;
  for (const std::string& f : files) shards.push_back(read_shard(f));
  const ReadShard& first = shards.front();
  const int count = first.shard.shard.count;
  std::vector<const ReadShard*> by_index(count, nullptr);
  for (const ReadShard& r : shards) {
    if (r.shard.shard.count != count || r.shard.entries != first.shard.entries || r.shard.run != first.shard.run)
      throw std::runtime_error(r.file + ": not a shard of the run of " + first.file +
                               " (another shard count, listing, setting or build)");
    const ReadShard*& slot = by_index[r.shard.shard.index];
    if (slot) throw std::runtime_error(r.file + ": shard " + shard_text(r.shard.shard) + " again (" + slot->file + " is it too)");
    slot = &r;
  }
  for (int i = 0; i < count; ++i)
    if (!by_index[i])
      throw std::runtime_error("shard " + shard_text({i, count}) + " is missing (" +
                               std::to_string(files.size()) + " of the " + std::to_string(count) +
                               " shards of " + first.file + "'s run given)");
  std::vector<ObservedSample> all;
  for (const ReadShard& r : shards) all.insert(all.end(), r.shard.samples.begin(), r.shard.samples.end());
  std::sort(all.begin(), all.end(), [](const ObservedSample& a, const ObservedSample& b) { return a.place < b.place; });
  return all;
}

}  // namespace shr::app
