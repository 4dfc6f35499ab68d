# shr_core: the SHR engine. No OpenGL, no ImGui, no windowing.
add_library(shr_core
  src/alignment_score.cpp
  src/bfm2009_loader.cpp
  src/bfm2017_loader.cpp
  src/confidence_maps.cpp
  src/contour.cpp
  src/detector_model.cpp
  src/face_detection.cpp
  src/face_model.cpp
  src/face_model_io.cpp
  src/face_view.cpp
  src/hypothesis.cpp
  src/ibug_pts.cpp
  src/lambda_selection.cpp
  src/landmark_layout.cpp
  src/landmark_sidecar.cpp
  src/landmark_table.cpp
  src/mediapipe_face.cpp
  src/mesh_loader.cpp
  src/metrics.cpp
  src/npy.cpp
  src/occluders.cpp
  src/parallel.cpp
  src/policy.cpp
  src/policy_network.cpp
  src/projected_model.cpp
  src/refinement.cpp
  src/sample.cpp
  src/sample_io.cpp
  src/sensible_points.cpp
  src/software_renderer.cpp
  src/state_descriptor.cpp
  src/synthetic_world.cpp
  src/trace_io.cpp
  src/visibility.cpp
  src/visibility_features.cpp
  src/weak_perspective.cpp
)
target_include_directories(shr_core PUBLIC include PRIVATE src ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(shr_core PRIVATE
  SHR_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets")
target_compile_options(shr_core PRIVATE -Wall -Wextra)
target_link_libraries(shr_core
  PUBLIC Eigen3::Eigen opencv_core opencv_imgproc opencv_imgcodecs opencv_objdetect
  PRIVATE assimp::assimp nlohmann_json::nlohmann_json ${HDF5_C_LIBRARIES} PkgConfig::MATIO
          Threads::Threads)

# shr_learn: what trains in libtorch. Apart from shr_core because loading libtorch costs a
# process ~0.7 s at start: the viewer and inference (policy_network.h) do without it.
add_library(shr_learn src/detector_network.cpp src/detector_training.cpp src/feature_layer.cpp
  src/photo_sample.cpp
  src/policy_training.cpp src/torchscript_detector.cpp)
target_include_directories(shr_learn PUBLIC include)
target_compile_options(shr_learn PRIVATE -Wall -Wextra)
target_link_libraries(shr_learn PUBLIC shr_core PRIVATE ${TORCH_LIBRARIES} nlohmann_json::nlohmann_json)

# shr_dlib: dlib's 68-point shape predictor, the landmark baseline (dlib_landmarks.h).
add_library(shr_dlib src/dlib_landmarks.cpp)
target_include_directories(shr_dlib PUBLIC include)
target_compile_options(shr_dlib PRIVATE -Wall -Wextra)
target_link_libraries(shr_dlib PUBLIC Eigen3::Eigen opencv_core PRIVATE dlib::dlib)
