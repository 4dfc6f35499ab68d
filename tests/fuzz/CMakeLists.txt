# libFuzzer targets, one per reader, each NAME_fuzz.cpp (scripts/fuzz.sh runs them over a copy
# of corpus/NAME; README.md says how those seeds were made).
set(shr_fuzz_core_targets npy pts sample trace policy detector detector_model visibility
                          references sidecar obj h5 mat review cvat labelme)
set(shr_fuzz_ui_targets session)  # the viewer's readers (no GL context needed)
foreach(target ${shr_fuzz_core_targets} ${shr_fuzz_ui_targets})
  add_executable(${target}_fuzz ${target}_fuzz.cpp)
  target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  # ../test_support.h (the model loaders' targets take its sidecar) needs GTest and these.
  target_compile_definitions(${target}_fuzz PRIVATE ${shr_test_definitions})
  target_link_libraries(${target}_fuzz PRIVATE shr_core GTest::gtest)
  # fuzz.NAME: every seed (and every input a fuzz run found, crash-*) read once, so that the
  # sanitized test run checks them all.
  file(GLOB seeds CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target}/*)
  add_test(NAME fuzz.${target} COMMAND ${target}_fuzz ${seeds})
endforeach()
foreach(target ${shr_fuzz_ui_targets})
  target_link_libraries(${target}_fuzz PRIVATE shr_ui)
endforeach()
# The targets, for scripts/fuzz.sh.
list(TRANSFORM shr_fuzz_core_targets APPEND _fuzz OUTPUT_VARIABLE core_names)
list(TRANSFORM shr_fuzz_ui_targets APPEND _fuzz OUTPUT_VARIABLE ui_names)
add_custom_target(fuzz_targets DEPENDS ${core_names} ${ui_names})
