cmake_minimum_required(VERSION 3.25)
project(smcbench VERSION 0.1.0 LANGUAGES C CXX
        DESCRIPTION "Benchmark and Monte Carlo robustness suite for sliding-mode manipulator control")

option(SMCBENCH_BUILD_TESTS "Build the GoogleTest suite" ON)
option(SMCBENCH_BUILD_BENCHMARKS "Build the Google Benchmark executable" ON)
option(SMCBENCH_WITH_MPI "Split sweeps across MPI ranks (Open MPI)" OFF)
option(SMCBENCH_WARNINGS_AS_ERRORS "Treat compiler warnings as errors" OFF)
option(SMCBENCH_ALLOCATION_TEST "Build the zero-allocation test (recompiles the library)" ON)
option(SMCBENCH_BUILD_FUZZERS "Build the libFuzzer targets (Clang only)" OFF)
option(SMCBENCH_PRECOMPILE_HEADERS "Precompile Eigen, nlohmann-json and the standard headers (build time)" ON)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(SQLite3 REQUIRED)
find_path(RANDOM123_INCLUDE_DIR Random123/philox.h REQUIRED)
# xsimd (libxsimd-dev, header-only): the SIMD batches of the plant's lanes (src/sim/lane_kernel*).
find_path(XSIMD_INCLUDE_DIR xsimd/xsimd.hpp REQUIRED)
# NLopt (libnlopt-cxx-dev): Debian ships two configs named NLoptConfig.cmake, cmake/nlopt/ (the
# C library, target NLopt::nlopt) and cmake/nlopt_cxx/ (NLopt::nlopt_cxx, the one nlopt.hpp
# belongs to and the one OpenTURNS links); plain find_package(NLopt) takes whichever the
# directory listing gives first, so the name pins the C++ one.
find_package(NLopt CONFIG REQUIRED NAMES nlopt_cxx CONFIGS NLoptConfig.cmake)
if(SMCBENCH_WITH_MPI)
  find_package(MPI REQUIRED COMPONENTS CXX)
endif()

# smcbench_precompile_headers(TARGET [HEADER…]): the headers nearly every file of the target
# parses (Eigen's core, nlohmann-json, the standard containers), precompiled once per target. On
# these machines parsing them is 2–4 s a file; the build compiles about 200 files.
function(smcbench_precompile_headers target)
  if(SMCBENCH_PRECOMPILE_HEADERS)
    target_precompile_headers(${target} PRIVATE <Eigen/Core> <nlohmann/json.hpp> <algorithm> <cmath>
                              <functional> <memory> <stdexcept> <string> <vector> ${ARGN})
  endif()
endfunction()

# Revision recorded in manifests; "unknown" outside a git checkout.
execute_process(COMMAND git rev-parse --short=12 HEAD
                WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
                OUTPUT_VARIABLE SMCBENCH_GIT_REVISION OUTPUT_STRIP_TRAILING_WHITESPACE
                ERROR_QUIET RESULT_VARIABLE _git_rc)
if(NOT _git_rc EQUAL 0 OR SMCBENCH_GIT_REVISION STREQUAL "")
  set(SMCBENCH_GIT_REVISION "unknown")
endif()

set(SMCBENCH_WARNING_FLAGS -Wall -Wextra -Wpedantic)
if(SMCBENCH_WARNINGS_AS_ERRORS)
  list(APPEND SMCBENCH_WARNING_FLAGS -Werror)
endif()

