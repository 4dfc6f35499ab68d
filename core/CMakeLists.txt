# core: the SHR engine, in stage folders that stack (see core/README.md). No OpenGL, no ImGui,
# no windowing. Each stage is a static library whose public include folder holds
# shr/<stage>/; it links only the stages below it, so including a header from a stage above
# does not compile. Sources are the stage's src/*.cpp.

# shr_stage(NAME [USES stage...] [PUBLIC lib...] [PRIVATE lib...])
function(shr_stage name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "USES;PUBLIC;PRIVATE")
  file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src/*.cpp)
  add_library(shr_${name} STATIC ${sources})
  target_include_directories(shr_${name} PUBLIC ${name}/include PRIVATE ${name}/src)
  target_compile_options(shr_${name} PRIVATE -Wall -Wextra)
  list(TRANSFORM arg_USES PREPEND shr_)
  target_link_libraries(shr_${name} PUBLIC ${arg_USES} ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
endfunction()

# shr_core: the engine without libtorch or dlib.
shr_stage(common PRIVATE Threads::Threads ${CMAKE_DL_LIBS})
target_compile_definitions(shr_common PRIVATE SHR_SOURCE_ASSET_DIR="${PROJECT_SOURCE_DIR}/assets"
                                              SHR_PLUGIN_BUILD_DIR="${SHR_PLUGIN_DIR}")
include(ShrVersion)
shr_version_info(shr_common)
# The JSON reader every file format's reader uses (common/json/): linked privately, so that
# nlohmann::json stays out of the public headers.
add_library(shr_json STATIC common/json/json_file.cpp common/json/tool_provenance.cpp)
target_include_directories(shr_json PUBLIC common/json)
target_compile_options(shr_json PRIVATE -Wall -Wextra)
target_link_libraries(shr_json PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen PRIVATE shr_common)
shr_stage(model USES common PUBLIC Eigen3::Eigen opencv_core opencv_imgproc
          PRIVATE assimp::assimp shr_json ${HDF5_C_LIBRARIES} PkgConfig::MATIO)
target_include_directories(shr_model PRIVATE ${HDF5_C_INCLUDE_DIRS})
find_package(EXPAT REQUIRED)  # the CVAT XML reader
shr_stage(data USES model PUBLIC opencv_imgcodecs opencv_objdetect PRIVATE shr_json EXPAT::EXPAT)
shr_stage(synthetic USES data PRIVATE shr_json)
shr_stage(registration USES data PRIVATE shr_json)
shr_stage(evaluation USES registration PRIVATE shr_json)
# detection: the user's FP-net and NFP-net, run in libtorch through the torch plugin.
shr_stage(detection USES data PRIVATE shr_json)
# report: the figures drawn with PLplot (its global state stays behind plot.h).
shr_stage(report USES evaluation PRIVATE shr_json PkgConfig::PLPLOT)
add_library(shr_core INTERFACE)
target_link_libraries(shr_core INTERFACE shr_report shr_synthetic shr_detection)

# shr_learn: what needs libtorch (training, and the torch runtime the networks run on). Apart
# from shr_core because loading libtorch costs a process ~0.6 s of CPU: only the torch plugin
# (app/, libshr_torch.so) and the tests of training link it; the executables load the plugin
# when a network runs or a training starts.
shr_stage(learn USES core PRIVATE ${TORCH_LIBRARIES} shr_json)

# shr_dlib: dlib's face detector and 68-point shape predictor, the landmark baseline.
shr_stage(baselines USES data PRIVATE dlib::dlib)
add_library(shr_dlib ALIAS shr_baselines)
