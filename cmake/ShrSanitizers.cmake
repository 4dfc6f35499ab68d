# The checking builds (scripts/sanitize.sh, scripts/fuzz.sh). One clang build folder with both
# options on serves the sanitized test run and the fuzz targets, since CI can afford only one
# build beyond the normal one.
#   SHR_SANITIZE: AddressSanitizer + UndefinedBehaviorSanitizer on every target; an UBSan
#                 report aborts, so that it fails the test that hit it.
#   SHR_FUZZ:     libFuzzer targets, one per reader (tests/fuzz/); every library carries the
#                 coverage instrumentation libFuzzer steers by (its callbacks come from the
#                 sanitizer runtime in the executables that do not link libFuzzer).
option(SHR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SHR_FUZZ "Build the libFuzzer targets in tests/fuzz (clang, with SHR_SANITIZE)" OFF)

if(SHR_SANITIZE)
  set(shr_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  add_compile_options(${shr_sanitizers} -fno-omit-frame-pointer)
  add_link_options(${shr_sanitizers})
endif()

if(SHR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SHR_FUZZ needs clang (libFuzzer), but the C++ compiler is "
                        "${CMAKE_CXX_COMPILER_ID}: configure with CC=clang-14 CXX=clang++-14")
  endif()
  if(NOT SHR_SANITIZE)
    message(FATAL_ERROR "SHR_FUZZ needs SHR_SANITIZE=ON: the fuzz targets find what the "
                        "sanitizers report, and the sanitizer runtime provides the coverage "
                        "callbacks of the executables that do not link libFuzzer")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link)
endif()
