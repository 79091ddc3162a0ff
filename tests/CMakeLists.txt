find_package(Catch2 REQUIRED)
include(Catch)

add_library(plga_test_main STATIC main.cpp)
target_link_libraries(plga_test_main PUBLIC Catch2::Catch2)

# what the sanitized lane of scripts/test.sh builds: the executables of the tests labelled sanitize, the fuzzers
add_custom_target(plga_sanitize_lane)

# plga_test(name SOURCES... DEPS... [SANITIZE]): one test executable, its Catch2 cases registered with ctest.
# A case tagged [slow] is labelled `slow`, every other `fast` (ctest -L fast: the edit loop); SANITIZE
# labels the executable's cases `sanitize` too: those the sanitized lane of scripts/test.sh runs.
function(plga_test name)
  cmake_parse_arguments(T "SANITIZE" "" "SOURCES;DEPS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE plga_test_main ${T_DEPS} plga_options)
  target_compile_definitions(${name} PRIVATE PLGA_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                             PLGA_CLI="$<TARGET_FILE:plga-bench>")
  catch_discover_tests(${name} TEST_SPEC "~[slow]" TEST_LIST ${name}_fast PROPERTIES LABELS fast ENVIRONMENT "LP_NUM_THREADS=0")
  catch_discover_tests(${name} TEST_SPEC "[slow]" TEST_LIST ${name}_slow PROPERTIES LABELS slow ENVIRONMENT "LP_NUM_THREADS=0")
  if(T_SANITIZE)  # read after the discovered lists (a label list cannot pass through catch_discover_tests)
    add_dependencies(plga_sanitize_lane ${name})
    set(file ${CMAKE_CURRENT_BINARY_DIR}/${name}_sanitize.cmake)
    file(WRITE ${file} "foreach(speed fast slow)\n  if(${name}_\${speed})\n"
                       "    set_tests_properties(\${${name}_\${speed}} PROPERTIES LABELS \"\${speed};sanitize\")\n"
                       "  endif()\nendforeach()\n")
    set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${file})
  endif()
endfunction()

