# study_bench_sweep: runs per second and parallel efficiency of scansim sweep (threads, MPI),
# the MPI master's per-task overhead, and the efficiency estimated at 100 and 1000 ranks.
scansim_executable(study_bench_sweep SOURCES ${CMAKE_CURRENT_LIST_DIR}/study_bench.c LIBS ${MATH_LIBRARY})
set(_study_mpiexec "")
if(SCANSIM_HAVE_MPI)
  set(_study_mpiexec "${MPIEXEC_EXECUTABLE}")
endif()
target_compile_definitions(study_bench_sweep PRIVATE SCANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SCANSIM_BINARY_DIR="${CMAKE_BINARY_DIR}"
  SCANSIM_CLI="$<TARGET_FILE:scansim_cli>" SCANSIM_MPIEXEC="${_study_mpiexec}")
add_dependencies(study_bench_sweep scansim_cli)
