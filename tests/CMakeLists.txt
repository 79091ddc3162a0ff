find_package(Catch2 REQUIRED)
include(Catch)

add_library(plga_test_main STATIC main.cpp)
target_link_libraries(plga_test_main PUBLIC Catch2::Catch2)

# plga_test(name SOURCES... DEPS...): one test executable, its Catch2 cases registered with ctest
function(plga_test name)
  cmake_parse_arguments(T "" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE plga_test_main ${T_DEPS} plga_options)
  target_compile_definitions(${name} PRIVATE PLGA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             PLGA_CLI="$<TARGET_FILE:plga-bench>")
  catch_discover_tests(${name} PROPERTIES ENVIRONMENT "LP_NUM_THREADS=0")
endfunction()

plga_test(test_core SOURCES core/test_rng.cpp DEPS plga::core)
plga_test(test_config SOURCES config/test_catalog.cpp config/test_fields.cpp config/test_scenario.cpp DEPS plga::config)
plga_test(test_sim SOURCES sim/test_suction.cpp DEPS plga::sim)
plga_test(test_render SOURCES render/test_textures.cpp render/test_renderer.cpp DEPS plga::render)
plga_test(test_perception SOURCES perception/test_captioner.cpp DEPS plga::perception plga::envs)
plga_test(test_envs SOURCES envs/test_pick.cpp envs/test_scenarios.cpp DEPS plga::envs plga::abstraction)
plga_test(test_abstraction SOURCES abstraction/test_methods.cpp DEPS plga::harness plga::envs)
plga_test(test_train_eval SOURCES harness/test_train_eval.cpp harness/test_external.cpp harness/test_golden.cpp DEPS plga::harness plga::envs)
plga_test(test_results SOURCES results/test_stats.cpp results/test_figures.cpp harness/test_experiment.cpp DEPS plga::results)
plga_test(test_cli SOURCES cli/test_cli.cpp cli/test_run.cpp cli/test_bad_input.cpp DEPS plga::render plga::core)
add_dependencies(test_cli plga-bench)
file(GLOB PLGA_LM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lm/*.cpp)
plga_test(test_lm SOURCES ${PLGA_LM_TESTS} DEPS plga::lm)
add_dependencies(test_lm plga-bench)  # the cache tests run the CLI
plga_test(test_policy SOURCES policy/test_policy.cpp DEPS plga::policy)

# the Python package, with Debian's pytest (tests/python)
if(PLGA_BUILD_PYTHON)
  add_test(NAME python_package COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_package PROPERTIES ENVIRONMENT
    "LP_NUM_THREADS=0;PYTHONPATH=${PLGA_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;PLGA_CLI=$<TARGET_FILE:plga-bench>"
    TIMEOUT 1500)
endif()

# the job array of docs/cluster.md on a one-node Slurm started by the test (root, slurm-wlm and munge:
# scripts/test.sh installs them)
add_test(NAME slurm_job_array COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/test_slurm.sh ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE:plga-bench>)
set_tests_properties(slurm_job_array PROPERTIES TIMEOUT 1800 COST 10000 ENVIRONMENT "LP_NUM_THREADS=0")  # started first: the longest

# the code follows .clang-format (Debian 12's clang-format 14)
find_program(PLGA_CLANG_FORMAT clang-format)
if(PLGA_CLANG_FORMAT)
  add_test(NAME clang_format WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
           COMMAND sh -c "find src envs tests bench -name '*.[ch]pp' | sort | xargs ${PLGA_CLANG_FORMAT} --dry-run --Werror")
endif()

# libFuzzer targets, each run for PLGA_FUZZ_SECONDS over its seeds and committed regression cases
if(PLGA_FUZZ)
  set(PLGA_FUZZ_SECONDS 60 CACHE STRING "Seconds each fuzz target runs under ctest")
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
  function(plga_fuzz name)
    cmake_parse_arguments(F "" "" "DEPS;SEEDS" ${ARGN})
    add_executable(${name} fuzz/${name}.cpp)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${name} PRIVATE ${F_DEPS} plga_options)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${name} PRIVATE PLGA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.sh $<TARGET_FILE:${name}>
             ${PLGA_FUZZ_SECONDS} ${F_SEEDS})
    set_tests_properties(${name} PROPERTIES TIMEOUT 900 ENVIRONMENT "LP_NUM_THREADS=0")
  endfunction()
  plga_fuzz(fuzz_scenario DEPS plga::config SEEDS ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_SOURCE_DIR}/data ${corpus}/scenario)
  plga_fuzz(fuzz_experiment DEPS plga::harness SEEDS ${PROJECT_SOURCE_DIR}/bench ${corpus}/experiment)
  plga_fuzz(fuzz_lm_reply DEPS plga::lm SEEDS ${corpus}/lm_reply)
  plga_fuzz(fuzz_cache_line DEPS plga::lm SEEDS ${corpus}/cache_line)
  plga_fuzz(fuzz_policy_file DEPS plga::policy SEEDS ${corpus}/policy_file)
endif()
