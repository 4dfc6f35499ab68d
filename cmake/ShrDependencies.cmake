# Every dependency comes from a Debian package (scripts/setup.sh installs them); the optional
# parts' only where they are built (SHR_BUILD_VIEWER, SHR_WITH_TORCH, SHR_WITH_DLIB).
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs objdetect)
find_package(assimp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(EXPAT REQUIRED)  # the CVAT XML reader
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
# The report's plots (libplplot-dev; its PNG device is in plplot-driver-cairo).
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET plplot)
if(SHR_WITH_TORCH)
  find_package(Torch REQUIRED)
  # Debian's libtorch is built on libgloo; the headers of c10d's Gloo process group include
  # Gloo's (libgloo-dev).
  find_path(GLOO_INCLUDE_DIR gloo/algorithm.h)
  if(NOT GLOO_INCLUDE_DIR)
    message(FATAL_ERROR "Gloo's headers (gloo/algorithm.h) are missing: install libgloo-dev "
                        "(scripts/setup.sh does), or configure with -DSHR_WITH_TORCH=OFF")
  endif()
endif()
if(SHR_WITH_DLIB)
  find_package(dlib REQUIRED)
endif()
if(SHR_BUILD_VIEWER)
  find_package(glfw3 3.3 REQUIRED)
  find_package(OpenGL REQUIRED COMPONENTS OpenGL EGL)
  # libimgui-dev ships a static library with the GLFW and OpenGL3 backends, and no CMake config.
  pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
endif()
