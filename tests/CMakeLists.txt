find_package(GTest REQUIRED)
include(GoogleTest)

# SLICOT (SB02OD) is the independent DARE reference; it is Fortran and needs LAPACK/BLAS.
find_library(SLICOT_LIBRARY NAMES slicot REQUIRED)
find_package(LAPACK REQUIRED)
enable_language(Fortran)

# smcbench_test(NAME [OWN_FLAGS] SOURCES…): OWN_FLAGS for a program that will link a library
# adding compile flags of its own (NLopt's, OpenTURNS'), which the shared precompiled header lacks.
function(smcbench_test name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "OWN_FLAGS" "" "")
  add_executable(${name} ${arg_UNPARSED_ARGUMENTS})
  target_link_libraries(${name} PRIVATE smcbench GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests ${PROJECT_SOURCE_DIR})
  target_compile_options(${name} PRIVATE ${SMCBENCH_WARNING_FLAGS})
  target_compile_definitions(${name} PRIVATE SMCBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  # One precompiled header for the test programs without flags of their own (the first one makes
  # it); the others parse the headers themselves.
  if(NOT arg_OWN_FLAGS AND SMCBENCH_PRECOMPILE_HEADERS)
    if(TARGET model_test AND NOT name STREQUAL "model_test")
      target_precompile_headers(${name} REUSE_FROM model_test)
    else()
      smcbench_precompile_headers(${name} <gtest/gtest.h>)
    endif()
  endif()
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60)
endfunction()

# A bash test of the smcbench binary: SCRIPT BINARY SOURCE_DIR WORK_DIR, plus any properties.
function(smcbench_cli_script_test name script)
  add_test(NAME ${name}
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${script} $<TARGET_FILE:smcbench_cli>
                   ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${name}_work)
  if(ARGN)
    set_tests_properties(${name} PROPERTIES ${ARGN})
  endif()
endfunction()

smcbench_test(model_test model/two_link_arm_test.cpp model/lagrangian_reference_test.cpp)
smcbench_test(reference_test reference/reference_trajectory_test.cpp)
smcbench_test(sim_test sim/rk4_test.cpp sim/closed_loop_test.cpp sim/random_stream_test.cpp
               sim/integrator_test.cpp sim/lane_test.cpp)
smcbench_test(control_test control/dare_test.cpp control/slicot_reference.cpp
              control/controllers_test.cpp control/controller_registry_test.cpp
              control/switching_test.cpp)
target_link_libraries(control_test PRIVATE ${SLICOT_LIBRARY} ${LAPACK_LIBRARIES} gfortran)
smcbench_test(metrics_test metrics/metrics_test.cpp metrics/metric_table_test.cpp
              metrics/chatter_and_deviation_test.cpp metrics/requirements_test.cpp)
smcbench_test(scenario_test scenario/scenario_loader_test.cpp scenario/scenario_yaml_test.cpp)
smcbench_test(sweep_test sweep/parameter_sampler_test.cpp sweep/sobol_sequence_test.cpp
              sweep/statistics_test.cpp sweep/sweep_runner_test.cpp sweep/runs_csv_test.cpp
              sweep/sweep_checkpoint_test.cpp sweep/sweep_directory_test.cpp
              sweep/sweep_session_test.cpp)
smcbench_test(report_test report/history_db_test.cpp report/report_data_test.cpp
              report/robustness_compare_test.cpp)
target_link_libraries(report_test PRIVATE SQLite::SQLite3)
smcbench_test(analysis_test OWN_FLAGS analysis/rare_event_test.cpp analysis/subset_validation_test.cpp
              analysis/box_search_test.cpp analysis/falsification_test.cpp
              analysis/constrained_minimisation_test.cpp analysis/tuning_test.cpp
              analysis/failure_estimate_test.cpp analysis/pareto_front_test.cpp)
target_link_libraries(analysis_test PRIVATE NLopt::nlopt_cxx)  # box_search_test calls NLopt
# The analyses on the real loop (SPEC §12): margins and its linearisation, falsify's wiring.
smcbench_test(margins_test analysis/margins_test.cpp analysis/loop_state_test.cpp
              analysis/linearised_run_test.cpp
              analysis/scenario_falsification_test.cpp)

# OpenTURNS' SubsetSampling is the independent rare-event reference (libopenturns-dev); without
# it the comparison is skipped, saying so.
find_package(OpenTURNS CONFIG QUIET)
if(OpenTURNS_FOUND)
  smcbench_test(analysis_openturns_test OWN_FLAGS analysis/openturns_reference_test.cpp)
  target_link_libraries(analysis_openturns_test PRIVATE OT)
