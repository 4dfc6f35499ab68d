# The installed package: `cmake --install build --prefix P` puts
#   P/bin/                          shr, shr-studio
#   P/lib/                          the static libraries of shr::core, shr::learn, shr::dlib
#   P/lib/shr-studio/               the torch plugin (libshr_torch.so)
#   P/include/shr/<stage>/          the public headers
#   P/share/shr-studio/assets/      the shipped models, networks and tables
#   P/lib/cmake/shr/                shrConfig.cmake, its version file and the exported targets
#   P/lib/pkgconfig/shr.pc          shr::core for pkg-config
#   P/share/man/man1/, P/share/bash-completion/completions/
# find_package(shr) gives shr::core (and shr::<stage>); COMPONENTS learn and dlib add shr::learn
# (libtorch) and shr::dlib. The shaders are compiled into the viewer: there are none to install.
include(CMakePackageConfigHelpers)

set(SHR_INSTALL_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/shr)

# shr_install_targets(EXPORT_SET target...): installs the libraries and adds them to the export
# set written to shr::<EXPORT_SET>Targets.cmake (shrTargets.cmake for the core).
function(shr_install_targets export_set)
  install(TARGETS ${ARGN} EXPORT ${export_set}
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
          INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  set_property(GLOBAL APPEND PROPERTY SHR_EXPORT_SETS ${export_set})
endfunction()

# shr_install_headers(stage...): the stages' public headers, shr/<stage>/*.h.
function(shr_install_headers)
  foreach(stage ${ARGN})
    install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/${stage}/include/ TYPE INCLUDE)
  endforeach()
endfunction()

# The package files; called once every target is defined.
function(shr_install_package)
  get_property(export_sets GLOBAL PROPERTY SHR_EXPORT_SETS)
  list(REMOVE_DUPLICATES export_sets)
  foreach(set ${export_sets})
    if(set STREQUAL "shr")
      set(file shrTargets.cmake)
    else()
      string(REPLACE "shr_" "" component ${set})
      set(file shr-${component}Targets.cmake)
    endif()
    install(EXPORT ${set} NAMESPACE shr:: FILE ${file} DESTINATION ${SHR_INSTALL_CMAKE_DIR})
  endforeach()
  configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/shrConfig.cmake.in
    ${PROJECT_BINARY_DIR}/package/shrConfig.cmake INSTALL_DESTINATION ${SHR_INSTALL_CMAKE_DIR}
    PATH_VARS CMAKE_INSTALL_INCLUDEDIR SHR_INSTALL_ASSET_DIR)
  # 0.x: a minor version may change the interface.
  write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/shrConfigVersion.cmake
    COMPATIBILITY SameMinorVersion)
  install(FILES ${PROJECT_BINARY_DIR}/package/shrConfig.cmake
                ${PROJECT_BINARY_DIR}/package/shrConfigVersion.cmake
          DESTINATION ${SHR_INSTALL_CMAKE_DIR})
  set(SHR_PC_CFLAGS "")
  if(SHR_NATIVE)
    set(SHR_PC_CFLAGS -march=native)  # core/CMakeLists.txt says why
  endif()
  file(RELATIVE_PATH shr_pc_to_prefix ${CMAKE_INSTALL_FULL_LIBDIR}/pkgconfig ${CMAKE_INSTALL_PREFIX})
  configure_file(${PROJECT_SOURCE_DIR}/cmake/shr.pc.in ${PROJECT_BINARY_DIR}/package/shr.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/package/shr.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
  install(DIRECTORY ${PROJECT_SOURCE_DIR}/assets/ DESTINATION ${SHR_INSTALL_ASSET_DIR}
          PATTERN screenshots EXCLUDE PATTERN figures EXCLUDE)
endfunction()
