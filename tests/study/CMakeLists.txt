# The study module: sweeps (designs, figures, runner, resume, MPI) and tuning.
foreach(t sweep_design sweep_errors sweep_run)
  scansim_add_test(NAME ${t} SOURCES ${t}.c LIBS scansim_study TIMEOUT 60)
endforeach()
add_test(NAME sweep_kill_resume COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/sweep_kill_resume.sh
  $<TARGET_FILE:scansim_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/kill)
set_tests_properties(sweep_kill_resume PROPERTIES TIMEOUT 60)
scansim_add_test(NAME tune_closed_form SOURCES tune_closed_form.c LIBS scansim_study TIMEOUT 60)
# a step that never settles: settling_s NaN fails its constraint
scansim_add_test(NAME tune_not_settled SOURCES tune_not_settled.c LIBS scansim_study TIMEOUT 60)
# A real tuning run (65 evaluations of five judges): the slowest test of the module.
scansim_add_test(NAME tune_real SOURCES tune_real.c LIBS scansim_study TIMEOUT 300)
if(SCANSIM_HAVE_MPI)
  # The same sweeps (sweep_mpi) and tuning (tune_mpi) serially, on 2 threads and on MPI ranks
  # give the same files.
  # CI runs as root: OpenMPI refuses that unless told (also --allow-run-as-root in the scripts).
  # Under `make test-asan` the ranks keep AddressSanitizer's memory checks but not its leak
  # check: OpenMPI's own process-lifetime allocations (libmpi, and what LeakSanitizer loses
  # track of in an MPI process) would fail every rank at exit.
  foreach(t sweep_mpi tune_mpi)
    add_test(NAME ${t} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/${t}.sh
      $<TARGET_FILE:scansim_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/${t} ${MPIEXEC_EXECUTABLE})
    set_tests_properties(${t} PROPERTIES TIMEOUT 120
      ENVIRONMENT "OMPI_ALLOW_RUN_AS_ROOT=1;OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1;OMPI_MCA_rmaps_base_oversubscribe=1;ASAN_OPTIONS=detect_leaks=0")
  endforeach()
endif()
