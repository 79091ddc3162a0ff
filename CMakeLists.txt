cmake_minimum_required(VERSION 3.25)
project(plga_bench VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(PLGA_WERROR "Treat compiler warnings as errors" OFF)
option(PLGA_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(PLGA_BUILD_TESTS "Build the Catch2 tests" ${PROJECT_IS_TOP_LEVEL})
option(PLGA_BUILD_BENCH "Build the bench/perf microbenchmarks" ${PROJECT_IS_TOP_LEVEL})
option(PLGA_BUILD_PYTHON "Build the Python package plga_bench (pybind11)" ${PROJECT_IS_TOP_LEVEL})
option(PLGA_FUZZ "Build the libFuzzer targets of tests/fuzz (clang only; instruments every plga target)" OFF)

# warnings and sanitizers reach every plga target through this interface library
add_library(plga_options INTERFACE)
target_compile_options(plga_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion)
if(PLGA_WERROR)
  target_compile_options(plga_options INTERFACE -Werror)
endif()
if(PLGA_SANITIZE)
  target_compile_options(plga_options INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer)
  target_link_options(plga_options INTERFACE -fsanitize=address,undefined)
endif()
if(PLGA_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "PLGA_FUZZ needs clang's libFuzzer: configure with CXX=clang++")
  endif()
  target_compile_options(plga_options INTERFACE -fsanitize=fuzzer-no-link)
endif()

find_package(Bullet REQUIRED)          # CMake's FindBullet: Debian's CONFIG package has broken paths
# OpenCV: Debian's per-module -dev packages (a fraction of libopencv-dev) ship no CMake config
find_package(OpenCV QUIET COMPONENTS core imgproc imgcodecs)
if(NOT OpenCV_FOUND)
  find_path(OPENCV_INCLUDE_DIR opencv2/core.hpp PATH_SUFFIXES opencv4 REQUIRED)
  foreach(m core imgproc imgcodecs)
    find_library(OPENCV_${m}_LIBRARY opencv_${m} REQUIRED)
    add_library(opencv_${m} UNKNOWN IMPORTED)
    set_target_properties(opencv_${m} PROPERTIES IMPORTED_LOCATION ${OPENCV_${m}_LIBRARY}
                          INTERFACE_INCLUDE_DIRECTORIES ${OPENCV_INCLUDE_DIR})
  endforeach()
endif()
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json REQUIRED)
find_package(Boost 1.74 REQUIRED)      # Boost.Math, header-only: the t distribution of the Welch tests
find_package(OpenSSL REQUIRED)
find_package(CURL REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# plga-bench export --format hdf5: Debian's serial libhdf5-dev (pkg-config; FindHDF5 needs a C compiler)
pkg_check_modules(HDF5 REQUIRED IMPORTED_TARGET hdf5)
# libtorch-dev's config lives in /usr/lib/<arch>/cmake/Torch, on CMake's default search path; only
# src/policy links it (privately), so no other target sees torch headers
find_package(Torch REQUIRED)

# the git revision is recorded with every output, read at every build (cmake/build_info.cmake)
set(PLGA_GENERATED_DIR ${CMAKE_BINARY_DIR}/generated)
add_custom_target(plga_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${CMAKE_SOURCE_DIR} -DOUTPUT=${PLGA_GENERATED_DIR}/plga_build_info.hpp
          -P ${CMAKE_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${PLGA_GENERATED_DIR}/plga_build_info.hpp)

# plga_module(name SOURCES... DEPS...): one static library per module, aliased plga::name
function(plga_module name)
  cmake_parse_arguments(M "" "DIR" "SOURCES;DEPS" ${ARGN})
  add_library(plga_${name} STATIC ${M_SOURCES})
  add_library(plga::${name} ALIAS plga_${name})
  target_include_directories(plga_${name} PUBLIC ${CMAKE_SOURCE_DIR}/src ${CMAKE_SOURCE_DIR})
  target_link_libraries(plga_${name} PUBLIC ${M_DEPS} PRIVATE plga_options)
endfunction()

if(PLGA_BUILD_PYTHON)
  # Debian's interpreter, whose numpy and pytest setup.sh installs (not a pyenv or venv earlier on PATH)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PLGA_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
  # the module is a shared object that links every plga library
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_subdirectory(src)
add_subdirectory(envs)
if(PLGA_BUILD_PYTHON)
  add_subdirectory(src/python)
endif()

if(PLGA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PLGA_BUILD_BENCH)
  add_subdirectory(bench/perf)
endif()
