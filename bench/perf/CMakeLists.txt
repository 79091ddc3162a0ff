find_package(benchmark REQUIRED)
add_executable(plga-perf perf_foundation.cpp perf_lm.cpp)
target_link_libraries(plga-perf PRIVATE plga::perception plga::envs plga::lm benchmark::benchmark_main plga_options)
target_compile_definitions(plga-perf PRIVATE PLGA_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# policy training and inference: its own executable, so plga-perf builds without libtorch
add_executable(plga-perf-policy perf_policy.cpp)
target_link_libraries(plga-perf-policy PRIVATE plga::policy benchmark::benchmark_main plga_options)
