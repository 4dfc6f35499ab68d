#!/usr/bin/env bash
# Set up, build, and run the whole test suite (GoogleTest through CTest); then every fuzz
# target (tests/fuzz/, one per reader, built with ASan + UBSan by clang) for SHR_FUZZ_SECONDS
# each (default 30). SHR_FUZZ_SECONDS=0 stops after the suite.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [[ ${SHR_FUZZ_SECONDS:-30} == 0 ]]; then exit 0; fi
scripts/fuzz.sh "${SHR_FUZZ_SECONDS:-30}"
