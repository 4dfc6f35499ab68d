#!/usr/bin/env bash
# Configures and builds SHR Studio into ./build (CMakePresets.json's dev: Ninja, RelWithDebInfo
# at -O3, for this machine's instruction set; SHR_NATIVE=OFF scripts/build.sh: portable
# binaries), through ccache when it is installed (scripts/setup.sh installs it).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --preset dev -DCMAKE_BUILD_TYPE="${SHR_BUILD_TYPE:-RelWithDebInfo}" \
  -DSHR_NATIVE="${SHR_NATIVE:-ON}" >/dev/null
cmake --build build
