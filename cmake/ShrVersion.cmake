# The tool's version (project(... VERSION)) and the git commit the build is made from, as a
# generated header in the build tree (never the source tree). The commit is looked up at
# every build by a cheap step (WriteVersionInfo.cmake), which rewrites the header only when
# the commit changed, so a new commit needs no reconfigure and an unchanged one rebuilds
# nothing. Outside a git checkout (a release tarball) the commit is "unknown".
function(shr_version_info target)
  find_package(Git QUIET)
  set(dir ${CMAKE_BINARY_DIR}/generated/version)
  set(header ${dir}/shr_version_info.h)
  add_custom_target(${target}_version_info
    COMMAND ${CMAKE_COMMAND} -DGIT=${GIT_EXECUTABLE} -DSOURCE=${PROJECT_SOURCE_DIR}
            -DVERSION=${PROJECT_VERSION} -DTEMPLATE=${PROJECT_SOURCE_DIR}/cmake/shr_version_info.h.in
            -DOUT=${header} -P ${PROJECT_SOURCE_DIR}/cmake/WriteVersionInfo.cmake
    BYPRODUCTS ${header}
    COMMENT "Looking up the git commit"
    VERBATIM)
  add_dependencies(${target} ${target}_version_info)
  target_include_directories(${target} PRIVATE ${dir})
endfunction()
