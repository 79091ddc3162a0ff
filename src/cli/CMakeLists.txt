file(GLOB PLGA_CLI_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(plga-bench ${PLGA_CLI_SOURCES})
target_include_directories(plga-bench PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(plga-bench PRIVATE plga::results plga::harness plga::perception plga::envs plga::lm PkgConfig::HDF5 plga_options)
