# libFuzzer targets (Clang): the scenario loader with its validation, and the --set parser.
# Each links only the scenario sources, compiled here with coverage instrumentation on top of the
# build's sanitizers. `fuzz/run` runs them for a bounded time from a seed corpus of scenarios/
# and tests/data/bad/; any crash input goes to fuzz/regressions/<target>/, replayed by ctest here
# and by the scenario_test suite in every build.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "SMCBENCH_BUILD_FUZZERS needs Clang (e.g. the asan preset)")
endif()

add_library(smcbench_fuzz_scenario OBJECT
  ${PROJECT_SOURCE_DIR}/src/scenario/scenario.cpp
  ${PROJECT_SOURCE_DIR}/src/scenario/scenario_schema.cpp
  ${PROJECT_SOURCE_DIR}/src/scenario/scenario_loader.cpp)
target_include_directories(smcbench_fuzz_scenario PUBLIC ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(smcbench_fuzz_scenario PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json yaml-cpp)
target_compile_options(smcbench_fuzz_scenario PUBLIC -fsanitize=fuzzer-no-link)

foreach(target scenario set)
  add_executable(${target}_fuzzer ${target}_fuzzer.cpp)
  target_link_libraries(${target}_fuzzer PRIVATE smcbench_fuzz_scenario)
  target_link_options(${target}_fuzzer PRIVATE -fsanitize=fuzzer)
  # Every input ever found to crash it, replayed (no fuzzing).
  add_test(NAME fuzz.${target}_regressions
           COMMAND ${target}_fuzzer -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${target})
endforeach()
