# The installed package as other projects use it (cmake/ShrInstall.cmake): installed into a
# prefix, found by CMake and by pkg-config, moved, and the source tree added to a project.
# A consumer builds shr::core without libtorch or GL, and registers a face (N·T1·T2 = 360 moves).
set(out ${SHR_TEST_OUTPUT_DIR}/package)
set(prefix ${out}/prefix)
set(consumer ${CMAKE_CURRENT_SOURCE_DIR}/consumer)
set(registered "shr-studio ${PROJECT_VERSION}[^\n]*: 360 moves, s 0\\.[0-9]+ \\(initial 0\\.[0-9]+\\)\n")
# What the consumer links (its NEEDED entries) has no libtorch and no GL. (ldd would list
# libGLX: Debian's OpenCV core links it.)
set(no_torch_no_gl "! readelf -d register_one | grep NEEDED | grep -E 'libtorch|libc10|libGL|libEGL|libOpenGL|libglfw'")
# The add_subdirectory build compiles the engine again: through ccache where there is one.
if(SHR_CCACHE)
  set(launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${SHR_CCACHE} -DCMAKE_C_COMPILER_LAUNCHER=${SHR_CCACHE}")
endif()

add_test(NAME package.install COMMAND sh -c "rm -rf ${prefix} && ${CMAKE_COMMAND} --install ${CMAKE_BINARY_DIR} --prefix ${prefix} >/dev/null && ls ${prefix}/bin ${prefix}/lib/cmake/shr ${prefix}/lib/pkgconfig ${prefix}/share/shr-studio/assets")
set_tests_properties(package.install PROPERTIES FIXTURES_SETUP shr_installed
                     PASS_REGULAR_EXPRESSION "shr\nshr-studio\n.*shrConfig.cmake\nshrConfigVersion.cmake\n.*shrTargets.cmake\n.*shr.pc\n.*models")

add_test(NAME package.find_package
         COMMAND sh -c "rm -rf ${out}/find_package && ${CMAKE_COMMAND} -S ${consumer} -B ${out}/find_package -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_BUILD_TYPE=Release >/dev/null && ${CMAKE_COMMAND} --build ${out}/find_package >/dev/null && cd ${out}/find_package && ./register_one && ${no_torch_no_gl}")
set_tests_properties(package.find_package PROPERTIES FIXTURES_REQUIRED shr_installed
                     PASS_REGULAR_EXPRESSION "^${registered}$")

add_test(NAME package.pkg_config
         COMMAND sh -c "mkdir -p ${out}/pkg_config && cd ${out}/pkg_config && ${CMAKE_CXX_COMPILER} -std=c++17 -O1 ${consumer}/register_one.cpp -o register_one $(PKG_CONFIG_PATH=${prefix}/lib/pkgconfig pkg-config --cflags --libs shr) && ./register_one")
set_tests_properties(package.pkg_config PROPERTIES FIXTURES_REQUIRED shr_installed
                     PASS_REGULAR_EXPRESSION "^${registered}$")

# A copy of the prefix elsewhere keeps its defaults: the assets and the torch plugin are found
# beside the executable, not where the build or the configured prefix put them.
set(moved ${out}/moved)
add_test(NAME package.moved_prefix_keeps_its_defaults
         COMMAND sh -c "rm -rf ${moved} && cp -a ${prefix} ${moved} && cd / && env -u SHR_ASSET_DIR -u SHR_PLUGIN_DIR ${moved}/bin/shr --help | grep SHR_ASSET_DIR && env -u SHR_PLUGIN_DIR LD_DEBUG=files ${moved}/bin/shr bench --count 1 --detectors 2>&1 | grep -o 'file=[^ ]*libshr_torch.so' | sort -u")
set_tests_properties(package.moved_prefix_keeps_its_defaults PROPERTIES FIXTURES_REQUIRED shr_installed
                     PASS_REGULAR_EXPRESSION "SHR_ASSET_DIR [^\n]*now: ${moved}/share/shr-studio/assets\\)\nfile=${moved}/lib/shr-studio/libshr_torch.so\n$")

# The source tree added to a project builds the engine without the optional parts (a build of
# its own, unoptimised to save minutes).
add_test(NAME package.add_subdirectory
         COMMAND sh -c "export CCACHE_BASEDIR=${PROJECT_SOURCE_DIR} CCACHE_NOHASHDIR=1; ${CMAKE_COMMAND} -S ${consumer} -B ${out}/add_subdirectory -G Ninja -DSHR_SOURCE_DIR=${PROJECT_SOURCE_DIR} -DCMAKE_BUILD_TYPE=Debug ${launcher} >/dev/null && ${CMAKE_COMMAND} --build ${out}/add_subdirectory --target register_one >/dev/null && cd ${out}/add_subdirectory && ./register_one && ${no_torch_no_gl}")
set_tests_properties(package.add_subdirectory PROPERTIES TIMEOUT 1800
                     PASS_REGULAR_EXPRESSION "^${registered}$")
