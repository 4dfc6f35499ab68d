cmake_minimum_required(VERSION 3.25)
project(shr_studio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

# What to build. A project that adds this one with add_subdirectory gets the libraries and the
# command line, without the tests and the Python module.
option(SHR_BUILD_VIEWER "The viewer shr-studio and its library (GLFW, OpenGL, EGL, Dear ImGui)" ON)
option(SHR_WITH_TORCH "libtorch: the torch plugin that runs FP-net and NFP-net and trains, and shr::learn" ON)
option(SHR_WITH_DLIB "dlib's landmark baseline, shr::dlib (without it, the baseline says it is not built)" ON)
option(SHR_BUILD_TESTS "Build the GoogleTest suite (needs the viewer, libtorch and dlib)" ${PROJECT_IS_TOP_LEVEL})
option(SHR_BUILD_PYTHON "Build the Python module shr (python/; needs pybind11-dev)" ${PROJECT_IS_TOP_LEVEL})
option(SHR_NATIVE "Compile for this machine's instruction set (-march=native): faster, but the
       binaries may not run on another processor (scripts/build.sh turns it on)" OFF)
if(SHR_BUILD_TESTS AND NOT (SHR_BUILD_VIEWER AND SHR_WITH_TORCH AND SHR_WITH_DLIB))
  message(FATAL_ERROR "SHR_BUILD_TESTS: the suite tests the viewer, libtorch and dlib, so it needs "
                      "SHR_BUILD_VIEWER, SHR_WITH_TORCH and SHR_WITH_DLIB on; configure with "
                      "-DSHR_BUILD_TESTS=OFF to build without them")
endif()

# ccache when it is installed (scripts/setup.sh installs it), with paths taken relative to the
# source tree, so that another clone of the same commit (CI's) hits the cache.
find_program(SHR_CCACHE ccache)
if(SHR_CCACHE AND PROJECT_IS_TOP_LEVEL AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(launcher env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1 ${SHR_CCACHE})
  set(CMAKE_C_COMPILER_LAUNCHER ${launcher})
  set(CMAKE_CXX_COMPILER_LAUNCHER ${launcher})
endif()

# -O3 in the optimised builds (CMake's default for RelWithDebInfo is -O2): the registration's
# inner loops vectorise.
foreach(config RELWITHDEBINFO RELEASE)
  string(REGEX REPLACE "-O[0-9s]" "-O3" CMAKE_CXX_FLAGS_${config} "${CMAKE_CXX_FLAGS_${config}}")
endforeach()
if(SHR_NATIVE)
  add_compile_options(-march=native)
endif()

# Every static library also goes into the torch plugin (a shared module): position-independent
# code, without the interposition that would keep calls within a library from inlining.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
add_compile_options(-fno-semantic-interposition)

# Where things go when installed (cmake/ShrInstall.cmake), and where the build puts the torch
# plugin: beside the executables.
include(GNUInstallDirs)
set(SHR_INSTALL_ASSET_DIR ${CMAKE_INSTALL_DATADIR}/shr-studio/assets)
set(SHR_INSTALL_FULL_ASSET_DIR ${CMAKE_INSTALL_FULL_DATADIR}/shr-studio/assets)
set(SHR_INSTALL_PLUGIN_DIR ${CMAKE_INSTALL_LIBDIR}/shr-studio)
set(SHR_INSTALL_FULL_PLUGIN_DIR ${CMAKE_INSTALL_FULL_LIBDIR}/shr-studio)
set(SHR_PLUGIN_DIR ${CMAKE_BINARY_DIR}/app)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ShrDependencies)
include(ShrSanitizers)
include(ShrInstall)

add_subdirectory(core)
if(SHR_BUILD_VIEWER)
  add_subdirectory(ui)
endif()
add_subdirectory(app)
# Not in sanitized or fuzz builds: a sanitized module cannot be loaded into an unsanitized
# interpreter.
if(SHR_BUILD_PYTHON AND NOT SHR_SANITIZE AND NOT SHR_FUZZ)
  add_subdirectory(python)
endif()
shr_install_package()
if(SHR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
