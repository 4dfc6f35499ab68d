# A program of another project on the engine, as its users build it: against the installed
# package (find_package), or with the engine's source tree added (-DSHR_SOURCE_DIR=...).
cmake_minimum_required(VERSION 3.25)
project(shr_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)

if(SHR_SOURCE_DIR)
  # The libraries and the command line only: no viewer, no libtorch, no dlib.
  set(SHR_BUILD_VIEWER OFF)
  set(SHR_WITH_TORCH OFF)
  set(SHR_WITH_DLIB OFF)
  add_subdirectory(${SHR_SOURCE_DIR} shr)
else()
  find_package(shr 0.1 REQUIRED)
endif()

add_executable(register_one register_one.cpp)
target_link_libraries(register_one PRIVATE shr::core)
