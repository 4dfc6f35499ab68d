#!/usr/bin/env bash
# The sanitized build and test run: configures and builds ./build-sanitize with clang,
# AddressSanitizer + UndefinedBehaviorSanitizer (SHR_SANITIZE) and the fuzz targets (SHR_FUZZ;
# one build folder serves both, scripts/fuzz.sh runs them), then runs the suite there. Any
# sanitizer report fails the test that made it.
#   scripts/sanitize.sh [--build-only [NINJA_TARGET...]] [-- CTEST_ARG...]
set -euo pipefail
cd "$(dirname "$0")/.."
build=build-sanitize   # CMakePresets.json's asan
build_only=0 targets=() ctest_args=()
if [[ ${1:-} == --build-only ]]; then build_only=1; shift; fi
while (($#)); do
  if [[ $1 == -- ]]; then shift; ctest_args=("$@"); break; fi
  targets+=("$1"); shift
done

cmake --preset asan >/dev/null
cmake --build "$build" ${targets[@]+--target "${targets[@]}"}
((build_only)) && exit 0

# The test preset asan sets the sanitizers' options (CMakePresets.json):
# halt_on_error: the first report ends the test (and fails it); the leaks suppressed are Mesa's
# EGL driver's and PLplot's cairo driver's (tests/sanitizers/lsan.supp names them and says why;
# print_suppressions=0, since tests check that a command prints nothing).
# intercept_tls_get_addr=0: the runtime of clang 14 (up to LLVM 16) takes some of the dynamic TLS
# blocks libtorch allocates for a glibc 2.19 header and reads two words before them, so that
# LeakSanitizer's tracer dies with "Tracer caught signal 11" at exit (no leak is reported).
# LD_PRELOAD of Mesa's driver keeps it loaded past eglTerminate, so that LeakSanitizer sees its
# memory is still referenced (lsan.supp says why).
ctest --preset asan -j "$(nproc)" ${ctest_args[@]+"${ctest_args[@]}"}
