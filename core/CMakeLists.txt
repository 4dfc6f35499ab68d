# core: the SHR engine, in stage folders that stack (see core/README.md). No OpenGL, no ImGui,
# no windowing. Each stage is a static library whose public include folder holds
# shr/<stage>/; it links only the stages below it, so including a header from a stage above
# does not compile. Sources are the stage's src/*.cpp. Every stage is installed and exported
# as shr::<stage> (cmake/ShrInstall.cmake).

# shr_stage(NAME [SOURCES file...] [USES stage...] [PUBLIC lib...] [PRIVATE lib...])
# SOURCES replaces the stage's src/*.cpp (a build without a dependency swaps a source).
function(shr_stage name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;USES;PUBLIC;PRIVATE")
  set(sources ${arg_SOURCES})
  if(NOT sources)
    file(GLOB sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${name}/src/*.cpp)
  endif()
  add_library(shr_${name} STATIC ${sources})
  add_library(shr::${name} ALIAS shr_${name})
  set_target_properties(shr_${name} PROPERTIES EXPORT_NAME ${name})
  target_include_directories(shr_${name}
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/${name}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${name}/src)
  target_compile_options(shr_${name} PRIVATE -Wall -Wextra)
  list(TRANSFORM arg_USES PREPEND shr_)
  target_link_libraries(shr_${name} PUBLIC ${arg_USES} ${arg_PUBLIC} PRIVATE ${arg_PRIVATE})
endfunction()

# shr_core: the engine without libtorch or dlib.
shr_stage(common PRIVATE Threads::Threads ${CMAKE_DL_LIBS})
# Eigen's fixed-size types are aligned for the instruction set, so code compiled for another one
# corrupts them: what links a -march=native build is compiled with it too (shr.pc says so too).
if(SHR_NATIVE)
  target_compile_options(shr_common INTERFACE -march=native)
endif()
# Where the assets and the plugins are (asset_dir.h, plugin.h): beside an installed executable
# (relative, so that a moved prefix keeps them), the build tree, the configured prefix.
file(RELATIVE_PATH shr_assets_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${SHR_INSTALL_FULL_ASSET_DIR})
file(RELATIVE_PATH shr_plugins_from_bin ${CMAKE_INSTALL_FULL_BINDIR} ${SHR_INSTALL_FULL_PLUGIN_DIR})
set_source_files_properties(common/src/asset_dir.cpp PROPERTIES COMPILE_DEFINITIONS
  "SHR_SOURCE_ASSET_DIR=\"${PROJECT_SOURCE_DIR}/assets\";SHR_ASSETS_FROM_BIN=\"${shr_assets_from_bin}\";SHR_INSTALLED_ASSET_DIR=\"${SHR_INSTALL_FULL_ASSET_DIR}\"")
set_source_files_properties(common/src/plugin.cpp PROPERTIES COMPILE_DEFINITIONS
  "SHR_PLUGIN_BUILD_DIR=\"${SHR_PLUGIN_DIR}\";SHR_PLUGINS_FROM_BIN=\"${shr_plugins_from_bin}\";SHR_INSTALLED_PLUGIN_DIR=\"${SHR_INSTALL_FULL_PLUGIN_DIR}\"")
include(ShrVersion)
shr_version_info(shr_common)
# The JSON reader every file format's reader uses (common/json/): linked privately, so that
# nlohmann::json stays out of the public headers.
add_library(shr_json STATIC common/json/json_file.cpp common/json/tool_provenance.cpp)
set_target_properties(shr_json PROPERTIES EXPORT_NAME json)
target_include_directories(shr_json PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/common/json>)
target_compile_options(shr_json PRIVATE -Wall -Wextra)
target_link_libraries(shr_json PUBLIC nlohmann_json::nlohmann_json Eigen3::Eigen PRIVATE shr_common)
shr_stage(model USES common PUBLIC Eigen3::Eigen opencv_core opencv_imgproc
          PRIVATE assimp::assimp shr_json ${HDF5_C_LIBRARIES} PkgConfig::MATIO)
# HDF5 by its files, not FindHDF5's target: a project that links the installed package then needs
# no FindHDF5 (which needs the C language enabled).
target_include_directories(shr_model PRIVATE ${HDF5_C_INCLUDE_DIRS})
shr_stage(data USES model PUBLIC opencv_imgcodecs opencv_objdetect PRIVATE shr_json EXPAT::EXPAT)
shr_stage(synthetic USES data PRIVATE shr_json)
shr_stage(registration USES data PRIVATE shr_json)
shr_stage(evaluation USES registration PRIVATE shr_json)
# detection: the user's FP-net and NFP-net, run in libtorch through the torch plugin.
shr_stage(detection USES data PRIVATE shr_json)
set_source_files_properties(detection/src/torch_runtime.cpp PROPERTIES COMPILE_DEFINITIONS
                            SHR_WITH_TORCH=$<BOOL:${SHR_WITH_TORCH}>)
# report: the figures drawn with PLplot (its global state stays behind plot.h).
shr_stage(report USES evaluation PRIVATE shr_json PkgConfig::PLPLOT)
add_library(shr_core INTERFACE)
add_library(shr::core ALIAS shr_core)
set_target_properties(shr_core PROPERTIES EXPORT_NAME core)
target_link_libraries(shr_core INTERFACE shr_report shr_synthetic shr_detection)
shr_install_targets(shr shr_common shr_json shr_model shr_data shr_synthetic shr_registration
                    shr_evaluation shr_detection shr_report shr_core)
shr_install_headers(common model data synthetic registration evaluation detection report)

# shr_learn: what needs libtorch (training, and the torch runtime the networks run on). Apart
# from shr_core because loading libtorch costs a process ~0.6 s of CPU: only the torch plugin
# (app/, libshr_torch.so) and the tests of training link it; the executables load the plugin
# when a network runs or a training starts.
if(SHR_WITH_TORCH)
  shr_stage(learn USES core PRIVATE ${TORCH_LIBRARIES} shr_json)
  # c10d's Gloo process group (process_group.h): libtorch has it, its headers need Gloo's.
  target_include_directories(shr_learn PRIVATE ${GLOO_INCLUDE_DIR})
  set_source_files_properties(learn/src/process_group.cpp PROPERTIES COMPILE_DEFINITIONS USE_C10D_GLOO)
  shr_install_targets(shr_learn shr_learn)
  shr_install_headers(learn)
endif()

# shr_dlib: dlib's face detector and 68-point shape predictor, the landmark baseline. Without
# dlib (SHR_WITH_DLIB=OFF) the same interface says so when it is used.
if(SHR_WITH_DLIB)
  shr_stage(baselines PRIVATE dlib::dlib USES data)
else()
  shr_stage(baselines USES data SOURCES baselines/src/dlib_baseline.cpp baselines/src/face_detectors.cpp
             baselines/without_dlib/dlib_unavailable.cpp)
endif()
add_library(shr_dlib ALIAS shr_baselines)
add_library(shr::dlib ALIAS shr_baselines)
set_target_properties(shr_baselines PROPERTIES EXPORT_NAME dlib)
shr_install_targets(shr_dlib shr_baselines)
shr_install_headers(baselines)
