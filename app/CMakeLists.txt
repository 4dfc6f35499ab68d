# The executables: shr-studio (viewer, or headless --render-to) and shr (command line).
# What the executables and the torch plugin share of the command line: its record, progress
# bars, the detector input and the training log.
add_library(shr_app STATIC command_line.cpp detector_input.cpp progress.cpp training_log.cpp)
target_link_libraries(shr_app PUBLIC shr_core shr_dlib CLI11::CLI11 PRIVATE nlohmann_json::nlohmann_json)
target_compile_options(shr_app PRIVATE -Wall -Wextra)

if(SHR_WITH_TORCH)
  # The torch plugin, libshr_torch.so beside the executables: libtorch, the runtime the networks
  # run on, and the commands that train (learning.h). Only its entry points are exported.
  add_library(shr_torch MODULE torch_plugin.cpp train_detector_run.cpp train_policy_run.cpp
                               choose_feature_layer_run.cpp distributed_settings.cpp)
  target_link_libraries(shr_torch PRIVATE shr_app shr_learn shr_core nlohmann_json::nlohmann_json)
  target_compile_options(shr_torch PRIVATE -Wall -Wextra)
  target_link_options(shr_torch PRIVATE -Wl,--exclude-libs,ALL)
  # The sanitizer runtime is in the executable that loads the plugin, so that a sanitized plugin
  # has undefined symbols by design.
  if(NOT SHR_SANITIZE)
    target_link_options(shr_torch PRIVATE -Wl,--no-undefined)
  endif()
  set_target_properties(shr_torch PROPERTIES CXX_VISIBILITY_PRESET hidden LIBRARY_OUTPUT_DIRECTORY ${SHR_PLUGIN_DIR})
  install(TARGETS shr_torch LIBRARY DESTINATION ${SHR_INSTALL_PLUGIN_DIR})
endif()

if(SHR_BUILD_VIEWER)
  add_executable(shr-studio shr_studio_main.cpp environment.cpp)
  target_link_libraries(shr-studio PRIVATE shr_app shr_ui shr_dlib shr_core CLI11::CLI11)
  target_compile_options(shr-studio PRIVATE -Wall -Wextra)
  if(SHR_WITH_TORCH)
    add_dependencies(shr-studio shr_torch)
  endif()
  install(TARGETS shr-studio)
endif()

add_executable(shr
  shr_main.cpp
  environment.cpp
  ablation_command.cpp
  annotations_command.cpp
  bench_command.cpp
  build_reference_command.cpp
  dataset_command.cpp
  dataset_tables.cpp
  distributed_options.cpp
  maps_command.cpp
  measure_boxes_command.cpp
  merge_command.cpp
  occlude_command.cpp
  output_folder.cpp
  reconstruct_command.cpp
  launch_command.cpp
  learning.cpp
  model_info_command.cpp
  readme_section.cpp
  registration_runs.cpp
  register_command.cpp
  registration_export.cpp
  report_command.cpp
  result_files.cpp
  run_metadata.cpp
  shard_option.cpp
  synth_command.cpp
  train_detector_command.cpp
  train_policy_command.cpp
  train_visibility_command.cpp
  visibility_observations.cpp
  tune_lambda_command.cpp
)
target_link_libraries(shr PRIVATE shr_app shr_dlib shr_core shr_report shr_json CLI11::CLI11 nlohmann_json::nlohmann_json
                          Threads::Threads)
# learn's headers for the training commands' settings (learning.h); its code is in the plugin.
target_include_directories(shr PRIVATE ${PROJECT_SOURCE_DIR}/core/learn/include)
target_compile_options(shr PRIVATE -Wall -Wextra)
if(SHR_WITH_TORCH)
  add_dependencies(shr shr_torch)
endif()
install(TARGETS shr)

# The man pages and bash completions, made from --help after each link (cmake/CommandLineDocs.cmake;
# help2man from scripts/setup.sh). Not in the sanitized build, whose programs need its runtime's
# settings to run.
find_program(SHR_HELP2MAN help2man)
function(shr_command_line_docs exe description)
  if(SHR_SANITIZE)
    return()
  endif()
  set(docs ${CMAKE_BINARY_DIR}/share)
  add_custom_command(TARGET ${exe} POST_BUILD
    COMMAND ${CMAKE_COMMAND} -DEXE=$<TARGET_FILE:${exe}> -DNAME=${exe} -DOUT=${docs}
            -DDESCRIPTION=${description} -DHELP2MAN=${SHR_HELP2MAN}
            -P ${PROJECT_SOURCE_DIR}/cmake/CommandLineDocs.cmake
    COMMENT "The man page and bash completion of ${exe}" VERBATIM)
  # A change of the script relinks, so that the files are made again.
  set_property(TARGET ${exe} APPEND PROPERTY LINK_DEPENDS ${PROJECT_SOURCE_DIR}/cmake/CommandLineDocs.cmake)
  install(FILES ${docs}/bash-completion/completions/${exe}
          DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions)
  if(SHR_HELP2MAN)
    install(FILES ${docs}/man/man1/${exe}.1 DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
  else()
    message(STATUS "help2man not found: no man pages (scripts/setup.sh installs it)")
  endif()
endfunction()
shr_command_line_docs(shr "the SHR Studio command line: 3D face model registration under occlusion")
if(SHR_BUILD_VIEWER)
  shr_command_line_docs(shr-studio "the SHR Studio viewer: registrations step by step, on screen or headless")
endif()
