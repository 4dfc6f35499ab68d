#include "shr/ui/view_request.h"

namespace shr::ui {

namespace {

std::string range_error(const char* flag, long long value, const std::string& range) {
  return std::string(flag) + " " + std::to_string(value) + " is out of range: " + range;
}

// The maps --map-index chooses among (null for a layer that shows them all, or none).
const std::optional<ConfidenceMaps>* indexed_maps(const Sample& s, MapLayer layer) {
  if (layer == MapLayer::Fp) return &s.fp_maps;
  if (layer == MapLayer::Nfp) return &s.nfp_maps;
  return nullptr;
}

}  // namespace

std::string out_of_range_request(const ViewState& asked, int samples, const Scene& loaded) {
  const Navigation& nav = asked.nav;
  if (nav.sample_index < 0 || nav.sample_index >= samples) {
    return range_error("--sample", nav.sample_index,
                       "there are " + std::to_string(samples) + " samples, 0 to " +
                           std::to_string(samples - 1));
  }
  if (loaded.registration && nav.move != kMoveBest) {
    const int moves = static_cast<int>(loaded.registration->trace.moves.size());
    // --move counts from 1; 0 and the reference hypotheses are below.
    if (nav.move < kMoveFpAll || nav.move >= moves) {
      return range_error("--move", static_cast<long long>(nav.move) + 1,
                         "this registration has moves 1 to " + std::to_string(moves) +
                             " (or initial, best, fp-all, fp-vis)");
    }
  }
  const Layers& layers = asked.layers;
  if (const auto* maps = indexed_maps(loaded.sample, layers.map); maps && *maps) {
    const int count = (*maps)->count();
    if (layers.map_index < 0 || layers.map_index >= count) {
      return range_error("--map-index", layers.map_index,
                         std::string(layers.map == MapLayer::Fp ? "H_a" : "H_b") + " has " +
                             std::to_string(count) + " maps, 0 to " + std::to_string(count - 1));
    }
  }
  return {};
}

}  // namespace shr::ui