plga_test(test_core SOURCES core/test_rng.cpp core/test_json.cpp DEPS plga::core SANITIZE)
plga_test(test_config SOURCES config/test_catalog.cpp config/test_fields.cpp config/test_scenario.cpp DEPS plga::config SANITIZE)
plga_test(test_sim SOURCES sim/test_suction.cpp DEPS plga::sim)
plga_test(test_render SOURCES render/test_textures.cpp render/test_renderer.cpp DEPS plga::render)
plga_test(test_perception SOURCES perception/test_captioner.cpp DEPS plga::perception plga::envs)
plga_test(test_envs SOURCES envs/test_pick.cpp envs/test_scenarios.cpp DEPS plga::envs plga::abstraction)
plga_test(test_abstraction SOURCES abstraction/test_methods.cpp DEPS plga::harness plga::envs)
plga_test(test_train_eval SOURCES harness/test_train_eval.cpp harness/test_external.cpp harness/test_golden.cpp DEPS plga::harness plga::envs)
plga_test(test_results SOURCES results/test_stats.cpp results/test_figures.cpp harness/test_experiment.cpp harness/test_run_dir.cpp DEPS plga::results SANITIZE)
plga_test(test_cli SOURCES cli/test_cli.cpp cli/test_run.cpp cli/test_bad_input.cpp cli/test_check.cpp DEPS plga::render plga::core SANITIZE)
add_dependencies(test_cli plga-bench)
file(GLOB PLGA_LM_TESTS CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lm/*.cpp)
plga_test(test_lm SOURCES ${PLGA_LM_TESTS} DEPS plga::lm SANITIZE)
add_dependencies(test_lm plga-bench)  # the cache tests run the CLI
plga_test(test_policy SOURCES policy/test_policy.cpp DEPS plga::policy SANITIZE)

# the Python package, with Debian's pytest (tests/python)
if(PLGA_BUILD_PYTHON)
  add_test(NAME python_package COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/python)
  set_tests_properties(python_package PROPERTIES ENVIRONMENT
    "LP_NUM_THREADS=0;PYTHONPATH=${PLGA_PYTHON_DIR};PYTHONDONTWRITEBYTECODE=1;PLGA_CLI=$<TARGET_FILE:plga-bench>"
    TIMEOUT 1500 LABELS slow)
endif()

# the job array of docs/cluster.md on a one-node Slurm started by the test (root, slurm-wlm and munge:
# scripts/test.sh installs them)
add_test(NAME slurm_job_array COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cluster/test_slurm.sh ${PROJECT_SOURCE_DIR}
         $<TARGET_FILE:plga-bench>)
set_tests_properties(slurm_job_array PROPERTIES TIMEOUT 1800 COST 10000 LABELS "slow;cluster"
                     ENVIRONMENT "LP_NUM_THREADS=0")  # started first: the longest

# the code follows .clang-format (Debian 12's clang-format 14)
find_program(PLGA_CLANG_FORMAT clang-format)
if(PLGA_CLANG_FORMAT)
  add_test(NAME clang_format WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
           COMMAND sh -c "find src envs tests bench -name '*.[ch]pp' | sort | xargs ${PLGA_CLANG_FORMAT} --dry-run --Werror")
  set_tests_properties(clang_format PROPERTIES LABELS fast)
endif()

# libFuzzer targets over their seeds and committed regression cases, PLGA_FUZZ_SECONDS split evenly between
# the five (each a parser of untrusted input; none is known to need more time than the others)
if(PLGA_FUZZ)
  set(PLGA_FUZZ_SECONDS 150 CACHE STRING "Seconds the fuzz targets run under ctest, together")
  math(EXPR PLGA_FUZZ_EACH "${PLGA_FUZZ_SECONDS} / 5")
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/corpus)
  function(plga_fuzz name)
    cmake_parse_arguments(F "" "" "DEPS;SEEDS" ${ARGN})
    add_executable(${name} fuzz/${name}.cpp)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src)
    target_link_libraries(${name} PRIVATE ${F_DEPS} plga_options)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${name} PRIVATE PLGA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
    add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/fuzz/run_fuzzer.sh $<TARGET_FILE:${name}>
             ${PLGA_FUZZ_EACH} ${F_SEEDS})
    set_tests_properties(${name} PROPERTIES TIMEOUT 900 LABELS "sanitize;fuzz" ENVIRONMENT "LP_NUM_THREADS=0")
    add_dependencies(plga_sanitize_lane ${name})
  endfunction()
  plga_fuzz(fuzz_scenario DEPS plga::config SEEDS ${PROJECT_SOURCE_DIR}/scenarios ${CMAKE_CURRENT_SOURCE_DIR}/data ${corpus}/scenario)
  plga_fuzz(fuzz_experiment DEPS plga::harness SEEDS ${PROJECT_SOURCE_DIR}/bench ${corpus}/experiment)
  plga_fuzz(fuzz_lm_reply DEPS plga::lm SEEDS ${corpus}/lm_reply)
  plga_fuzz(fuzz_cache_line DEPS plga::lm SEEDS ${corpus}/cache_line)
  plga_fuzz(fuzz_policy_file DEPS plga::policy SEEDS ${corpus}/policy_file)
endif()

# the documents: every key the scenario loader accepts is in docs/scenario-format.md; every generated region
# and figure of README.md and docs/ is what scripts/docs.py makes from results/published; no file over 600
# lines and no history (session numbers, issue numbers, commit hashes as a log) in the tree
find_program(PLGA_PYTHON3 python3 REQUIRED)
add_test(NAME docs_scenario_keys COMMAND ${PLGA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_scenario_keys.py ${PROJECT_SOURCE_DIR})
add_test(NAME docs_scenario_keys_self_test COMMAND ${PLGA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_scenario_keys.py --self-test ${PROJECT_SOURCE_DIR})
add_test(NAME docs_generated COMMAND ${PLGA_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/docs.py check)
add_test(NAME docs_generated_self_test COMMAND ${PLGA_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/docs.py self-test)
add_test(NAME tree_sizes COMMAND ${PLGA_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/tree_stats.py --check)
add_test(NAME tree_sizes_self_test COMMAND ${PLGA_PYTHON3} ${PROJECT_SOURCE_DIR}/scripts/tree_stats.py --self-test)
add_test(NAME tree_no_history COMMAND ${PLGA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_no_history.py ${PROJECT_SOURCE_DIR})
add_test(NAME tree_no_history_self_test COMMAND ${PLGA_PYTHON3} ${CMAKE_CURRENT_SOURCE_DIR}/docs/test_no_history.py --self-test ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_scenario_keys docs_scenario_keys_self_test docs_generated docs_generated_self_test
                     tree_sizes tree_sizes_self_test tree_no_history tree_no_history_self_test PROPERTIES LABELS fast)
