// What the command line or a session asked the viewer to show first (--sample, --move,
// --map-index), checked against the sources' samples and the loaded sample: only then are the
// moves of its registration and the count of its maps known. A request out of range is an
// error naming the flag, the value and the valid range; it is never quietly clamped.
#pragma once

#include <limits>
#include <string>

#include "shr/ui/scene.h"
#include "shr/ui/view_state.h"

namespace shr::ui {

// --move best: past every move, the best one (whichever that is, and however many there are).
inline constexpr int kMoveBest = std::numeric_limits<int>::max();

// The first request of `asked` out of range, as one line; empty when all are in range.
// `loaded` is the sample asked for (its moves and maps are what --move and --map-index count).
std::string out_of_range_request(const ViewState& asked, int samples, const Scene& loaded);

}  // namespace shr::ui
