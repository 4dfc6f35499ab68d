// Where the shipped assets are (landmark tables, trained networks, visibility models).
#pragma once

#include <string>

namespace shr {

// The asset folder, the first of: $SHR_ASSET_DIR; the installed layout beside the executable
// (BIN/../share/shr-studio/assets, so that a moved install keeps its defaults); the source
// tree's assets/ the build was made from; the configured install prefix's (a program of
// another project that links the installed libraries). The last one is returned when none
// exists, so that an error names where the assets were expected.
std::string asset_dir();

// The executable's folder (/proc/self/exe), or "" when it cannot be read.
std::string executable_dir();

}  // namespace shr
