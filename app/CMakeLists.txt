# The executables: shr-studio (viewer, or headless --render-to) and shr (command line).
# What the executables and the torch plugin share of the command line: its record, progress
# bars, the detector input and the training log.
add_library(shr_app STATIC command_line.cpp detector_input.cpp progress.cpp training_log.cpp)
target_link_libraries(shr_app PUBLIC shr_core CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(shr_app PRIVATE -Wall -Wextra)

# The torch plugin, libshr_torch.so beside the executables: libtorch, the runtime the networks
# run on, and the commands that train (learning.h). Only its entry points are exported.
add_library(shr_torch MODULE torch_plugin.cpp train_detector_run.cpp train_policy_run.cpp
                             choose_feature_layer_run.cpp)
target_link_libraries(shr_torch PRIVATE shr_app shr_learn shr_core nlohmann_json::nlohmann_json)
target_compile_options(shr_torch PRIVATE -Wall -Wextra)
target_link_options(shr_torch PRIVATE -Wl,--exclude-libs,ALL)
# The sanitizer runtime is in the executable that loads the plugin, so that a sanitized plugin
# has undefined symbols by design.
if(NOT SHR_SANITIZE)
  target_link_options(shr_torch PRIVATE -Wl,--no-undefined)
endif()
set_target_properties(shr_torch PROPERTIES CXX_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${SHR_PLUGIN_DIR})

add_executable(shr-studio shr_studio_main.cpp)
target_link_libraries(shr-studio PRIVATE shr_app shr_ui shr_dlib shr_core CLI11::CLI11)
target_compile_options(shr-studio PRIVATE -Wall -Wextra)
add_dependencies(shr-studio shr_torch)

add_executable(shr
  shr_main.cpp
  ablation_command.cpp
  annotations_command.cpp
  bench_command.cpp
  build_reference_command.cpp
  dataset_command.cpp
  maps_command.cpp
  measure_boxes_command.cpp
  occlude_command.cpp
  reconstruct_command.cpp
  learning.cpp
  model_info_command.cpp
  readme_section.cpp
  registration_runs.cpp
  register_command.cpp
  registration_export.cpp
  report_command.cpp
  result_files.cpp
  run_metadata.cpp
  synth_command.cpp
  train_detector_command.cpp
  train_policy_command.cpp
  train_visibility_command.cpp
  tune_lambda_command.cpp
)
target_link_libraries(shr PRIVATE shr_app shr_dlib shr_core shr_report shr_json CLI11::CLI11 nlohmann_json::nlohmann_json
                          Threads::Threads)
# learn's headers for the training commands' settings (learning.h); its code is in the plugin.
target_include_directories(shr PRIVATE ${PROJECT_SOURCE_DIR}/core/learn/include)
target_compile_options(shr PRIVATE -Wall -Wextra)
add_dependencies(shr shr_torch)