else()
  add_test(NAME RareEvent.AgainstOpenTurns
           COMMAND ${CMAKE_COMMAND} -E echo "SKIP: OpenTURNS not found (apt-get install libopenturns-dev)")
  set_tests_properties(RareEvent.AgainstOpenTurns PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: ")
endif()

# The layers of the data path: no file of src/ or include/smcbench/ includes a later layer.
add_executable(layering_test layering/layering_test.cpp)
target_link_libraries(layering_test PRIVATE GTest::gtest_main)
target_compile_definitions(layering_test PRIVATE SMCBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
gtest_discover_tests(layering_test TEST_PREFIX "layering." DISCOVERY_TIMEOUT 60)

# The hot paths, compiled again with Eigen's run-time allocation check and assertions on, plus a
# counting operator new: the per-step control law and the closed loop must not allocate. Only the
# layers a run stands on (up to metrics) are compiled again.
if(SMCBENCH_ALLOCATION_TEST)
  set(_smcbench_sources ${SMCBENCH_CORE_SOURCES})
  list(TRANSFORM _smcbench_sources PREPEND ${PROJECT_SOURCE_DIR}/)
  add_executable(allocation_test control/allocation_test.cpp ${_smcbench_sources})
  target_include_directories(allocation_test PRIVATE ${PROJECT_SOURCE_DIR}/include ${RANDOM123_INCLUDE_DIR}
                             ${XSIMD_INCLUDE_DIR})
  target_link_libraries(allocation_test PRIVATE Eigen3::Eigen yaml-cpp nlohmann_json::nlohmann_json OpenMP::OpenMP_CXX GTest::gtest_main)
  target_compile_definitions(allocation_test PRIVATE EIGEN_RUNTIME_NO_MALLOC
    SMCBENCH_VERSION="${PROJECT_VERSION}" SMCBENCH_GIT_REVISION="allocation-test"  # not per commit
    SMCBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SMCBENCH_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/smcbench")
  target_compile_options(allocation_test PRIVATE -UNDEBUG)
  # Its lane kernels get no instruction-set flags here, so they share the precompiled header.
  smcbench_precompile_headers(allocation_test <gtest/gtest.h>)
  gtest_discover_tests(allocation_test DISCOVERY_TIMEOUT 60)
endif()

# The command line, end to end.
add_test(NAME cli.simulate_and_errors
         COMMAND ${CMAKE_COMMAND} -DSMCBENCH=$<TARGET_FILE:smcbench_cli>
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/cli_work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/cli/cli_test.cmake)

# Bad input at the command line: exit 2, one line naming the culprit, nothing written.
smcbench_cli_script_test(cli.bad_input_exits_2_naming_the_culprit cli/bad_input_test.sh)
smcbench_cli_script_test(cli.margins_and_falsify_replay_and_refuse_bad_input cli/analysis_test.sh)
smcbench_cli_script_test(cli.estimate_is_deterministic_resumable_and_replayable cli/estimate_test.sh)

# A separate project finds the installed package and links smcbench::smcbench.
add_test(NAME install.find_package_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/install/consumer
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/install_work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install/consumer_test.cmake)
set_tests_properties(install.find_package_consumer PROPERTIES TIMEOUT 600)

# MPI: two ranks write the same files as one process (the MPI binary: smcbench_cli itself when
# built with SMCBENCH_WITH_MPI, else the test build's smcbench_mpi_cli; skipped without Open MPI).
if(SMCBENCH_WITH_MPI)
  set(_smcbench_mpi_binary $<TARGET_FILE:smcbench_cli>)
elseif(TARGET smcbench_mpi_cli)
  set(_smcbench_mpi_binary $<TARGET_FILE:smcbench_mpi_cli>)
else()
  set(_smcbench_mpi_binary none)
endif()
add_test(NAME sweep.mpi_two_ranks_match_one_process
         COMMAND ${CMAKE_COMMAND} -DSMCBENCH=$<TARGET_FILE:smcbench_cli> -DSMCBENCH_MPI=${_smcbench_mpi_binary}
                 -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/mpi_work
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/sweep/mpi_test.cmake)
set_tests_properties(sweep.mpi_two_ranks_match_one_process PROPERTIES TIMEOUT 900 SKIP_REGULAR_EXPRESSION "SKIP: ")

# Interrupt and resume, shards and merge: the same files as an uninterrupted single run.
smcbench_cli_script_test(sweep.resume_and_merge_are_identical sweep/resume_test.sh)

# SIGKILL at random moments and a full disk: never a half-written result, and resume is exact.
smcbench_cli_script_test(sweep.survives_sigkill_and_a_full_disk sweep/kill_test.sh TIMEOUT 600)

# `smcbench tune`: the shipped fair comparison is what tune makes of its input, matched.
smcbench_cli_script_test(tune.reproduces_the_fair_comparison cli/tune_test.sh TIMEOUT 600)
# `smcbench pareto`: the design sweep, its replay lines, its report section, its bad input.
smcbench_cli_script_test(pareto.design_sweep cli/pareto_test.sh TIMEOUT 600)

# The performance gate itself (bench/gate.py over compare.py) on synthetic slowdowns.
add_test(NAME bench.gate_fails_on_slowdown_not_on_noise
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/bench/gate_test.sh ${PROJECT_SOURCE_DIR}
                 ${CMAKE_CURRENT_BINARY_DIR}/gate_work)
set_tests_properties(bench.gate_fails_on_slowdown_not_on_noise PROPERTIES SKIP_REGULAR_EXPRESSION "SKIP: ")

# The robustness regression gate `smcbench compare`.
smcbench_cli_script_test(report.compare_flags_the_worse_controller_only report/compare_test.sh)

# `smcbench report` end to end, and the page in headless Chromium (skipped, saying so, without it).
smcbench_cli_script_test(report.renders_html_markdown_and_history report/report_test.sh TIMEOUT 600 SKIP_REGULAR_EXPRESSION "SKIP: ")

# The Part II metrics, ρ and the statuses against an independent NumPy/SciPy implementation.
smcbench_cli_script_test(metrics.match_an_independent_numpy_implementation
                         metrics/independent_metrics_test.sh SKIP_REGULAR_EXPRESSION "SKIP: ")

# The closed loop (CTC, CSMC, the actuator) against an independent NumPy implementation.
smcbench_cli_script_test(sim.match_an_independent_closed_loop sim/independent_closed_loop_test.sh
                         SKIP_REGULAR_EXPRESSION "SKIP: ")
