cmake_minimum_required(VERSION 3.25)
project(shr_studio VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(SHR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SHR_BUILD_PYTHON "Build the Python module shr (python/; needs pybind11-dev)" ON)
option(SHR_NATIVE "Compile for this machine's instruction set (-march=native): faster, but the
       binaries may not run on another processor (scripts/build.sh turns it on)" OFF)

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
# Where the build puts the torch plugin: beside the executables.
set(SHR_PLUGIN_DIR ${CMAKE_BINARY_DIR}/app)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(ShrDependencies)
include(ShrSanitizers)

add_subdirectory(core)
add_subdirectory(ui)
add_subdirectory(app)
# Not in sanitized or fuzz builds: a sanitized module cannot be loaded into an unsanitized
# interpreter.
if(SHR_BUILD_PYTHON AND NOT SHR_SANITIZE AND NOT SHR_FUZZ)
  add_subdirectory(python)
endif()
if(SHR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
