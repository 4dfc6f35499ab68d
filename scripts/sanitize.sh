#!/usr/bin/env bash
# The sanitized build and test run: configures and builds ./build-sanitize with clang,
# AddressSanitizer + UndefinedBehaviorSanitizer (SHR_SANITIZE) and the fuzz targets (SHR_FUZZ;
# one build folder serves both, scripts/fuzz.sh runs them), then runs the suite there. Any
# sanitizer report fails the test that made it.
#   scripts/sanitize.sh [--build-only [NINJA_TARGET...]] [-- CTEST_ARG...]
set -euo pipefail
cd "$(dirname "$0")/.."
build=${SHR_SANITIZE_BUILD:-build-sanitize}
build_only=0 targets=() ctest_args=()
if [[ ${1:-} == --build-only ]]; then build_only=1; shift; fi
while (($#)); do
  if [[ $1 == -- ]]; then shift; ctest_args=("$@"); break; fi
  targets+=("$1"); shift
done

source scripts/ccache_launcher.sh
CC=${CC:-clang-14} CXX=${CXX:-clang++-14} cmake -S . -B "$build" -G Ninja \
  -DCMAKE_BUILD_TYPE=RelWithDebInfo -DSHR_NATIVE=OFF -DSHR_SANITIZE=ON -DSHR_FUZZ=ON \
  "${launcher[@]}" >/dev/null
cmake --build "$build" ${targets[@]+--target "${targets[@]}"}
((build_only)) && exit 0

# halt_on_error: the first report ends the test (and fails it); the leaks suppressed are Mesa's
# EGL driver's and PLplot's cairo driver's (tests/sanitizers/lsan.supp names them and says why;
# print_suppressions=0, since tests check that a command prints nothing).
# intercept_tls_get_addr=0: the runtime of clang 14 (up to LLVM 16) takes some of the dynamic TLS
# blocks libtorch allocates for a glibc 2.19 header and reads two words before them, so that
# LeakSanitizer's tracer dies with "Tracer caught signal 11" at exit (no leak is reported).
export ASAN_OPTIONS=${ASAN_OPTIONS:-halt_on_error=1:abort_on_error=0:detect_leaks=1:print_stacktrace=1:intercept_tls_get_addr=0}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}
export LSAN_OPTIONS=${LSAN_OPTIONS:-suppressions=$PWD/tests/sanitizers/lsan.supp:print_suppressions=0}
# Mesa's driver, kept loaded past eglTerminate so that LeakSanitizer sees its memory is still
# referenced (lsan.supp says why).
mesa_driver=/usr/lib/x86_64-linux-gnu/dri/swrast_dri.so
if [[ -f $mesa_driver ]]; then export LD_PRELOAD=$mesa_driver${LD_PRELOAD:+:$LD_PRELOAD}; fi
ctest --test-dir "$build" --output-on-failure -j "$(nproc)" ${ctest_args[@]+"${ctest_args[@]}"}
