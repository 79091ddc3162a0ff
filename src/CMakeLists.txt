plga_module(core SOURCES core/rng.cpp core/error.cpp core/io.cpp core/types.cpp core/hash.cpp core/json.cpp
            DEPS nlohmann_json::nlohmann_json Eigen3::Eigen OpenSSL::Crypto)
target_compile_definitions(plga_core PRIVATE
  PLGA_BUILD_TYPE="${CMAKE_BUILD_TYPE}" PLGA_INSTALL_DATADIR="${CMAKE_INSTALL_FULL_DATADIR}/plga-bench" PLGA_VERSION="${PROJECT_VERSION}")
target_include_directories(plga_core PRIVATE ${PLGA_GENERATED_DIR})
add_dependencies(plga_core plga_build_info)
plga_module(config SOURCES config/yaml_reader.cpp config/catalog.cpp config/scenario.cpp config/settings.cpp config/range.cpp config/participants.cpp
            DEPS plga::core yaml-cpp)
plga_module(sim SOURCES sim/world.cpp sim/shapes.cpp sim/suction.cpp sim/spatula.cpp
            DEPS plga::config)
target_include_directories(plga_sim SYSTEM PUBLIC ${BULLET_INCLUDE_DIRS})
target_link_libraries(plga_sim PUBLIC ${BULLET_LIBRARIES})
plga_module(render SOURCES render/gl_context.cpp render/mesh.cpp render/renderer.cpp render/textures.cpp render/image_io.cpp render/sheets.cpp
            DEPS plga::config opencv_core opencv_imgproc opencv_imgcodecs PkgConfig::OSMESA)
plga_module(perception SOURCES perception/captioner.cpp perception/mask.cpp perception/observe.cpp
            DEPS plga::render)
# the language-model module: every .cpp in lm/ (backends, prompts, parsers, cache)
file(GLOB PLGA_LM_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/lm/*.cpp)
plga_module(lm SOURCES ${PLGA_LM_SOURCES} DEPS plga::config CURL::libcurl
            INTERNAL offline_internal.hpp)  # what the offline model's two files share
# the policy CNNs. libtorch (oneDNN convolutions) stays in torch_conv.cpp, built as libplga_torch.so and
# loaded by torch_library.cpp when a network is first used (libtorch's static initialisation costs every
# process that links it about a second); it sits in <libdir>/plga-bench, in the build tree as installed
plga_module(policy SOURCES policy/policy.cpp policy/policy_file.cpp policy/network.cpp policy/parameters.cpp
            policy/training_cache.cpp policy/torch_library.cpp
            DEPS plga::core plga::lm
            INTERNAL impl.hpp network.hpp)  # the network behind the pimpl, and the reference its tests compare
add_library(plga_torch SHARED policy/torch_conv.cpp)
target_include_directories(plga_torch PRIVATE $<TARGET_PROPERTY:plga_policy,INCLUDE_DIRECTORIES>)
target_link_libraries(plga_torch PRIVATE ${TORCH_LIBRARIES} plga_options)
set_target_properties(plga_torch PROPERTIES CXX_VISIBILITY_PRESET hidden
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/${CMAKE_INSTALL_LIBDIR}/plga-bench)
file(RELATIVE_PATH PLGA_TORCH_FROM_SHARE /p/${CMAKE_INSTALL_DATADIR}/plga-bench
     /p/${CMAKE_INSTALL_LIBDIR}/plga-bench/${CMAKE_SHARED_LIBRARY_PREFIX}plga_torch${CMAKE_SHARED_LIBRARY_SUFFIX})
target_compile_definitions(plga_policy PRIVATE PLGA_TORCH_FROM_SHARE="${PLGA_TORCH_FROM_SHARE}")
add_dependencies(plga_policy plga_torch)  # whatever links the policy module has its library built
if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  # libtorch 1.13's headers do not compile as C++20 with clang 14 (constexpr vector of an incomplete IValue)
  set_source_files_properties(policy/torch_conv.cpp PROPERTIES COMPILE_OPTIONS -std=c++17)
endif()
# the first two let sqrt and the activations' selects vectorise without changing a value; no FMA contraction,
# so the AVX-512, AVX2 and baseline variants of the hot loops compute identical values
target_compile_options(plga_policy PRIVATE -fno-math-errno -fno-trapping-math -ffp-contract=off)
plga_module(abstraction SOURCES abstraction/relevance.cpp abstraction/preference.cpp abstraction/human.cpp
            abstraction/methods.cpp DEPS plga::lm plga::config)
plga_module(harness SOURCES harness/train_eval.cpp harness/external.cpp harness/experiment.cpp harness/runner.cpp
            harness/run_dir.cpp harness/record.cpp harness/pool.cpp DEPS plga::abstraction plga::perception plga::envs plga::policy)
# a run directory read back: summaries, statistics, figures, the report, merge and check
plga_module(results SOURCES results/results.cpp results/check.cpp results/report.cpp results/document.cpp results/stats.cpp
            results/figures.cpp
            DEPS plga::harness plga::render)
target_link_libraries(plga_results PRIVATE Boost::headers)
add_subdirectory(cli)
