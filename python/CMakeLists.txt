# The Python module `shr` (pybind11): ${CMAKE_BINARY_DIR}/python/shr.<abi>.so, imported with
# PYTHONPATH=build/python (python/README.md). It links shr_core only, never libtorch, GL or
# ImGui, and is built for Debian's interpreter, whose NumPy and pytest the tests use.
if(EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The interpreter the module is built for")
endif()
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND)
  message(FATAL_ERROR "pybind11 was not found: install pybind11-dev (scripts/setup.sh installs it), "
                      "or configure with -DSHR_BUILD_PYTHON=OFF")
endif()

file(GLOB shr_python_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (the static stages it links are no LTO objects) and no stripping.
pybind11_add_module(shr_python MODULE NO_EXTRAS ${shr_python_sources})
set_target_properties(shr_python PROPERTIES OUTPUT_NAME shr
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_compile_options(shr_python PRIVATE -Wall -Wextra)
target_link_libraries(shr_python PRIVATE shr_core)
# Installed where Debian's interpreter looks under a prefix (/usr/local/lib/python3.11/dist-packages
# is on its path); elsewhere PYTHONPATH names the folder.
set(SHR_INSTALL_PYTHON_DIR lib/python${Python_VERSION_MAJOR}.${Python_VERSION_MINOR}/dist-packages
    CACHE STRING "Where the Python module is installed, under the prefix")
install(TARGETS shr_python LIBRARY DESTINATION ${SHR_INSTALL_PYTHON_DIR})

if(SHR_BUILD_TESTS)
  # This folder is added before the top level enables testing (after app/, before tests/).
  enable_testing()
  # One CTest test per pytest file, run on the module just built, with the `shr` command for
  # the C++ side of the comparisons; nothing is written into the source tree.
  file(GLOB shr_python_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_*.py)
  foreach(test_file ${shr_python_tests})
    get_filename_component(name ${test_file} NAME_WE)
    string(REGEX REPLACE "^test_" "" name ${name})
    add_test(NAME python.${name}
             COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${test_file})
    set_tests_properties(python.${name} PROPERTIES ENVIRONMENT
        "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PYTHONDONTWRITEBYTECODE=1;SHR_CLI=$<TARGET_FILE:shr>;SHR_README=${PROJECT_SOURCE_DIR}/README.md")
  endforeach()
endif()
