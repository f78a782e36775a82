# `mpirun --oversubscribe -np 2 smcbench sweep …` writes the same runs.csv and summary.json as one
# process. Builds the CLI with SMCBENCH_WITH_MPI=ON in its own tree (the main build has no MPI).
find_program(MPIRUN mpirun)
if(NOT MPIRUN)
  message("SKIP: mpirun not found (apt-get install openmpi-bin libopenmpi-dev)")
  return()
endif()
set(tree ${WORK_DIR}/mpi_build)
execute_process(COMMAND ${CMAKE_COMMAND} -S ${SOURCE_DIR} -B ${tree} -DCMAKE_BUILD_TYPE=Release
                        -DSMCBENCH_WITH_MPI=ON -DSMCBENCH_BUILD_TESTS=OFF -DSMCBENCH_BUILD_BENCHMARKS=OFF
                RESULT_VARIABLE rc OUTPUT_QUIET ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "MPI configure failed: ${err}")
endif()
execute_process(COMMAND ${CMAKE_COMMAND} --build ${tree} --target smcbench_cli -j 2
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "MPI build failed: ${out}\n${err}")
endif()
set(ENV{OMPI_ALLOW_RUN_AS_ROOT} 1)
set(ENV{OMPI_ALLOW_RUN_AS_ROOT_CONFIRM} 1)
set(ENV{OMPI_MCA_btl} "self,vader")
file(REMOVE_RECURSE ${WORK_DIR}/mpi_single ${WORK_DIR}/mpi_two)
execute_process(COMMAND ${SMCBENCH} sweep ${SOURCE_DIR}/scenarios/mass_sweep.yaml --runs 40
                        --out ${WORK_DIR}/mpi_single RESULT_VARIABLE rc ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "single-process sweep failed: ${err}")
endif()
execute_process(COMMAND ${MPIRUN} --oversubscribe -np 2 ${tree}/smcbench sweep
                        ${SOURCE_DIR}/scenarios/mass_sweep.yaml --runs 40 --out ${WORK_DIR}/mpi_two
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "mpirun sweep failed (${rc}): ${out}\n${err}")
endif()
foreach(f runs.csv summary.json)
  execute_process(COMMAND ${CMAKE_COMMAND} -E compare_files ${WORK_DIR}/mpi_single/${f} ${WORK_DIR}/mpi_two/${f}
                  RESULT_VARIABLE same)
  if(NOT same EQUAL 0)
    message(FATAL_ERROR "${f} differs between 1 process and 2 MPI ranks")
  endif()
endforeach()
file(READ ${WORK_DIR}/mpi_two/manifest.json manifest)
string(JSON ranks GET "${manifest}" ranks)
if(NOT ranks EQUAL 2)
  message(FATAL_ERROR "manifest ranks = ${ranks}")
endif()
