# The Python package plga_bench (docs/python.md): the C++ module _core beside the package's Python files in
# build/python/plga_bench, found with PYTHONPATH=build/python. Debian's python3 and pybind11-dev.
find_package(pybind11 2.10 CONFIG REQUIRED)
pybind11_add_module(plga_python MODULE NO_EXTRAS module.cpp language_model.cpp)
set_target_properties(plga_python PROPERTIES OUTPUT_NAME _core LIBRARY_OUTPUT_DIRECTORY ${PLGA_PYTHON_DIR}/plga_bench)
target_include_directories(plga_python PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(plga_python PRIVATE plga::harness plga::envs plga_options)
# the package's Python files, copied whenever they change
add_custom_command(OUTPUT ${PLGA_PYTHON_DIR}/plga_bench/__init__.py
  COMMAND ${CMAKE_COMMAND} -E copy ${CMAKE_CURRENT_SOURCE_DIR}/plga_bench/__init__.py ${PLGA_PYTHON_DIR}/plga_bench/__init__.py
  DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/plga_bench/__init__.py)
add_custom_target(plga_python_files ALL DEPENDS ${PLGA_PYTHON_DIR}/plga_bench/__init__.py)
# where the plga-bench executable is, for plga_bench.run (PLGA_CLI overrides it)
file(GENERATE OUTPUT ${PLGA_PYTHON_DIR}/plga_bench/_build.py CONTENT "CLI = \"$<TARGET_FILE:plga-bench>\"\n")
add_dependencies(plga_python plga_python_files plga-bench)
