find_package(GTest REQUIRED)
include(GoogleTest)

set(SHR_TEST_OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-output)
file(MAKE_DIRECTORY ${SHR_TEST_OUTPUT_DIR})
set(shr_test_definitions
  SHR_TEST_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SHR_TEST_OUTPUT_DIR="${SHR_TEST_OUTPUT_DIR}"
  SHR_TEST_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

# Core: no GL, no ImGui.
add_executable(shr_core_tests
  contour_test.cpp
  face_model_test.cpp
  bfm2009_loader_test.cpp
  bfm2017_loader_test.cpp
  landmark_layout_test.cpp
  mediapipe_face_test.cpp
  mesh_loader_test.cpp
  projected_model_test.cpp
  software_renderer_test.cpp
  weak_perspective_test.cpp
)
target_compile_definitions(shr_core_tests PRIVATE ${shr_test_definitions})
target_include_directories(shr_core_tests PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(shr_core_tests PRIVATE shr_core GTest::gtest_main ${HDF5_C_LIBRARIES}
                      PkgConfig::MATIO nlohmann_json::nlohmann_json)
gtest_discover_tests(shr_core_tests DISCOVERY_TIMEOUT 60)

# UI: headless EGL rendering and golden images.
add_executable(shr_ui_tests headless_render_test.cpp)
target_compile_definitions(shr_ui_tests PRIVATE ${shr_test_definitions})
target_link_libraries(shr_ui_tests PRIVATE shr_ui shr_core GTest::gtest_main)
gtest_discover_tests(shr_ui_tests DISCOVERY_TIMEOUT 60)

# The executables as a user runs them.
add_test(NAME cli.studio_renders_without_display
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:shr-studio>
                 --render-to ${SHR_TEST_OUTPUT_DIR}/cli_render.png --width 320 --height 240)
set_tests_properties(cli.studio_renders_without_display PROPERTIES
                     PASS_REGULAR_EXPRESSION "wrote .*cli_render.png \\(320x240\\)")
add_test(NAME cli.studio_window_without_display_says_so
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
                 $<TARGET_FILE:shr-studio>)
set_tests_properties(cli.studio_window_without_display_says_so PROPERTIES
                     PASS_REGULAR_EXPRESSION "cannot open a window.*--render-to")
add_test(NAME cli.missing_model_is_one_clear_line
         COMMAND $<TARGET_FILE:shr> model-info --model /nonexistent/face.h5)
set_tests_properties(cli.missing_model_is_one_clear_line PROPERTIES
                     PASS_REGULAR_EXPRESSION "^shr: /nonexistent/face.h5: no such file\n$")
add_test(NAME cli.help_lists_commands COMMAND $<TARGET_FILE:shr> --help)
set_tests_properties(cli.help_lists_commands PROPERTIES
                     PASS_REGULAR_EXPRESSION "model-info.*render-sample")
