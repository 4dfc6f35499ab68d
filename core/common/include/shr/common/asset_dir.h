// Where the shipped assets are (landmark tables, trained networks, visibility models).
#pragma once

#include <string>

namespace shr {

// The asset folder: $SHR_ASSET_DIR, else the source tree's assets/ (set at build time).
std::string asset_dir();

}  // namespace shr
