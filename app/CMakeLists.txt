# The executables: shr-studio (viewer, or headless --render-to) and shr (command line).
# What both executables share of the command line: its record and the detector input.
add_library(shr_app STATIC command_line.cpp detector_input.cpp)
target_link_libraries(shr_app PUBLIC shr_learn shr_core CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(shr_app PRIVATE -Wall -Wextra)

add_executable(shr-studio shr_studio_main.cpp)
target_link_libraries(shr-studio PRIVATE shr_app shr_ui shr_learn shr_dlib shr_core CLI11::CLI11)
target_compile_options(shr-studio PRIVATE -Wall -Wextra)

add_executable(shr
  shr_main.cpp
  ablation_command.cpp
  bench_command.cpp
  build_reference_command.cpp
  dataset_command.cpp
  maps_command.cpp
  measure_boxes_command.cpp
  occlude_command.cpp
  reconstruct_command.cpp
  model_info_command.cpp
  progress.cpp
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
target_link_libraries(shr PRIVATE shr_app shr_learn shr_dlib shr_core shr_report shr_json CLI11::CLI11 nlohmann_json::nlohmann_json
                          Threads::Threads)
target_compile_options(shr PRIVATE -Wall -Wextra)
