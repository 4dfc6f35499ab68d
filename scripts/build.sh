#!/usr/bin/env bash
# Configures and builds SHR Studio into ./build (Ninja, RelWithDebInfo at -O3), for this
# machine's instruction set (SHR_NATIVE=OFF scripts/build.sh: portable binaries).
set -euo pipefail
cd "$(dirname "$0")/.."
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE="${SHR_BUILD_TYPE:-RelWithDebInfo}" \
  -DSHR_NATIVE="${SHR_NATIVE:-ON}" >/dev/null
cmake --build build
