#!/usr/bin/env bash
# Set up, build, and run the whole test suite (GoogleTest through CTest); then the same suite
# built by clang with AddressSanitizer + UndefinedBehaviorSanitizer (scripts/sanitize.sh, in
# ./build-sanitize); then every fuzz target (tests/fuzz/, one per reader, in that build) for
# SHR_FUZZ_SECONDS each (default 30). SHR_SANITIZE_TESTS=0 leaves out the sanitized suite,
# SHR_FUZZ_SECONDS=0 the fuzz targets.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
ctest --test-dir build --output-on-failure -j "$(nproc)"
if [[ ${SHR_SANITIZE_TESTS:-1} != 0 ]]; then scripts/sanitize.sh; fi
if [[ ${SHR_FUZZ_SECONDS:-30} == 0 ]]; then exit 0; fi
scripts/fuzz.sh "${SHR_FUZZ_SECONDS:-30}"
