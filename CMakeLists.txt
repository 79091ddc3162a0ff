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

include(GNUInstallDirs)
include(cmake/plga_dependencies.cmake)

# the git revision is recorded with every output, read at every build (cmake/build_info.cmake)
set(PLGA_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
add_custom_target(plga_build_info
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${PLGA_GENERATED_DIR}/plga_build_info.hpp
          -P ${PROJECT_SOURCE_DIR}/cmake/build_info.cmake
  BYPRODUCTS ${PLGA_GENERATED_DIR}/plga_build_info.hpp)

# The data the binaries read at run time, as installed under <prefix>/share/plga-bench: in the build tree,
# links into the sources beside build/ (core/io.cpp finds share/plga-bench above the running binary)
set(PLGA_SHARE_DIRS assets scenarios bench data)
file(MAKE_DIRECTORY ${PROJECT_BINARY_DIR}/share/plga-bench ${PROJECT_SOURCE_DIR}/data)
foreach(dir ${PLGA_SHARE_DIRS})
  file(CREATE_LINK ${PROJECT_SOURCE_DIR}/${dir} ${PROJECT_BINARY_DIR}/share/plga-bench/${dir} SYMBOLIC)
endforeach()

# plga_module(name [DIR dir] SOURCES... DEPS... [INTERNAL headers...]): one static library per module, aliased
# plga::name; its headers are installed, but for the INTERNAL ones (the module's own, for its tests). Its
# include path is build/include/<name>, which holds only the link <name> -> its sources, and the paths of the
# modules it links: a module that includes a header of one above it does not compile.
function(plga_module name)
  cmake_parse_arguments(M "" "DIR" "SOURCES;DEPS;INTERNAL" ${ARGN})
  if(NOT M_DIR)
    set(M_DIR ${CMAKE_CURRENT_SOURCE_DIR}/${name})
  endif()
  add_library(plga_${name} STATIC ${M_SOURCES})
  add_library(plga::${name} ALIAS plga_${name})
  set_target_properties(plga_${name} PROPERTIES EXPORT_NAME ${name})
  set(view ${PROJECT_BINARY_DIR}/include/${name})
  file(MAKE_DIRECTORY ${view})
  file(CREATE_LINK ${M_DIR} ${view}/${name} SYMBOLIC)
  target_include_directories(plga_${name} PUBLIC $<BUILD_INTERFACE:${view}>
                             $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}/plga-bench>)
  target_link_libraries(plga_${name} PUBLIC ${M_DEPS} PRIVATE plga_options)
  set(internal)
  foreach(header ${M_INTERNAL})
    list(APPEND internal PATTERN ${header} EXCLUDE)
  endforeach()
  install(DIRECTORY ${M_DIR}/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/plga-bench/${name} FILES_MATCHING PATTERN "*.hpp"
          ${internal})
  set_property(GLOBAL APPEND PROPERTY PLGA_MODULES plga_${name})
endfunction()

if(PLGA_BUILD_PYTHON)
  # Debian's interpreter, whose numpy and pytest setup.sh installs (not a pyenv or venv earlier on PATH)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 REQUIRED COMPONENTS Interpreter Development.Module)
  set(PLGA_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
  # the module is a shared object that links every plga library
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
endif()

add_subdirectory(src)
add_subdirectory(envs)
if(PLGA_BUILD_PYTHON)
  add_subdirectory(src/python)
endif()

include(cmake/plga_install.cmake)

if(PLGA_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PLGA_BUILD_BENCH)
  add_subdirectory(bench/perf)
endif()
