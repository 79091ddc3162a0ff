file(GLOB PLGA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(plga-bench ${PLGA_CLI_SOURCES})
target_link_libraries(plga-bench PRIVATE plga::harness plga::perception plga::envs plga::lm PkgConfig::HDF5 plga_options)
