find_package(GTest REQUIRED)
include(GoogleTest)

set(SHR_TEST_OUTPUT_DIR ${CMAKE_BINARY_DIR}/test-output)
file(MAKE_DIRECTORY ${SHR_TEST_OUTPUT_DIR})
# The interpreter of the test scripts that read .npy with NumPy (Debian's python3-numpy, for
# /usr/bin/python3): the Python module's where it is built, else found (sanitized builds).
if(Python_EXECUTABLE)
  set(shr_test_python ${Python_EXECUTABLE})
else()
  find_program(shr_test_python python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
endif()
set(shr_test_definitions
  SHR_TEST_GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}/golden"
  SHR_TEST_OUTPUT_DIR="${SHR_TEST_OUTPUT_DIR}"
  SHR_TEST_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared")

# Core: no GL, no ImGui.
add_executable(shr_core_tests
  alignment_score_test.cpp
  atomic_file_test.cpp
  bfm2009_loader_test.cpp
  bfm2017_loader_test.cpp
  child_process_test.cpp
  contour_test.cpp
  dataset_folder_test.cpp
  corrections_test.cpp
  csv_test.cpp
  detector_model_test.cpp
  evaluation_test.cpp
  face_detection_test.cpp
  face_model_test.cpp
  face_view_test.cpp
  failure_causes_test.cpp
  ibug_pts_test.cpp
  inner_loop_floor_test.cpp
  json_formats_test.cpp
  lambda_selection_test.cpp
  landmark_annotations_test.cpp
  landmark_layout_test.cpp
  map_peak_test.cpp
  mediapipe_face_test.cpp
  mesh_export_test.cpp
  mesh_loader_test.cpp
  metrics_test.cpp
  move_alternatives_test.cpp
  npy_test.cpp
  occluders_test.cpp
  output_lock_test.cpp
  paper_figures_test.cpp
  plot_test.cpp
  plugin_test.cpp
  policy_network_test.cpp
  projected_model_test.cpp
  reader_limits_test.cpp
  refinement_test.cpp
  interrupted_writes_test.cpp
  registered_shape_test.cpp
  registration_result_test.cpp
  registration_setup_test.cpp
  results_test.cpp
  sample_io_test.cpp
  sensible_points_test.cpp
  shard_result_test.cpp
  shard_test.cpp
  shape_fitting_test.cpp
  software_renderer_test.cpp
  sp_initialisation_error_test.cpp
  statistics_test.cpp
  summary_test.cpp
  synthetic_world_test.cpp
  trace_equality_test.cpp
  version_test.cpp
  visibility_test.cpp
  weak_perspective_fit_test.cpp
  weak_perspective_test.cpp
  yaw_limit_test.cpp
)
target_compile_definitions(shr_core_tests PRIVATE ${shr_test_definitions})
target_include_directories(shr_core_tests PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_link_libraries(shr_core_tests PRIVATE shr_core shr_json GTest::gtest_main
                      ${HDF5_C_LIBRARIES} PkgConfig::MATIO nlohmann_json::nlohmann_json)
gtest_discover_tests(shr_core_tests DISCOVERY_TIMEOUT 60)
add_dependencies(shr_core_tests shr_torch)

# What trains in libtorch (a test binary of its own: libtorch is slow to load).
add_executable(shr_learn_tests detector_input_test.cpp detector_training_test.cpp
                               feature_layer_test.cpp learn_json_formats_test.cpp
                               policy_training_test.cpp process_group_test.cpp
                               data_parallel_test.cpp torchscript_detector_test.cpp
                               training_log_test.cpp)
target_compile_definitions(shr_learn_tests PRIVATE ${shr_test_definitions})
# data_parallel_test.cpp tests a header of learn/src, on libtorch's tensors.
target_include_directories(shr_learn_tests PRIVATE ${PROJECT_SOURCE_DIR}/app
                           ${PROJECT_SOURCE_DIR}/core/learn/src)
target_link_libraries(shr_learn_tests PRIVATE shr_app shr_learn shr_core GTest::gtest_main
                      nlohmann_json::nlohmann_json ${TORCH_LIBRARIES})
gtest_discover_tests(shr_learn_tests DISCOVERY_TIMEOUT 60)

# The dlib baseline (dlib is linked by shr_dlib alone).
add_executable(shr_baselines_tests dlib_baseline_test.cpp face_detector_test.cpp)
target_compile_definitions(shr_baselines_tests PRIVATE ${shr_test_definitions})
target_link_libraries(shr_baselines_tests PRIVATE shr_dlib shr_core GTest::gtest_main)
gtest_discover_tests(shr_baselines_tests DISCOVERY_TIMEOUT 60)

# UI: headless EGL rendering and golden images.
add_executable(shr_ui_tests commands_test.cpp correction_editor_test.cpp headless_render_test.cpp
                            inspection_test.cpp compare_test.cpp face_box_test.cpp
                            mesh_layers_test.cpp layers_test.cpp move_explanation_test.cpp
                            review_test.cpp session_test.cpp view_request_test.cpp
                            wireframe_test.cpp)
target_compile_definitions(shr_ui_tests PRIVATE ${shr_test_definitions})
target_link_libraries(shr_ui_tests PRIVATE shr_ui shr_core GTest::gtest_main)
gtest_discover_tests(shr_ui_tests DISCOVERY_TIMEOUT 60)

# The executables as a user runs them.
add_test(NAME cli.studio_renders_without_display
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:shr-studio>
                 --render-to ${SHR_TEST_OUTPUT_DIR}/cli_render.png --width 320 --height 240)
set_tests_properties(cli.studio_renders_without_display PROPERTIES
                     PASS_REGULAR_EXPRESSION "wrote .*cli_render.png \\(320x240\\)")
# libtorch is loaded only when a network runs (torch_runtime.h): the dynamic loader's own
# record of the files it maps says whether it was. The second test shows that the check sees
# libtorch where it is loaded.
add_test(NAME cli.studio_renders_without_libtorch
         COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=files --unset=DISPLAY $<TARGET_FILE:shr-studio>
                 --render-to ${SHR_TEST_OUTPUT_DIR}/cli_no_torch.png --width 320 --height 240)
set_tests_properties(cli.studio_renders_without_libtorch PROPERTIES
                     PASS_REGULAR_EXPRESSION "wrote .*cli_no_torch.png" FAIL_REGULAR_EXPRESSION "file=libtorch")
add_test(NAME cli.bench_detectors_loads_libtorch
         COMMAND ${CMAKE_COMMAND} -E env LD_DEBUG=files $<TARGET_FILE:shr> bench --count 1 --detectors)
set_tests_properties(cli.bench_detectors_loads_libtorch PROPERTIES
                     PASS_REGULAR_EXPRESSION "file=libtorch_cpu.*libtorch [0-9.]+ on /")
add_test(NAME cli.studio_compares_and_draws_residuals
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:shr-studio>
                 --compare greedy --residuals --true-mesh --face-box --move 40
                 --render-to ${SHR_TEST_OUTPUT_DIR}/cli_compare.png --width 320 --height 240)
set_tests_properties(cli.studio_compares_and_draws_residuals PROPERTIES
                     PASS_REGULAR_EXPRESSION "wrote .*cli_compare.png \\(320x240\\)")
add_test(NAME cli.studio_compare_takes_known_hypotheses
         COMMAND $<TARGET_FILE:shr-studio> --compare sideways --render-to ${SHR_TEST_OUTPUT_DIR}/x.png)
set_tests_properties(cli.studio_compare_takes_known_hypotheses PROPERTIES
                     PASS_REGULAR_EXPRESSION "--compare: sideways not in")
add_test(NAME cli.studio_window_without_display_says_so
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY --unset=WAYLAND_DISPLAY
                 $<TARGET_FILE:shr-studio>)
set_tests_properties(cli.studio_window_without_display_says_so PROPERTIES
                     PASS_REGULAR_EXPRESSION "cannot open a window.*--render-to")
add_test(NAME cli.missing_model_is_one_clear_line
         COMMAND $<TARGET_FILE:shr> model-info --model /nonexistent/face.h5)
set_tests_properties(cli.missing_model_is_one_clear_line PROPERTIES
                     PASS_REGULAR_EXPRESSION "^shr: /nonexistent/face.h5: no such file\n$")
# The command line's conventions: an unknown command is named, with the commands there are; the
# environment the code reads is documented; bash completion and man pages come from --help.
add_test(NAME cli.unknown_command_says_so COMMAND $<TARGET_FILE:shr> frobnicate)
set_tests_properties(cli.unknown_command_says_so PROPERTIES PASS_REGULAR_EXPRESSION
                     "^shr: unknown command 'frobnicate' \\(the commands: model-info, synth, [^)]*; shr --help says what each does\\)\n$")
add_test(NAME cli.environment_is_documented
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/environment_documented.sh ${PROJECT_SOURCE_DIR}
                 $<TARGET_FILE:shr> $<TARGET_FILE:shr-studio>)
set_tests_properties(cli.environment_is_documented PROPERTIES PASS_REGULAR_EXPRESSION "variables, each in the README")
# The sanitized build makes no man pages or completions (app/CMakeLists.txt says why).
if(NOT SHR_SANITIZE)
  set(completions ${CMAKE_BINARY_DIR}/share/bash-completion/completions)
  foreach(case "command;shr sy;1;^synth\n$" "option;shr synth --cou;2;^--count\n$"
               "nested;shr dataset v;2;^validate\n$" "after_options;shr --version reg;2;^register\n$"
               "file;shr register ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_d;2;data/broken_dataset\n$"
               "studio;shr-studio --ren;1;^--render-to\n$")
    list(GET case 0 name)
    list(GET case 1 words)
    list(GET case 2 word)
    list(GET case 3 expected)
    string(REGEX MATCH "^[^ ]+" exe "${words}")
    string(REPLACE "-" "_" function "_${exe}")
    add_test(NAME cli.completion.${name}
             COMMAND bash -c "source ${completions}/${exe} && COMP_WORDS=(${words}) COMP_CWORD=${word} && ${function} && printf '%s\n' \"\${COMPREPLY[@]}\"")
    set_tests_properties(cli.completion.${name} PROPERTIES PASS_REGULAR_EXPRESSION "${expected}")
  endforeach()
  if(SHR_HELP2MAN)
    add_test(NAME cli.man_page COMMAND ${CMAKE_COMMAND} -E cat ${CMAKE_BINARY_DIR}/share/man/man1/shr.1)
    set_tests_properties(cli.man_page PROPERTIES PASS_REGULAR_EXPRESSION
                         "\\.TH SHR \"1\".*SHR Studio command line.*\\.SH COMMANDS.*\\.SS \"shr synth\".*--count.*\\.SS \"shr dataset validate\"")
  endif()
endif()
add_test(NAME cli.help_lists_commands COMMAND $<TARGET_FILE:shr> --help)
set_tests_properties(cli.help_lists_commands PROPERTIES
                     PASS_REGULAR_EXPRESSION "model-info.*synth.*dataset")

# shr synth writes a dataset that validates; it will not overwrite it unasked; the viewer
# opens it headlessly.
set(cli_dataset ${SHR_TEST_OUTPUT_DIR}/cli_dataset)
add_test(NAME cli.synth.writes
         COMMAND $<TARGET_FILE:shr> synth --count 6 --occlusion 0.25
                 --seed 4 --out ${cli_dataset} --overwrite)
set_tests_properties(cli.synth.writes PROPERTIES FIXTURES_SETUP cli_dataset
                     PASS_REGULAR_EXPRESSION "yaw drawn in \\+-[0-9]+ degrees\nwrote 6 samples")
add_test(NAME cli.synth.help_states_the_yaw_default COMMAND $<TARGET_FILE:shr> synth --help)
set_tests_properties(cli.synth.help_states_the_yaw_default PROPERTIES
                     PASS_REGULAR_EXPRESSION "Default: the model's yaw limit.*The paper: 90")
add_test(NAME cli.synth.validates COMMAND $<TARGET_FILE:shr> dataset validate ${cli_dataset})
set_tests_properties(cli.synth.validates PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "6 samples, 0 bad")
add_test(NAME cli.synth.refuses_to_overwrite
         COMMAND $<TARGET_FILE:shr> synth --count 2 --out ${cli_dataset})
set_tests_properties(cli.synth.refuses_to_overwrite PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "holds samples already. pass --overwrite")
add_test(NAME cli.studio.opens_the_dataset
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:shr-studio> ${cli_dataset}
                 --sample 5 --map nfp-sum --render-to ${SHR_TEST_OUTPUT_DIR}/cli_dataset.png)
set_tests_properties(cli.studio.opens_the_dataset PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "wrote .*cli_dataset.png")
add_test(NAME cli.studio.shows_the_dataset_table
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:shr-studio> ${cli_dataset}
                 --table --review ${SHR_TEST_OUTPUT_DIR}/cli_review.csv
                 --render-to ${SHR_TEST_OUTPUT_DIR}/cli_table.png)
set_tests_properties(cli.studio.shows_the_dataset_table PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "wrote .*cli_table.png")
add_test(NAME cli.dataset.validate_reports_a_broken_entry
         COMMAND $<TARGET_FILE:shr> dataset validate ${CMAKE_CURRENT_SOURCE_DIR}/data/broken_dataset)
set_tests_properties(cli.dataset.validate_reports_a_broken_entry PROPERTIES
                     PASS_REGULAR_EXPRESSION "000001.json: field 'truth.fp' is missing.*1 bad")
# shr reconstruct on faces of the default model (no bases: the pose alone) fits them exactly.
add_test(NAME cli.reconstruct.fits_the_synthetic_faces
         COMMAND $<TARGET_FILE:shr> reconstruct ${cli_dataset} --model default
                 --out ${SHR_TEST_OUTPUT_DIR}/cli_reconstructed)
set_tests_properties(cli.reconstruct.fits_the_synthetic_faces PROPERTIES
                     FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "reconstructed 6 samples.*mean 0\\.000[0-9]  median")
add_test(NAME cli.reconstruct.missing_model_is_one_clear_line
         COMMAND $<TARGET_FILE:shr> reconstruct ${cli_dataset} --model /nonexistent/face.h5
                 --out ${SHR_TEST_OUTPUT_DIR}/cli_reconstructed_none)
set_tests_properties(cli.reconstruct.missing_model_is_one_clear_line PROPERTIES
                     PASS_REGULAR_EXPRESSION "^shr: /nonexistent/face.h5: no such file\n$")
# The same seed gives the same files whatever the number of threads.
set(cli_dataset_1t ${SHR_TEST_OUTPUT_DIR}/cli_dataset_one_thread)
add_test(NAME cli.synth.one_thread
         COMMAND $<TARGET_FILE:shr> synth --count 3 --occlusion 0.25 --seed 4 --threads 1
                 --out ${cli_dataset_1t} --overwrite)
set_tests_properties(cli.synth.one_thread PROPERTIES FIXTURES_SETUP cli_dataset_1t)
foreach(file 000002.json 000002.png 000002.fp.npy 000002.nfp.npy)
  add_test(NAME cli.synth.deterministic.${file}
           COMMAND ${CMAKE_COMMAND} -E compare_files ${cli_dataset}/${file} ${cli_dataset_1t}/${file})
  set_tests_properties(cli.synth.deterministic.${file} PROPERTIES
                       FIXTURES_REQUIRED "cli_dataset;cli_dataset_1t")
endforeach()

# Nothing a user has is lost (issue 18): synth writes only into an empty folder or a dataset of
# its own; --overwrite removes the old samples it does not rewrite; a torn write is reported;
# batch commands name a bad entry and go on; usage errors exit 2.
set(shr $<TARGET_FILE:shr>)
# A user's 000000.png in the folder, and no samples: refused, even with --overwrite, and kept.
foreach(writer "synth;synth --count 1 --overwrite;not a dataset shr synth made[^\n]*"
               "occlude;occlude ${cli_dataset};not a dataset in the sample format")
  list(GET writer 0 name)
  list(GET writer 1 arguments)
  list(GET writer 2 message)
  set(mine ${SHR_TEST_OUTPUT_DIR}/cli_users_folder_${name})
  add_test(NAME cli.${name}.keeps_a_users_files
           COMMAND sh -c "rm -rf ${mine} && mkdir -p ${mine} && echo mine > ${mine}/000000.png; ${shr} ${arguments} --out ${mine}; echo exit=$?; cat ${mine}/000000.png")
  set_tests_properties(cli.${name}.keeps_a_users_files PROPERTIES FIXTURES_REQUIRED cli_dataset PASS_REGULAR_EXPRESSION
                       "shr: --out [^\n]*cli_users_folder_${name}: holds files that are ${message}; choose an empty folder\nexit=1\nmine\n$")
endforeach()
set(cli_foreign ${SHR_TEST_OUTPUT_DIR}/cli_foreign_dataset)
add_test(NAME cli.synth.keeps_a_foreign_dataset_json
         COMMAND sh -c "rm -rf ${cli_foreign} && mkdir -p ${cli_foreign} && echo '{\"format\": \"shr-dataset\", \"generator\": \"my tool\"}' > ${cli_foreign}/dataset.json; ${shr} synth --count 1 --out ${cli_foreign}; echo exit=$?; cat ${cli_foreign}/dataset.json")
set_tests_properties(cli.synth.keeps_a_foreign_dataset_json PROPERTIES PASS_REGULAR_EXPRESSION
                     "holds files that are not a dataset shr synth made.*exit=1\n.*\"my tool\"")
set(cli_fewer ${SHR_TEST_OUTPUT_DIR}/cli_fewer_samples)
add_test(NAME cli.synth.overwrite_removes_the_old_samples
         COMMAND sh -c "rm -rf ${cli_fewer}; ${shr} synth --count 6 --out ${cli_fewer} --image-size 64 --map-size 16 >/dev/null && echo mine > ${cli_fewer}/notes.txt && ${shr} synth --count 2 --seed 5 --out ${cli_fewer} --image-size 64 --map-size 16 --overwrite && ${shr} dataset list ${cli_fewer} | tail -1; ls ${cli_fewer} | wc -l")
set_tests_properties(cli.synth.overwrite_removes_the_old_samples PROPERTIES PASS_REGULAR_EXPRESSION
                     "wrote 2 samples to [^\n]*\nremoved 4 samples of the old dataset\n2 samples in [^\n]*\n *10\n$")
set(cli_torn ${SHR_TEST_OUTPUT_DIR}/cli_torn_dataset)
add_test(NAME cli.dataset.validate_reports_a_torn_write
         COMMAND sh -c "rm -rf ${cli_torn}; ${shr} synth --count 2 --out ${cli_torn} --image-size 64 --map-size 16 >/dev/null && rm ${cli_torn}/000001.json && ${shr} dataset validate ${cli_torn}; echo exit=$?")
set_tests_properties(cli.dataset.validate_reports_a_torn_write PROPERTIES PASS_REGULAR_EXPRESSION
                     "error: [^\n]*000001.fp.npy: left by an interrupted write \\(no entry names it\\)[^\n]*\n.*000001.png: left by.*1 samples, 0 bad, 0 with warnings, 3 files left by interrupted writes\n.*exit=1")
# One run at a time writes into an output folder (output_lock.h), and a folder keeps one run's
# samples: a live run's lock (a process of this host, here a sleep) keeps a run with other
# options out, naming it; once that process is gone its lock is removed and the run goes on;
# a later run with other options is refused, naming them (the dataset.json records every
# option); two runs started at once never both write.
set(cli_locked ${SHR_TEST_OUTPUT_DIR}/cli_locked)
add_test(NAME cli.occlude.a_live_runs_lock_keeps_another_run_out
         COMMAND sh -c "rm -rf ${cli_locked}; mkdir -p ${cli_locked}; sleep 60 & p=$!; h=$(hostname); printf '{\"format\": \"shr-lock\", \"version\": 1, \"settings\": \"{}\", \"command\": \"shr occlude x --seed 1\", \"host\": \"%s\", \"pid\": %s, \"started\": \"2026-01-01T00:00:00Z\"}' $h $p > ${cli_locked}/.shr-lock.$h.$p && ${shr} occlude ${cli_dataset} --seed 2 --out ${cli_locked}; echo exit=$?; kill $p; wait $p; ${shr} occlude ${cli_dataset} --seed 2 --out ${cli_locked} && ls -A ${cli_locked} | grep -c shr-lock")
set_tests_properties(cli.occlude.a_live_runs_lock_keeps_another_run_out PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "shr: --out [^\n]*cli_locked: another run is writing into this folder \\(shr occlude x --seed 1, process [0-9]+ on [^,]+, since 2026-01-01T00:00:00Z\\)[^\n]*\nexit=1\n.*wrote 6 occluded samples[^\n]*\n0\n$")
set(cli_other_run ${SHR_TEST_OUTPUT_DIR}/cli_other_run)
add_test(NAME cli.occlude.refuses_a_folder_of_another_runs_samples
         COMMAND sh -c "rm -rf ${cli_other_run} && ${shr} occlude ${cli_dataset} --seed 1 --out ${cli_other_run} >/dev/null 2>&1 && ${shr} occlude ${cli_dataset} --seed 1 --out ${cli_other_run} >/dev/null 2>&1 && ${shr} occlude ${cli_dataset} --seed 2 --level 0.2 --out ${cli_other_run}; echo exit=$?; grep -c '\"--level\"' ${cli_other_run}/dataset.json")
set_tests_properties(cli.occlude.refuses_a_folder_of_another_runs_samples PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "^shr: --out [^\n]*cli_other_run: holds the samples of another run of shr occlude \\(--level 0.2 here, 0.09 there. --seed 2 here, 1 there\\). choose another folder, or remove that one\nexit=1\n1\n$")
set(cli_racing ${SHR_TEST_OUTPUT_DIR}/cli_racing)
add_test(NAME cli.occlude.two_runs_at_once_never_both_write
         COMMAND sh -c "for i in 1 2 3 4 5; do rm -rf ${cli_racing}; ${shr} occlude ${cli_dataset} --seed 1 --out ${cli_racing} >/dev/null 2>&1 & a=$!; ${shr} occlude ${cli_dataset} --seed 2 --level 0.2 --out ${cli_racing} >/dev/null 2>&1; b=$?; wait $a; a=$?; echo runs=$a,$b; done")
set_tests_properties(cli.occlude.two_runs_at_once_never_both_write PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "runs=[01],[01]\nruns=[01],[01]\nruns=[01],[01]\nruns=[01],[01]\nruns=[01],[01]\n"
                     FAIL_REGULAR_EXPRESSION "runs=0,0")
# What a run leaves: maps whose every input fails leaves no folder; CVAT's export creates its
# folder as labelme's does.
set(cli_no_maps ${SHR_TEST_OUTPUT_DIR}/cli_no_maps)
add_test(NAME cli.maps.every_input_failing_leaves_no_folder
         COMMAND sh -c "rm -rf ${cli_no_maps} && ${shr} maps ${CMAKE_CURRENT_SOURCE_DIR}/golden/help_overlay.png --out ${cli_no_maps}; echo exit=$?; ls -A ${cli_no_maps}")
set_tests_properties(cli.maps.every_input_failing_leaves_no_folder PROPERTIES
                     PASS_REGULAR_EXPRESSION "no face found.*wrote 0 samples[^\n]*1 inputs failed\nexit=1\nls: cannot access[^\n]*cli_no_maps[^\n]*No such file or directory\n")

# shr annotations: a dataset to CVAT and back leaves it unchanged; a point edited in the file
# comes back as that landmark moved, the original kept; an image not in the dataset is refused
# before anything changes; labelme gets one file per image; --flagged takes a review's flags.
set(cli_annot ${SHR_TEST_OUTPUT_DIR}/cli_annotations)
add_test(NAME cli.annotations.cvat_round_trip_then_an_edit
         COMMAND sh -c "rm -rf ${cli_annot} && ${shr} synth --count 2 --out ${cli_annot}/data --image-size 128 --map-size 16 >/dev/null && ${shr} annotations export ${cli_annot}/data --format cvat --all --out ${cli_annot}/a.xml && ${shr} annotations import ${cli_annot}/a.xml ${cli_annot}/data && sed '0,/label=\"chin\"/s/label=\"chin\" source=\"manual\" occluded=\"[01]\" points=\"[^\"]*\"/label=\"chin\" source=\"manual\" occluded=\"0\" points=\"64.5,100.5\"/' ${cli_annot}/a.xml > ${cli_annot}/b.xml && ${shr} annotations import ${cli_annot}/b.xml ${cli_annot}/data && ls ${cli_annot}/data")
set_tests_properties(cli.annotations.cvat_round_trip_then_an_edit PROPERTIES FIXTURES_SETUP cli_annotations
                     PASS_REGULAR_EXPRESSION "wrote 2 images \\(38 landmarks each\\) to [^\n]*a.xml\n2 images read, 0 entries corrected, 2 unchanged\n[^\n]*000000.json: 1 landmarks moved \\(mean [0-9.]+ px, largest [0-9.]+ px\\), [01] occluded flags changed\n2 images read, 1 entries corrected, 1 unchanged\n.*000000.orig.json")
add_test(NAME cli.annotations.refuses_an_image_not_in_the_dataset
         COMMAND sh -c "sed '0,/name=\"[^\"]*\"/s//name=\"elsewhere.png\"/' ${cli_annot}/a.xml > ${cli_annot}/c.xml; ${shr} annotations import ${cli_annot}/c.xml ${cli_annot}/data; echo exit=$?")
set_tests_properties(cli.annotations.refuses_an_image_not_in_the_dataset PROPERTIES FIXTURES_REQUIRED cli_annotations
                     PASS_REGULAR_EXPRESSION "^shr: [^\n]*c.xml: <image name=\"elsewhere.png\"> \\(line [0-9]+\\): the image elsewhere.png is not in [^\n]*data\nexit=1\n$")
add_test(NAME cli.annotations.labelme_one_file_per_image
         COMMAND sh -c "${shr} annotations export ${cli_annot}/data --format labelme --all --out ${cli_annot}/labelme && ls ${cli_annot}/labelme && ${shr} annotations import ${cli_annot}/labelme ${cli_annot}/data")
set_tests_properties(cli.annotations.labelme_one_file_per_image PROPERTIES FIXTURES_REQUIRED cli_annotations
                     PASS_REGULAR_EXPRESSION "wrote 2 images [^\n]*\n000000.json\n000001.json\n2 images read, 0 entries corrected, 2 unchanged\n$")
add_test(NAME cli.annotations.cvat_export_creates_its_folder
         COMMAND sh -c "rm -rf ${cli_annot}/new && ${shr} annotations export ${cli_annot}/data --format cvat --all --out ${cli_annot}/new/folder/a.xml && test -f ${cli_annot}/new/folder/a.xml && echo made")
set_tests_properties(cli.annotations.cvat_export_creates_its_folder PROPERTIES FIXTURES_REQUIRED cli_annotations
                     PASS_REGULAR_EXPRESSION "wrote 2 images [^\n]*a.xml\nmade\n$")
add_test(NAME cli.annotations.exports_the_flagged_samples
         COMMAND sh -c "printf 'id,flagged,note\\n000001,1,\"the chin\"\\n000000,0,\\n' > ${cli_annot}/review.csv && ${shr} annotations export ${cli_annot}/data --format cvat --flagged ${cli_annot}/review.csv --out ${cli_annot}/flagged.xml && grep -c '<image ' ${cli_annot}/flagged.xml && printf 'id,flagged,note\\n000009,1,\\n' > ${cli_annot}/other.csv; ${shr} annotations export ${cli_annot}/data --format cvat --flagged ${cli_annot}/other.csv --out ${cli_annot}/other.xml; echo exit=$?")
set_tests_properties(cli.annotations.exports_the_flagged_samples PROPERTIES FIXTURES_REQUIRED cli_annotations
                     PASS_REGULAR_EXPRESSION "wrote 1 images [^\n]*\n1\nshr: [^\n]*other.csv: flags sample '000009', which [^\n]*data does not hold\nexit=1\n$")
add_test(NAME cli.annotations.refuses_two_files_for_one_image
         COMMAND sh -c "rm -rf ${cli_annot}/twice && ${shr} annotations export ${cli_annot}/data --format labelme --all --out ${cli_annot}/twice >/dev/null && cp ${cli_annot}/twice/000000.json ${cli_annot}/twice/000000-copy.json && ${shr} annotations import ${cli_annot}/twice ${cli_annot}/data; echo exit=$?")
set_tests_properties(cli.annotations.refuses_two_files_for_one_image PROPERTIES FIXTURES_REQUIRED cli_annotations
                     PASS_REGULAR_EXPRESSION "^shr: [^\n]*twice/000000.json: imagePath '[^\n]*000000.png': the image 000000.png is given twice \\([^\n]*twice/000000-copy.json gives it too\\)\nexit=1\n$")
foreach(usage "synth_count_abc;synth --count abc --out x" "unknown_option;--no-such-flag"
              "missing_required;synth" "unknown_command;frobnicate"
              "train_detector_lr;train-detector --data x --out y --lr 5"
              "train_detector_rotation;train-detector --data x --out y --rotation -1"
              "annotations_neither_flagged_nor_all;annotations export x --format cvat --out y"
              "annotations_unknown_format;annotations export x --format coco --all --out y"
              "unknown_face_detector;register x.png --face-detector mtcnn")
  list(GET usage 0 name)
  list(GET usage 1 arguments)
  add_test(NAME cli.usage_error_exits_2.${name} COMMAND sh -c "${shr} ${arguments}; echo exit=$?")
  set_tests_properties(cli.usage_error_exits_2.${name} PROPERTIES PASS_REGULAR_EXPRESSION "\nexit=2\n$")
endforeach()
# The engine's ranges (refinement.h's validate, which the Python module's settings meet too):
# a usage error naming the setting and its range, NaN included (CLI11 takes "nan" for a float).
add_test(NAME cli.register.refuses_a_nan_lambda COMMAND sh -c "${shr} register x --lambda nan 0.6 0.19; echo exit=$?")
set_tests_properties(cli.register.refuses_a_nan_lambda PROPERTIES PASS_REGULAR_EXPRESSION
                     "lambda1 \\(weights\\) is nan. it must be 0 to 1\n.*exit=2\n$")
add_test(NAME cli.usage_error_exits_2.studio COMMAND sh -c "$<TARGET_FILE:shr-studio> --no-such-flag; echo exit=$?")
set_tests_properties(cli.usage_error_exits_2.studio PROPERTIES PASS_REGULAR_EXPRESSION "\nexit=2\n$")
add_test(NAME cli.help_exits_0 COMMAND sh -c "${shr} synth --help >/dev/null; echo exit=$?; $<TARGET_FILE:shr-studio> --help > /dev/null; echo exit=$?")
set_tests_properties(cli.help_exits_0 PROPERTIES PASS_REGULAR_EXPRESSION "^exit=0\nexit=0\n$")
# A copy of the dataset with one entry that does not read, for the batch commands.
set(cli_one_bad ${SHR_TEST_OUTPUT_DIR}/cli_dataset_one_bad)
add_test(NAME cli.batch.dataset_with_a_bad_entry
         COMMAND sh -c "rm -rf ${cli_one_bad} && cp -r ${cli_dataset} ${cli_one_bad} && echo '{\"format\": \"shr-sample\"' > ${cli_one_bad}/000002.json")
set_tests_properties(cli.batch.dataset_with_a_bad_entry PROPERTIES FIXTURES_REQUIRED cli_dataset
                     FIXTURES_SETUP cli_one_bad)
foreach(batch "occlude;occlude ${cli_one_bad} --out ${SHR_TEST_OUTPUT_DIR}/cli_occluded_one_bad;wrote 5 occluded samples[^\n]*\n.*1 of 6 entries failed"
              "tune_lambda;tune-lambda ${cli_one_bad} --policy greedy;lambda = .*1 of 6 samples failed"
              "train_visibility;train-visibility ${cli_one_bad} --out ${SHR_TEST_OUTPUT_DIR}/cli_visibility_one_bad.json;wrote [^\n]*cli_visibility_one_bad.json\n.*1 of 6 samples failed"
              "build_reference;build-reference ${cli_one_bad} --out ${SHR_TEST_OUTPUT_DIR}/cli_references_one_bad.json;wrote 5 references.*1 of 6 entries failed")
  list(GET batch 0 name)
  list(GET batch 1 arguments)
  list(GET batch 2 expected)
  add_test(NAME cli.batch.${name}_names_a_bad_entry_and_goes_on COMMAND sh -c "${shr} ${arguments} 2>&1; echo exit=$?")
  set_tests_properties(cli.batch.${name}_names_a_bad_entry_and_goes_on PROPERTIES FIXTURES_REQUIRED cli_one_bad
                       PASS_REGULAR_EXPRESSION "error: [^\n]*000002.json: [^\n]*\n.*${expected} \\(see above\\)\nexit=1\n$")
endforeach()
# Identical input and seed give identical traces, at 1 and 2 threads and on a second run.
set(cli_traces ${SHR_TEST_OUTPUT_DIR}/cli_determinism)
add_test(NAME cli.register.traces_do_not_depend_on_threads_or_runs
         COMMAND sh -c "rm -rf ${cli_traces}; for run in 1t:1 2t:2 again:1; do ${shr} register ${cli_dataset} --quiet --threads \${run#*:} --trace ${cli_traces}/\${run%:*} || exit 1; done; diff -r ${cli_traces}/1t ${cli_traces}/2t && diff -r ${cli_traces}/1t ${cli_traces}/again && ls ${cli_traces}/1t | wc -l")
set_tests_properties(cli.register.traces_do_not_depend_on_threads_or_runs PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "^ *6\n$")
include(${CMAKE_CURRENT_SOURCE_DIR}/sharded_register.cmake)

# The engine from the command line, on the dataset above.
add_test(NAME cli.register.sample
         COMMAND $<TARGET_FILE:shr> register ${cli_dataset}/000001.json --trace ${SHR_TEST_OUTPUT_DIR}/cli_traces)
set_tests_properties(cli.register.sample PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "\\+SHR network .*NRME.*360 hypotheses.*wrote .*000001.trace.json")
# --version on both executables; every file with a provenance names the tool that wrote it.
foreach(exe shr shr-studio)
  add_test(NAME cli.version.${exe} COMMAND $<TARGET_FILE:${exe}> --version)
  set_tests_properties(cli.version.${exe} PROPERTIES
                       PASS_REGULAR_EXPRESSION "^shr-studio ${PROJECT_VERSION}( \\(commit [^)]+\\))?\n$")
endforeach()
add_test(NAME cli.synth.records_the_tool COMMAND ${CMAKE_COMMAND} -E cat ${cli_dataset}/000001.json)
set_tests_properties(cli.synth.records_the_tool PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "\"tool\": {[^}]*\"name\": \"shr-studio\"[^}]*\"version\": \"${PROJECT_VERSION}\"")
# shr register's exports: the landmarks as .pts files and the mesh through assimp, per sample
# (and per policy when several run); bad formats and folders are one clear line.
set(cli_exports ${SHR_TEST_OUTPUT_DIR}/cli_exports)
add_test(NAME cli.register.exports
         COMMAND $<TARGET_FILE:shr> register ${cli_dataset} --policy greedy
                 --export-pts ${cli_exports}/pts --export-mesh ${cli_exports}/mesh --mesh-format ply)
set_tests_properties(cli.register.exports PROPERTIES FIXTURES_REQUIRED cli_dataset FIXTURES_SETUP cli_exports)
foreach(check "pts/000005.pts=n_points: +68\n{\n[0-9.]+ [0-9.]+\n"
              "pts/000005.fps.pts=n_points: +19\n" "mesh/000005.ply=^ply\nformat ascii 1.0\n")
  string(REGEX MATCH "^[^=]+" file "${check}")
  string(REGEX REPLACE "^[^=]+=" "" expected "${check}")
  string(REPLACE "/" "." name "${file}")
  add_test(NAME cli.register.exports.${name} COMMAND ${CMAKE_COMMAND} -E cat ${cli_exports}/${file})
  set_tests_properties(cli.register.exports.${name} PROPERTIES FIXTURES_REQUIRED cli_exports
                       PASS_REGULAR_EXPRESSION "${expected}")
endforeach()
add_test(NAME cli.register.exports_per_policy
         COMMAND $<TARGET_FILE:shr> register ${cli_dataset}/000001.json --policy greedy random
                 --export-pts ${cli_exports}/policies --export-mesh ${cli_exports}/policies)
set_tests_properties(cli.register.exports_per_policy PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "wrote [^\n]*000001.greedy.fps.pts\nwrote [^\n]*000001.greedy.pts\nwrote [^\n]*000001.greedy.obj\n.*wrote [^\n]*000001.random.obj\n")
add_test(NAME cli.register.unknown_mesh_format
         COMMAND $<TARGET_FILE:shr> register ${cli_dataset} --export-mesh ${cli_exports}/x --mesh-format nope)
set_tests_properties(cli.register.unknown_mesh_format PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "--mesh-format: nope not in")
add_test(NAME cli.register.unwritable_export_folder
         COMMAND $<TARGET_FILE:shr> register ${cli_dataset} --export-pts ${cli_dataset}/000001.json/pts)
set_tests_properties(cli.register.unwritable_export_folder PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "^shr: --export-pts [^\n]*000001.json/pts: cannot make the folder \\([^\n]*\\)\n$")
add_test(NAME cli.register.dataset COMMAND $<TARGET_FILE:shr> register ${cli_dataset} --policy random)
set_tests_properties(cli.register.dataset PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "25%     6 of 6 ")
# A copy of the dataset where one sample's visible FPs are degenerate in the model: the eyes'
# outer corners and centres, two symmetric pairs, are coplanar. FP(Vis) and the head pose of
# the visible FPs cannot be fitted: the face falls back to FP(All), is counted, and the others
# register as usual (before, the sample was an error naming no sample).
set(cli_degenerate ${SHR_TEST_OUTPUT_DIR}/cli_dataset_degenerate)
add_test(NAME cli.register.degenerate_dataset
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/degenerate_dataset.sh ${cli_dataset} ${cli_degenerate} 000002 "6 7 10 11")
set_tests_properties(cli.register.degenerate_dataset PROPERTIES FIXTURES_REQUIRED cli_dataset
                     FIXTURES_SETUP cli_degenerate)
add_test(NAME cli.register.degenerate_sample_falls_back_and_is_counted
         COMMAND sh -c "${shr} register ${cli_degenerate} --policy greedy 2>&1; echo exit=$?")
set_tests_properties(cli.register.degenerate_sample_falls_back_and_is_counted PROPERTIES FIXTURES_REQUIRED cli_degenerate
                     FAIL_REGULAR_EXPRESSION "error:"
                     PASS_REGULAR_EXPRESSION "25%     6 of 6  ( +[0-9]\\.[0-9][0-9][0-9][0-9])+ +[1-9][0-9]*  .*read and registered 6 samples[^\n]*\nexit=0\n$")
add_test(NAME cli.ablation.degenerate_sample_falls_back_and_is_counted
         COMMAND sh -c "${shr} ablation ${cli_degenerate} --arm 'greedy: --policy greedy' 2>&1; echo exit=$?")
set_tests_properties(cli.ablation.degenerate_sample_falls_back_and_is_counted PROPERTIES FIXTURES_REQUIRED cli_degenerate
                     FAIL_REGULAR_EXPRESSION "error:"
                     PASS_REGULAR_EXPRESSION "per arm: greedy [1-9][0-9]*[^0-9\n]\nexit=0\n$")
add_test(NAME cli.register.visibility_per_fp
         COMMAND $<TARGET_FILE:shr> register ${cli_dataset} --policy greedy --per-fp)
set_tests_properties(cli.register.visibility_per_fp PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "visibility per FP: precision / recall[^\n]*\nFP +name +25%\n0 +r_brow_outer +([0-9.]+%|-) / *([0-9.]+%|-)\n")
add_test(NAME cli.ablation.arms
         COMMAND $<TARGET_FILE:shr> ablation ${cli_dataset} --arm "greedy: --policy greedy"
                 --arm "random, seed 3: --policy random --seed 3")
set_tests_properties(cli.ablation.arms PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "\\| FP-net \\| 0\\.[0-9]+ / 0\\.[0-9]+ / [0-9.]+ % \\|\n\\| FP-net\\+SHR, greedy \\|.*\\| random, seed 3 \\| 0\\.[0-9]+ / 0\\.[0-9]+ / 0\\.[0-9]+ \\|")
add_test(NAME cli.ablation.bad_arm
         COMMAND $<TARGET_FILE:shr> ablation ${cli_dataset} --arm "fast: --lambda 1")
set_tests_properties(cli.ablation.bad_arm PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "--arm: 'fast': --lambda: At least 3 required")
add_test(NAME cli.train_visibility
         COMMAND $<TARGET_FILE:shr> train-visibility ${cli_dataset} --out ${SHR_TEST_OUTPUT_DIR}/cli_visibility.json)
set_tests_properties(cli.train_visibility PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "held out: 19 maps, accuracy.*zeta +occluded +precision +recall\n0 +r_brow_outer +[0-9.]+ ")
add_test(NAME cli.build_reference
         COMMAND $<TARGET_FILE:shr> build-reference ${cli_dataset} --out ${SHR_TEST_OUTPUT_DIR}/cli_references.json)
set_tests_properties(cli.build_reference PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "wrote 6 references")
add_test(NAME cli.bench COMMAND $<TARGET_FILE:shr> bench --count 1 --policy greedy network)
set_tests_properties(cli.bench PROPERTIES PASS_REGULAR_EXPRESSION
                     "baseline.*registration, greedy .* x the baseline.*registration, network .* x greedy")
# shr register writes machine-readable results; shr report writes the paper's figures, the
# same Markdown on every run of the same data and settings.
set(cli_register_csv ${SHR_TEST_OUTPUT_DIR}/cli_register.csv)
add_test(NAME cli.register.writes_csv_and_json
         COMMAND $<TARGET_FILE:shr> register ${cli_dataset} --policy greedy random --quiet
                 --csv ${cli_register_csv} --json ${SHR_TEST_OUTPUT_DIR}/cli_register.json)
set_tests_properties(cli.register.writes_csv_and_json PROPERTIES FIXTURES_REQUIRED cli_dataset
                     FIXTURES_SETUP cli_register_csv PASS_REGULAR_EXPRESSION "^$")
add_test(NAME cli.register.csv_has_a_row_per_sample_and_method COMMAND ${CMAKE_COMMAND} -E cat ${cli_register_csv})
set_tests_properties(cli.register.csv_has_a_row_per_sample_and_method PROPERTIES FIXTURES_REQUIRED cli_register_csv
                     PASS_REGULAR_EXPRESSION "^id,occlusion,method,s,s1,s2,s3,nrme,nme,occluded_nme,occluded_fps,failure,yaw,pitch,roll,visibility_errors,time_ms,fallback\n000000,0\\.2[0-9]*,FP\\(All\\),0\\.[0-9]+.*\n000005,[0-9.]+,FP-net\\+SHR random,,,,,,0\\.[0-9]+,[0-9.]*,[0-9]+,[01],,,,,,0\n$")
set(cli_report ${SHR_TEST_OUTPUT_DIR}/cli_report)
set(cli_report_command $<TARGET_FILE:shr> report ${cli_dataset} --out ${cli_report} --quiet
    --training ${PROJECT_SOURCE_DIR}/assets/detectors/fp_net.training.csv)
add_test(NAME cli.report.writes COMMAND ${cli_report_command})
set_tests_properties(cli.report.writes PROPERTIES FIXTURES_REQUIRED cli_dataset FIXTURES_SETUP cli_report
                     PASS_REGULAR_EXPRESSION "^$")
add_test(NAME cli.report.index_links_every_figure COMMAND ${CMAKE_COMMAND} -E cat ${cli_report}/index.md)
set_tests_properties(cli.report.index_links_every_figure PROPERTIES FIXTURES_REQUIRED cli_report
                     PASS_REGULAR_EXPRESSION "Fig\\. 5: SensiblePoints.*Fig\\. 6.*Fig\\. 7.*Table 2.*Learning curve: fp_net.*fig7-nrme\\.png.*\\| FP-net\\+SHR network \\|")
add_test(NAME cli.report.keeps_the_first_index
         COMMAND ${CMAKE_COMMAND} -E copy ${cli_report}/index.md ${cli_report}/index.first.md)
set_tests_properties(cli.report.keeps_the_first_index PROPERTIES FIXTURES_REQUIRED cli_report
                     FIXTURES_SETUP cli_report_first)
add_test(NAME cli.report.runs_again COMMAND ${cli_report_command})
set_tests_properties(cli.report.runs_again PROPERTIES FIXTURES_REQUIRED cli_report_first
                     FIXTURES_SETUP cli_report_again)
add_test(NAME cli.report.markdown_is_reproducible
         COMMAND ${CMAKE_COMMAND} -E compare_files ${cli_report}/index.first.md ${cli_report}/index.md)
set_tests_properties(cli.report.markdown_is_reproducible PROPERTIES FIXTURES_REQUIRED cli_report_again)
add_test(NAME cli.register.csv_in_a_missing_folder_is_refused_first
         COMMAND $<TARGET_FILE:shr> register ${cli_dataset} --csv /nonexistent/folder/r.csv)
set_tests_properties(cli.register.csv_in_a_missing_folder_is_refused_first PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "^--csv: /nonexistent/folder/r.csv: the folder /nonexistent/folder does not exist")
add_test(NAME cli.report.makes_the_figures_asked
         COMMAND $<TARGET_FILE:shr> report ${cli_dataset} --out ${SHR_TEST_OUTPUT_DIR}/cli_report_fig7
                 --figures fig7 --policy greedy)
set_tests_properties(cli.report.makes_the_figures_asked PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "report \\[#+\\] 6/6.*wrote .*cli_report_fig7/index.md \\(1 section, 6 samples\\)")
# --readme: the rewritten README keeps its mode, and what killed rewrites left beside it goes.
set(cli_readme ${SHR_TEST_OUTPUT_DIR}/cli_readme)
add_test(NAME cli.report.readme_keeps_its_mode_and_loses_dead_temporaries
         COMMAND sh -c "rm -rf ${cli_readme} && mkdir -p ${cli_readme} && printf 'a\\n<!-- report: t -->\\nold\\n<!-- end of report: t -->\\n' > ${cli_readme}/R.md && chmod 600 ${cli_readme}/R.md && true & wait $! && echo torn > ${cli_readme}/R.md.tmp-$!-7 && ${shr} report ${cli_dataset} --out ${cli_readme}/report --figures fig7 --policy greedy --quiet --readme ${cli_readme}/R.md --readme-section t && stat -c %a ${cli_readme}/R.md && ls ${cli_readme} && grep -c 'old' ${cli_readme}/R.md")
set_tests_properties(cli.report.readme_keeps_its_mode_and_loses_dead_temporaries PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "^600\nR.md\nreport\n0\n$")
add_test(NAME cli.report.missing_training_log_is_named
         COMMAND $<TARGET_FILE:shr> report ${cli_dataset} --out ${SHR_TEST_OUTPUT_DIR}/cli_report_bad
                 --quiet --training /nonexistent/training.csv)
set_tests_properties(cli.report.missing_training_log_is_named PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "shr: /nonexistent/training.csv: cannot read the file")
add_test(NAME cli.register.policies_side_by_side
         COMMAND $<TARGET_FILE:shr> register ${cli_dataset} --policy greedy network random)
set_tests_properties(cli.register.policies_side_by_side PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "FP\\(All\\) +FP\\(Vis\\) +\\+greedy +\\+network +\\+random")
add_test(NAME cli.register.missing_policy_file
         COMMAND $<TARGET_FILE:shr> register ${cli_dataset} --policy-file /nonexistent/p.json)
set_tests_properties(cli.register.missing_policy_file PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "shr: /nonexistent/p.json: cannot open policy file")
# Inputs that are not regular files, each named with the exit status: a symbolic link to
# /dev/zero (4.26 GB were read, then std::bad_alloc named no file), a FIFO named as a photo
# (open() blocked for ever) and a JPEG cut short (decoded with a warning on stderr only).
set(cli_special ${SHR_TEST_OUTPUT_DIR}/cli_special_files)
add_test(NAME cli.register.refuses_dev_zero_behind_a_symlink
         COMMAND sh -c "mkdir -p ${cli_special} && ln -sf /dev/zero ${cli_special}/z.json && ${shr} register ${cli_special}/z.json || echo exit $?")
set_tests_properties(cli.register.refuses_dev_zero_behind_a_symlink PROPERTIES TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "^shr: [^\n]*/z.json: not a regular file \\(a character device\\)\nexit 1\n$")
add_test(NAME cli.register.refuses_a_fifo_named_as_a_photo
         COMMAND sh -c "mkdir -p ${cli_special} && rm -f ${cli_special}/photo.jpg && mkfifo ${cli_special}/photo.jpg && ${shr} register ${cli_special}/photo.jpg || echo exit $?")
set_tests_properties(cli.register.refuses_a_fifo_named_as_a_photo PROPERTIES TIMEOUT 60
                     PASS_REGULAR_EXPRESSION "^shr: [^\n]*/photo.jpg: not a regular file \\(a FIFO\\)\nexit 1\n$")
add_test(NAME cli.register.refuses_a_jpeg_cut_short
         COMMAND sh -c "${shr} register ${CMAKE_CURRENT_SOURCE_DIR}/data/cut_short.jpg || echo exit $?")
set_tests_properties(cli.register.refuses_a_jpeg_cut_short PROPERTIES TIMEOUT 120
                     PASS_REGULAR_EXPRESSION "^shr: [^\n]*/cut_short.jpg: the JPEG is cut short \\(it ends before its end-of-image marker\\)\nexit 1\n$")
set(cli_policy ${SHR_TEST_OUTPUT_DIR}/cli_policy)
add_test(NAME cli.train_policy.writes
         COMMAND $<TARGET_FILE:shr> train-policy --out ${cli_policy} --synthetic 4 --epochs 2
                 --batch 2 --steps 3 --iterations 1 --validation-count 2)
set_tests_properties(cli.train_policy.writes PROPERTIES FIXTURES_SETUP cli_policy
                     PASS_REGULAR_EXPRESSION "validation, greedy: .*epoch 2/2 .*validation: .*wrote .*policy.json")
add_test(NAME cli.train_policy.resumes
         COMMAND $<TARGET_FILE:shr> train-policy --out ${cli_policy} --synthetic 4 --epochs 3
                 --batch 2 --steps 3 --iterations 1 --resume)
set_tests_properties(cli.train_policy.resumes PROPERTIES FIXTURES_REQUIRED cli_policy
                     PASS_REGULAR_EXPRESSION "resumed from .*checkpoint after epoch 2.*epoch 3/3")
add_test(NAME cli.train_policy.from_a_dataset
         COMMAND $<TARGET_FILE:shr> train-policy --out ${cli_policy}-dataset --data ${cli_dataset}
                 --epochs 1 --steps 3 --iterations 1)
set_tests_properties(cli.train_policy.from_a_dataset PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "on [1-9][0-9]* episodes.*epoch 1/1 .*wrote .*policy.json")
if(EXISTS ${PROJECT_SOURCE_DIR}/../shared/data/300w/afw)  # photos with landmarks, no maps
  # A face the detector misses is not found: counted at its level, a failure over all faces,
  # never registered from its true box.
  add_test(NAME cli.register.a_face_not_found_is_counted_not_registered
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/not_found_dataset.sh $<TARGET_FILE:shr>
                   ${PROJECT_SOURCE_DIR}/../shared/data/300w/afw ${CMAKE_CURRENT_SOURCE_DIR}/golden/help_overlay.png
                   ${SHR_TEST_OUTPUT_DIR}/cli_not_found)
  set_tests_properties(cli.register.a_face_not_found_is_counted_not_registered PROPERTIES PASS_REGULAR_EXPRESSION
    "== register the photos\n.*not found: [^\n]*1130084326_2.pts: no face found \\(yunet found 0 faces, none the annotation's\\).*crops: face detector \\(yunet\\)[^\n]*\\(1 of 3 faces not found\\).* 0%  FP-net +2 of 3 [^\n]* 0.0% +33.3%\n.*== maps\n.*wrote 3 samples[^\n]*\\(1 without maps: no face found\\).*== register the maps\n.*not found: [^\n]*1130084326_2.json: no face found \\(when its maps were made.* 0%  FP-net +2 of 3 .*== ablation.*1 of 3 faces not found.*0 % \\(2 of 3 faces found\\).*0.0 % \\(all faces: 33.3 %\\)")
  add_test(NAME cli.train_policy.needs_maps
           COMMAND $<TARGET_FILE:shr> train-policy --out ${cli_policy}-pts
                   --data ${PROJECT_SOURCE_DIR}/../shared/data/300w/afw --epochs 1)
  set_tests_properties(cli.train_policy.needs_maps PROPERTIES
                       PASS_REGULAR_EXPRESSION "shr: no training sample has confidence maps")
endif()
add_test(NAME cli.train_policy.needs_data COMMAND $<TARGET_FILE:shr> train-policy --out ${cli_policy}-none)
set_tests_properties(cli.train_policy.needs_data PROPERTIES
                     PASS_REGULAR_EXPRESSION "shr: no training data: give --data DIR and/or --synthetic N")
# Data-parallel training: ranks on 127.0.0.1, through shr launch or the environment.
foreach(case matches_one_process killed_rank failed_rank_stops_the_launch)
  add_test(NAME cli.launch.${case}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/data_parallel_training.sh $<TARGET_FILE:shr>
                   ${shr_test_python} ${SHR_TEST_OUTPUT_DIR}/cli_launch_${case} ${case})
endforeach()
add_test(NAME cli.launch.refuses_a_command_that_does_not_run_as_ranks
         COMMAND sh -c "$<TARGET_FILE:shr> launch --nproc 2 -- register x.json 2>&1; echo exit=$?")
set_tests_properties(cli.launch.refuses_a_command_that_does_not_run_as_ranks PROPERTIES
                     PASS_REGULAR_EXPRESSION "COMMAND: 'register' does not run as the ranks of one run \\(train-policy and train-detector do\\). split a dataset with --shard I/N.*exit=2\n$")
set_tests_properties(cli.launch.matches_one_process PROPERTIES
                     PASS_REGULAR_EXPRESSION "2 ranks = 1 process within 1e-5")
set_tests_properties(cli.launch.killed_rank PROPERTIES
                     PASS_REGULAR_EXPRESSION "rank 0 stopped [0-9]+ s after rank 1 was killed.*resumed from run/checkpoint after epoch [1-9].*wrote run/policy.json")
set_tests_properties(cli.launch.failed_rank_stops_the_launch PROPERTIES
                     PASS_REGULAR_EXPRESSION "shr: no training data[^\n]*\n.*shr launch: rank [01] of 2 exited with status 1. stopping the others\nexit=1\n$")
add_test(NAME cli.register.with_trained_policy
         COMMAND $<TARGET_FILE:shr> register ${cli_dataset}/000001.json --policy-file ${cli_policy}/policy.json)
set_tests_properties(cli.register.with_trained_policy PROPERTIES
                     FIXTURES_REQUIRED "cli_policy;cli_dataset" PASS_REGULAR_EXPRESSION "\\+SHR network")
add_test(NAME cli.tune_lambda COMMAND $<TARGET_FILE:shr> tune-lambda ${cli_dataset} --policy greedy)
set_tests_properties(cli.tune_lambda PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "stage 1 .*stage 2, .*lambda = 0\\.[0-9]+ 0\\.[0-9]+ 0\\.[0-9]+ +\\(the paper: 0.21 0.60 0.19\\)")
add_test(NAME cli.studio.renders_with_another_policy
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:shr-studio> --policy greedy
                 --move best --render-to ${SHR_TEST_OUTPUT_DIR}/cli_greedy.png --width 640 --height 480)
set_tests_properties(cli.studio.renders_with_another_policy PROPERTIES
                     PASS_REGULAR_EXPRESSION "wrote .*cli_greedy.png \\(640x480\\)")
add_test(NAME cli.studio.renders_a_session
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:shr-studio>
                 --session ${CMAKE_CURRENT_SOURCE_DIR}/data/best_fp_maps.session.json
                 --render-to ${SHR_TEST_OUTPUT_DIR}/cli_session.png --width 640 --height 480)
set_tests_properties(cli.studio.renders_a_session PROPERTIES
                     PASS_REGULAR_EXPRESSION "wrote .*cli_session.png \\(640x480\\)")
add_test(NAME cli.studio.missing_session
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:shr-studio>
                 --session /nonexistent/s.json --render-to ${SHR_TEST_OUTPUT_DIR}/none.png)
set_tests_properties(cli.studio.missing_session PROPERTIES
                     PASS_REGULAR_EXPRESSION "shr-studio: /nonexistent/s.json: cannot open session file")
add_test(NAME cli.register.missing_sample COMMAND $<TARGET_FILE:shr> register /nonexistent/000001.json)
set_tests_properties(cli.register.missing_sample PROPERTIES PASS_REGULAR_EXPRESSION "shr: /nonexistent/000001.json: cannot open")
add_test(NAME cli.studio.shows_the_best_hypothesis
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:shr-studio> --move best
                 --render-to ${SHR_TEST_OUTPUT_DIR}/cli_best.png)
set_tests_properties(cli.studio.shows_the_best_hypothesis PROPERTIES PASS_REGULAR_EXPRESSION "wrote .*cli_best.png")
add_test(NAME cli.studio.shows_a_baseline
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:shr-studio> --move fp-vis
                 --render-to ${SHR_TEST_OUTPUT_DIR}/cli_fp_vis.png --width 640 --height 480)
set_tests_properties(cli.studio.shows_a_baseline PROPERTIES
                     PASS_REGULAR_EXPRESSION "wrote .*cli_fp_vis.png \\(640x480\\)")
# A value that is no move or no landmark is a usage error (exit 2), "12abc" as much as "twelve".
foreach(bad "move.twelve;--move;twelve;--move takes initial, best, fp-all, fp-vis or a move number, not 'twelve'"
            "move.12abc;--move;12abc;--move takes initial, best, fp-all, fp-vis or a move number, not '12abc'"
            "landmark.fp19;--inspect;fp:19;--inspect takes fp:K \\(K 0-18\\) or nfp:K \\(K 0-20\\), not 'fp:19'")
  list(GET bad 0 name)
  list(GET bad 1 flag)
  list(GET bad 2 value)
  list(GET bad 3 message)
  add_test(NAME cli.studio.rejects_a_bad_${name}
           COMMAND sh -c "$<TARGET_FILE:shr-studio> ${flag} ${value} --render-to x.png; echo exit=$?")
  set_tests_properties(cli.studio.rejects_a_bad_${name} PROPERTIES
                       PASS_REGULAR_EXPRESSION "${message}.*exit=2")
endforeach()
# Out of range is an error (exit code 2, with the flag, the value and the range), not clamped.
foreach(request "move;999;--move 999 is out of range: this registration has moves 1 to 360"
                "sample;1000000;--sample 1000000 is out of range: there are 1000000 samples, 0 to 999999"
                "map-index;19;--map-index 19 is out of range: H_a has 19 maps, 0 to 18")
  list(GET request 0 flag)
  list(GET request 1 value)
  list(GET request 2 message)
  add_test(NAME cli.studio.refuses_a_${flag}_out_of_range
           COMMAND sh -c "env -u DISPLAY $<TARGET_FILE:shr-studio> --map fp --${flag} ${value} --render-to ${SHR_TEST_OUTPUT_DIR}/out_of_range.png; echo exit=$?")
  set_tests_properties(cli.studio.refuses_a_${flag}_out_of_range PROPERTIES
                       PASS_REGULAR_EXPRESSION "shr-studio: ${message}.*exit=2")
endforeach()
add_test(NAME cli.studio.times_frames
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:shr-studio> --map nfp-sum
                 --render-to ${SHR_TEST_OUTPUT_DIR}/cli_timed.png --time-frames 3)
set_tests_properties(cli.studio.times_frames PROPERTIES PASS_REGULAR_EXPRESSION "3 frames: [0-9.]+ ms a frame")
add_test(NAME cli.studio.renders_the_inspection_layers
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:shr-studio> --descriptors
                 --sampling-lines --retrieval --inspect nfp:3 --move 45
                 --render-to ${SHR_TEST_OUTPUT_DIR}/cli_inspect.png --width 640 --height 480)
set_tests_properties(cli.studio.renders_the_inspection_layers PROPERTIES
                     PASS_REGULAR_EXPRESSION "wrote .*cli_inspect.png \\(640x480\\)")
add_test(NAME cli.studio.missing_references
         COMMAND $<TARGET_FILE:shr-studio> --references /nonexistent/refs.json --render-to x.png)
set_tests_properties(cli.studio.missing_references PROPERTIES
                     PASS_REGULAR_EXPRESSION "shr-studio: /nonexistent/refs.json: cannot open the reference database")
add_test(NAME cli.maps.missing_network_description
         COMMAND $<TARGET_FILE:shr> maps ${CMAKE_CURRENT_SOURCE_DIR}/golden/help_overlay.png
                 --fp-net /nonexistent/fp.json --nfp-net /nonexistent/nfp.json --out ${SHR_TEST_OUTPUT_DIR}/maps)
set_tests_properties(cli.maps.missing_network_description PROPERTIES
                     PASS_REGULAR_EXPRESSION "shr: /nonexistent/fp.json: cannot open the detector description")
add_test(NAME cli.occlude.a_dataset
         COMMAND $<TARGET_FILE:shr> occlude ${cli_dataset} --level 0.09 --out ${SHR_TEST_OUTPUT_DIR}/occluded)
set_tests_properties(cli.occlude.a_dataset PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "wrote [0-9]+ occluded samples \\(9% of each face ROI\\)")

# FP-net and NFP-net trained on the synthetic dataset for one epoch, their maps written for it,
# a registration from them with the landmark table, and the viewer on one of its images as a
# photo (its face box given).
set(cli_detectors ${SHR_TEST_OUTPUT_DIR}/cli_detectors)
foreach(net fp nfp)
  add_test(NAME cli.train_detector.${net}
           COMMAND $<TARGET_FILE:shr> train-detector --net ${net} --data ${cli_dataset} --epochs 1
                   --width 4 --validation-fraction 0.3 --out ${cli_detectors}/${net})
  set_tests_properties(cli.train_detector.${net} PROPERTIES
                       FIXTURES_REQUIRED cli_dataset FIXTURES_SETUP cli_detectors
                       PASS_REGULAR_EXPRESSION "epoch 1: train loss .*wrote .*${net}_net.json")
endforeach()
add_test(NAME cli.launch.train_detector
         COMMAND $<TARGET_FILE:shr> launch --nproc 2 -- train-detector --net fp --data ${cli_dataset}
                 --epochs 2 --width 4 --threads 1 --validation-fraction 0.3
                 --out ${SHR_TEST_OUTPUT_DIR}/cli_launch_detector)
set_tests_properties(cli.launch.train_detector PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "fp-net: [0-9]+ training faces, [0-9]+ validation faces, on 2 processes.*epoch 2: train loss [0-9.]+, validation loss [0-9.]+, validation NME [0-9.]+ .*wrote .*fp_net.json")
# Each run writes a fresh folder (a folder of another build's run is refused, as it should be).
add_test(NAME cli.maps.a_dataset
         COMMAND sh -c "rm -rf ${SHR_TEST_OUTPUT_DIR}/cli_maps && ${shr} maps ${cli_dataset} --fp-net ${cli_detectors}/fp/fp_net.json --nfp-net ${cli_detectors}/nfp/nfp_net.json --out ${SHR_TEST_OUTPUT_DIR}/cli_maps")
set_tests_properties(cli.maps.a_dataset PROPERTIES FIXTURES_REQUIRED "cli_dataset;cli_detectors"
                     FIXTURES_SETUP cli_maps PASS_REGULAR_EXPRESSION "wrote 6 samples")
add_test(NAME cli.register.landmark_table
         COMMAND $<TARGET_FILE:shr> register ${SHR_TEST_OUTPUT_DIR}/cli_maps --policy greedy --dlib)
set_tests_properties(cli.register.landmark_table PROPERTIES FIXTURES_REQUIRED cli_maps
                     PASS_REGULAR_EXPRESSION "landmarks: the 19 FPs.*crops: face detector \\(yunet\\).*dlib's box: its HOG face detector's.*a face it misses is not found for dlib.*FP-net +[0-9]+ of [0-9]+ .*FP-net\\+SHR .*dlib \\(68-point predictor\\) +[0-9]+ of [0-9]+ ")
# --crop truth: the old oracle protocol, and the table says so.
add_test(NAME cli.maps.truth_crops
         COMMAND sh -c "rm -rf ${SHR_TEST_OUTPUT_DIR}/cli_maps_truth && ${shr} maps ${cli_dataset} --crop truth --fp-net ${cli_detectors}/fp/fp_net.json --nfp-net ${cli_detectors}/nfp/nfp_net.json --out ${SHR_TEST_OUTPUT_DIR}/cli_maps_truth")
set_tests_properties(cli.maps.truth_crops PROPERTIES FIXTURES_REQUIRED "cli_dataset;cli_detectors"
                     FIXTURES_SETUP cli_maps_truth PASS_REGULAR_EXPRESSION "wrote 6 samples")
add_test(NAME cli.register.oracle_table_says_so
         COMMAND $<TARGET_FILE:shr> register ${SHR_TEST_OUTPUT_DIR}/cli_maps_truth --policy greedy --dlib --crop truth)
set_tests_properties(cli.register.oracle_table_says_so PROPERTIES FIXTURES_REQUIRED cli_maps_truth
                     PASS_REGULAR_EXPRESSION "crops: TRUE LANDMARKS \\(oracle\\)\ndlib's box: TRUE LANDMARKS \\(oracle\\)")
add_test(NAME cli.ablation.oracle_row_says_so
         COMMAND $<TARGET_FILE:shr> ablation ${SHR_TEST_OUTPUT_DIR}/cli_maps_truth --arm "greedy: --policy greedy")
set_tests_properties(cli.ablation.oracle_row_says_so PROPERTIES FIXTURES_REQUIRED cli_maps_truth
                     PASS_REGULAR_EXPRESSION "\\| FP-net \\(ORACLE: 6 faces cropped around their true landmarks\\) \\|")
add_test(NAME cli.studio.a_photo
         COMMAND ${CMAKE_COMMAND} -E env --unset=DISPLAY $<TARGET_FILE:shr-studio>
                 ${cli_dataset}/000000.png --box 60 60 130 130
                 --fp-net ${cli_detectors}/fp/fp_net.json --nfp-net ${cli_detectors}/nfp/nfp_net.json
                 --render-to ${SHR_TEST_OUTPUT_DIR}/cli_photo.png --width 640 --height 480)
set_tests_properties(cli.studio.a_photo PROPERTIES FIXTURES_REQUIRED "cli_dataset;cli_detectors"
                     PASS_REGULAR_EXPRESSION "wrote .*cli_photo.png \\(640x480\\)")
add_test(NAME cli.maps.no_face
         COMMAND $<TARGET_FILE:shr> maps ${CMAKE_CURRENT_SOURCE_DIR}/golden/help_overlay.png
                 --fp-net ${cli_detectors}/fp/fp_net.json --nfp-net ${cli_detectors}/nfp/nfp_net.json
                 --out ${SHR_TEST_OUTPUT_DIR}/no_face)
set_tests_properties(cli.maps.no_face PROPERTIES FIXTURES_REQUIRED cli_detectors
                     PASS_REGULAR_EXPRESSION "help_overlay.png: no face found by yunet \\(give its landmark box")
# A box from a flag is range-checked before any pixel arithmetic in int (was a signed
# overflow in polyline_points, an abort under UBSan); a --first whose last index passes
# INT_MAX is refused (was sample id "-2147483648").
add_test(NAME cli.register.refuses_a_box_far_outside_the_image
         COMMAND $<TARGET_FILE:shr> register ${cli_dataset}/000000.png --box -1e9 -1e9 1e10 1e10)
set_tests_properties(cli.register.refuses_a_box_far_outside_the_image PROPERTIES FIXTURES_REQUIRED cli_dataset
                     PASS_REGULAR_EXPRESSION "--box \\(-1e\\+09 -1e\\+09 1e\\+10 1e\\+10\\) lies outside \\+-1000000 pixels")
add_test(NAME cli.synth.refuses_a_first_index_that_wraps
         COMMAND $<TARGET_FILE:shr> synth --first 2147483647 --count 2 --out ${SHR_TEST_OUTPUT_DIR}/wrapping_synth)
set_tests_properties(cli.synth.refuses_a_first_index_that_wraps PROPERTIES
                     PASS_REGULAR_EXPRESSION "--first: 2147483647 with --count 2: the last sample's index would pass 2147483647")

# The stages stack (core/README.md): a header of a stage above, or of learn/ from shr_core,
# is not on the include path. Each target is built by its test only.
foreach(case learn_from_core:shr_core synthetic_from_registration:shr_registration
             registration_from_registration:shr_registration
             report_from_evaluation:shr_evaluation)
  string(REPLACE ":" ";" case ${case})
  list(GET case 0 name)
  list(GET case 1 library)
  add_library(layering_${name} OBJECT EXCLUDE_FROM_ALL layering/${name}.cpp)
  target_link_libraries(layering_${name} PRIVATE ${library})
  add_test(NAME layering.${name}
           COMMAND ${CMAKE_COMMAND} --build ${CMAKE_BINARY_DIR} --target layering_${name})
  set_tests_properties(layering.${name} PROPERTIES RESOURCE_LOCK build_tree)
endforeach()
# A missing header as GCC ("H: No such file") and clang ("'H' file not found") report it.
foreach(case learn_from_core:learn/policy_training.h synthetic_from_registration:synthetic/detector_model.h
             report_from_evaluation:report/plot.h)
  string(REPLACE ":" ";" case ${case})
  list(GET case 0 name)
  list(GET case 1 header)
  set_tests_properties(layering.${name} PROPERTIES
                       PASS_REGULAR_EXPRESSION "shr/${header}(: No such file|' file not found)")
endforeach()

# docs/bad-inputs.md names the tests that check each bad input; this keeps it true.
add_test(NAME docs.bad_inputs_table
         COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/bad_inputs_table.sh
                 ${PROJECT_SOURCE_DIR}/docs/bad-inputs.md ${CMAKE_BINARY_DIR} 40)

# The libFuzzer targets (the sanitized build, SHR_FUZZ; scripts/fuzz.sh runs them).
if(SHR_FUZZ)
  add_subdirectory(fuzz)
endif()

# The installed package and the source tree as other projects use them; not in the sanitized
# build, whose libraries only link into sanitized programs.
if(NOT SHR_SANITIZE)
  add_subdirectory(package)
endif()
add_test(NAME docs.readme_cpp_example COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/readme_cpp_example.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs.readme_cpp_example PROPERTIES PASS_REGULAR_EXPRESSION "cmake: 3 lines.*cpp: [0-9]+ lines")