# The library, one folder per layer of the data path (README, "Layout"); a file includes only
# headers of its own layer or of earlier ones (the test `layering` checks it).
set(SMCBENCH_SOURCES
  # io
  src/io/atomic_file.cpp
  src/io/number_format.cpp
  src/io/text.cpp
  # scenario
  src/scenario/controller_parameters.cpp
  src/scenario/distribution.cpp
  src/scenario/distribution_checks.cpp
  src/scenario/field_visitor.cpp
  src/scenario/overrides.cpp
  src/scenario/requirement.cpp
  src/scenario/scenario.cpp
  src/scenario/scenario_json.cpp
  src/scenario/scenario_yaml.cpp
  src/scenario/scenario_loader.cpp
  src/scenario/scenario_schema.cpp
  src/scenario/scenario_validation.cpp
  src/scenario/tune_config.cpp
  src/scenario/yaml_reader.cpp
  # model, reference
  src/model/two_link_arm.cpp
  src/reference/reference_trajectory.cpp
  # control (the laws: every file pair under control/laws/, listed by the registry)
  src/control/controller_registry.cpp
  src/control/controller_set.cpp
  src/control/controller_state.cpp
  src/control/dare.cpp
  src/control/error_model.cpp
  src/control/lqr.cpp
  src/control/sliding_mode.cpp
  # sim
  src/sim/closed_loop.cpp
  src/sim/closed_loop_period.cpp
  src/sim/disturbance.cpp
  src/sim/lane_kernel.cpp
  src/sim/lane_kernel_avx2.cpp
  src/sim/lane_kernel_avx512f.cpp
  src/sim/lane_loop.cpp
  src/sim/plant.cpp
  src/sim/random_stream.cpp
  src/sim/trajectory.cpp
  # metrics
  src/metrics/deviation_metrics.cpp
  src/metrics/metric_table.cpp
  src/metrics/requirements.cpp
  src/metrics/signal.cpp
  src/metrics/torque_metrics.cpp
  src/metrics/tracking_metrics.cpp
  # sweep
  src/sweep/distribution_quantile.cpp
  src/sweep/parameter_sampler.cpp
  src/sweep/runs_csv.cpp
  src/sweep/scenario_run.cpp
  src/sweep/sobol_sequence.cpp
  src/sweep/statistics.cpp
  src/sweep/sweep_checkpoint.cpp
  src/sweep/sweep_directory.cpp
  src/sweep/sweep_runner.cpp
  src/sweep/sweep_session.cpp
  src/sweep/sweep_summary.cpp
  # analysis
  src/analysis/box_search.cpp
  src/analysis/constrained_minimisation.cpp
  src/analysis/design_problem.cpp
  src/analysis/failure_estimate.cpp
  src/analysis/linearised_run.cpp
  src/analysis/falsification.cpp
  src/analysis/margins.cpp
  src/analysis/parameter_space.cpp
  src/analysis/period_map.cpp
  src/analysis/pareto_front.cpp
  src/analysis/tuning.cpp
  src/analysis/scenario_falsification.cpp
  src/analysis/rare_event.cpp
  src/analysis/subset_simulation.cpp
  src/analysis/subset_state_json.cpp
  # report
  src/report/figure_renderer.cpp
  src/report/history_db.cpp
  src/report/report_builder.cpp
  src/report/report_data.cpp
  src/report/robustness_compare.cpp
)
# A control law is its file pair; adding one needs no edit here.
file(GLOB SMCBENCH_LAW_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/control/laws/*.cpp)
list(SORT SMCBENCH_LAW_SOURCES)
list(TRANSFORM SMCBENCH_LAW_SOURCES REPLACE "^${PROJECT_SOURCE_DIR}/" "")
list(APPEND SMCBENCH_SOURCES ${SMCBENCH_LAW_SOURCES})
if(SMCBENCH_WITH_MPI)
  list(APPEND SMCBENCH_SOURCES src/sweep/mpi_rank_group.cpp)
endif()
# The layers up to metrics (the data path of one run: loading, the model, the laws, the closed
# loop and its metrics), which the fuzzers and the allocation test compile again with their flags.
set(SMCBENCH_CORE_SOURCES ${SMCBENCH_SOURCES})
list(FILTER SMCBENCH_CORE_SOURCES INCLUDE REGEX "^src/(io|scenario|model|reference|control|sim|metrics)/")
# One lane kernel per instruction set, chosen at run time (src/sim/lane_kernel.cpp); each file
# compiles to a null kernel where its flags are not given (the allocation test's copy).
set_source_files_properties(src/sim/lane_kernel_avx2.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma")
# -Wno-maybe-uninitialized: GCC 12 warns inside its own avx512fintrin.h (_mm512_undefined_pd in
# _mm512_roundscale_pd), a known false positive of the header, not of this code.
set_source_files_properties(src/sim/lane_kernel_avx512f.cpp PROPERTIES COMPILE_OPTIONS
                            "-mavx512f;$<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>")
add_library(smcbench ${SMCBENCH_SOURCES})
add_library(smcbench::smcbench ALIAS smcbench)
smcbench_precompile_headers(smcbench)
# The lane kernels are compiled for other instruction sets than the precompiled headers.
set_source_files_properties(src/sim/lane_kernel_avx2.cpp src/sim/lane_kernel_avx512f.cpp
                            PROPERTIES SKIP_PRECOMPILE_HEADERS ON)
target_include_directories(smcbench PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_include_directories(smcbench PRIVATE ${RANDOM123_INCLUDE_DIR} ${XSIMD_INCLUDE_DIR})
target_link_libraries(smcbench
  PUBLIC Eigen3::Eigen
  PUBLIC nlohmann_json::nlohmann_json PRIVATE yaml-cpp OpenMP::OpenMP_CXX SQLite::SQLite3
  PRIVATE NLopt::nlopt_cxx)
target_compile_options(smcbench PRIVATE ${SMCBENCH_WARNING_FLAGS})
# Build information only on the files that print it: a new commit (a new revision) or another
# checkout (another source directory) then recompiles those files, not the library.
set_source_files_properties(src/sweep/sweep_session.cpp src/sweep/scenario_run.cpp
  PROPERTIES COMPILE_DEFINITIONS
  "SMCBENCH_VERSION=\"${PROJECT_VERSION}\";SMCBENCH_GIT_REVISION=\"${SMCBENCH_GIT_REVISION}\"")
set_source_files_properties(src/report/figure_renderer.cpp PROPERTIES COMPILE_DEFINITIONS
  "SMCBENCH_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\";SMCBENCH_DATA_DIR=\"${CMAKE_INSTALL_FULL_DATADIR}/smcbench\"")
if(SMCBENCH_WITH_MPI)
  target_link_libraries(smcbench PUBLIC MPI::MPI_CXX)
endif()

# The binary: one file per group of subcommands, each parsing its arguments and calling the library
# (an object library, so that the test build's MPI variant below reuses them), and main.cpp.
add_library(smcbench_commands OBJECT src/cli/command_simulate.cpp src/cli/command_sweep.cpp
            src/cli/command_report.cpp src/cli/command_tune.cpp src/cli/command_pareto.cpp
            src/cli/command_analysis.cpp src/cli/command_estimate.cpp)
target_link_libraries(smcbench_commands PUBLIC smcbench yaml-cpp nlohmann_json::nlohmann_json
                      CLI11::CLI11 OpenMP::OpenMP_CXX)
target_include_directories(smcbench_commands PRIVATE ${RANDOM123_INCLUDE_DIR})
target_compile_options(smcbench_commands PRIVATE ${SMCBENCH_WARNING_FLAGS})
smcbench_precompile_headers(smcbench_commands <CLI/CLI.hpp>)
add_executable(smcbench_cli src/cli/main.cpp)
set_target_properties(smcbench_cli PROPERTIES OUTPUT_NAME smcbench
                      RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR})
target_link_libraries(smcbench_cli PRIVATE smcbench_commands)
target_compile_options(smcbench_cli PRIVATE ${SMCBENCH_WARNING_FLAGS})
set_source_files_properties(src/cli/main.cpp src/cli/command_tune.cpp src/cli/command_pareto.cpp
  PROPERTIES COMPILE_DEFINITIONS
  "SMCBENCH_VERSION=\"${PROJECT_VERSION}\";SMCBENCH_GIT_REVISION=\"${SMCBENCH_GIT_REVISION}\"")
if(SMCBENCH_WITH_MPI)
  target_compile_definitions(smcbench_cli PRIVATE SMCBENCH_WITH_MPI)
elseif(SMCBENCH_BUILD_TESTS)
  # The test build's MPI binary (the two-rank sweep test): the same library and commands, with
  # main.cpp and the rank group compiled for MPI — what -DSMCBENCH_WITH_MPI=ON builds, without a
  # second build of the library. Not installed; skipped without Open MPI.
  find_package(MPI QUIET COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    add_executable(smcbench_mpi_cli src/cli/main.cpp src/sweep/mpi_rank_group.cpp)
    set_target_properties(smcbench_mpi_cli PROPERTIES OUTPUT_NAME smcbench-mpi
                          RUNTIME_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests)
    target_link_libraries(smcbench_mpi_cli PRIVATE smcbench_commands MPI::MPI_CXX)
    target_compile_definitions(smcbench_mpi_cli PRIVATE SMCBENCH_WITH_MPI)
    target_compile_options(smcbench_mpi_cli PRIVATE ${SMCBENCH_WARNING_FLAGS})
  endif()
endif()

# ---- install + package config: find_package(smcbench CONFIG REQUIRED) ----
install(TARGETS smcbench EXPORT smcbenchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS smcbench_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/smcbench DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY scenarios reports/ DESTINATION ${CMAKE_INSTALL_DATADIR}/smcbench
        PATTERN "latest" EXCLUDE PATTERN "*.sqlite*" EXCLUDE PATTERN "__pycache__" EXCLUDE)
install(EXPORT smcbenchTargets NAMESPACE smcbench::
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smcbench)
configure_package_config_file(cmake/smcbenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/smcbenchConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smcbench)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/smcbenchConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/smcbenchConfig.cmake ${PROJECT_BINARY_DIR}/smcbenchConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/smcbench)

if(SMCBENCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SMCBENCH_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(SMCBENCH_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
