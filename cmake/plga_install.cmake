# cmake --install: the CLI, the module libraries and their headers, the data under share/plga-bench, an
# exported plga-benchConfig.cmake (find_package(plga-bench) gives plga::core ... plga::harness), and, with
# cpack -G DEB, a Debian package that depends on what scripts/setup.sh installs.
include(CMakePackageConfigHelpers)
get_property(plga_modules GLOBAL PROPERTY PLGA_MODULES)
set(plga_cmake_dir ${CMAKE_INSTALL_LIBDIR}/cmake/plga-bench)

install(TARGETS plga-bench RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS plga_torch LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/plga-bench)  # loaded by path (torch_library.cpp)
install(TARGETS ${plga_modules} plga_options EXPORT plga-benchTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(EXPORT plga-benchTargets NAMESPACE plga:: DESTINATION ${plga_cmake_dir})
configure_package_config_file(cmake/plga-benchConfig.cmake.in ${PROJECT_BINARY_DIR}/plga-benchConfig.cmake
                              INSTALL_DESTINATION ${plga_cmake_dir})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/plga-benchConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/plga-benchConfig.cmake ${PROJECT_BINARY_DIR}/plga-benchConfigVersion.cmake
              cmake/plga_dependencies.cmake DESTINATION ${plga_cmake_dir})

# share/plga-bench: what the binaries read (core/io.cpp share_dir); data/ holds the converted GloVe vectors
install(DIRECTORY assets scenarios DESTINATION ${CMAKE_INSTALL_DATADIR}/plga-bench)
install(DIRECTORY bench/ DESTINATION ${CMAKE_INSTALL_DATADIR}/plga-bench/bench FILES_MATCHING PATTERN "*.yaml"
        PATTERN ".fuzz-*" EXCLUDE PATTERN perf EXCLUDE)
install(FILES data/glove-100d.bin data/glove-100d.bin.sha256 DESTINATION ${CMAKE_INSTALL_DATADIR}/plga-bench/data OPTIONAL)
install(FILES LICENSE CITATION.cff README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/plga-bench)

if(PLGA_BUILD_PYTHON)
  set(PLGA_INSTALL_PYTHONDIR lib/python3/dist-packages CACHE STRING "Where cmake --install puts plga_bench")
  install(TARGETS plga_python LIBRARY DESTINATION ${PLGA_INSTALL_PYTHONDIR}/plga_bench)
  install(FILES src/python/plga_bench/__init__.py DESTINATION ${PLGA_INSTALL_PYTHONDIR}/plga_bench)
  # the installed package starts the installed CLI
  file(WRITE ${PROJECT_BINARY_DIR}/python-install/_build.py "CLI = \"${CMAKE_INSTALL_FULL_BINDIR}/plga-bench\"\n")
  install(FILES ${PROJECT_BINARY_DIR}/python-install/_build.py DESTINATION ${PLGA_INSTALL_PYTHONDIR}/plga_bench)
endif()

# the Debian package's Depends: the run-time packages scripts/setup.sh installs, read from its list
file(STRINGS scripts/packages-runtime.txt plga_deb_depends REGEX "^[a-z0-9]")
list(TRANSFORM plga_deb_depends REPLACE "[ \t]*#.*$" "")
list(JOIN plga_deb_depends ", " plga_deb_depends)
set(CPACK_PACKAGE_NAME plga-bench)
set(CPACK_PACKAGE_VENDOR "plga-bench")
set(CPACK_PACKAGE_CONTACT "plga-bench maintainers <plga-bench@localhost>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "Preference-conditioned language-guided abstraction benchmark (Bullet, OSMesa, libtorch)")
set(CPACK_PACKAGE_INSTALL_DIRECTORY plga-bench)
set(CPACK_RESOURCE_FILE_LICENSE ${PROJECT_SOURCE_DIR}/LICENSE)
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX ${CMAKE_INSTALL_PREFIX})  # scripts/test.sh configures /usr, as Debian packages are
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_DEPENDS "${plga_deb_depends}")
set(CPACK_DEBIAN_COMPRESSION_TYPE gzip)
include(CPack)
