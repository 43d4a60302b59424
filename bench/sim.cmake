# sim_bench_scenes: wall time (median of 5) and solver statistics of each shipped scene.
scansim_executable(sim_bench_scenes SOURCES ${CMAKE_CURRENT_LIST_DIR}/sim_bench_scenes.c
  ${CMAKE_CURRENT_LIST_DIR}/sampled_input.c LIBS scansim_capi)
target_compile_definitions(sim_bench_scenes PRIVATE SCANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SCANSIM_BINARY_DIR="${CMAKE_BINARY_DIR}") # the scansim program, timed as a whole process
add_dependencies(sim_bench_scenes scansim_cli) # it times the scansim program too
