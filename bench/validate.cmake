# validate_bench_engines: the two engines side by side (wall time, steps, residual or right-hand
# side evaluations, real-time factor) on the shipped maneuver-hold and servo-step scenes.
scansim_executable(validate_bench_engines SOURCES ${CMAKE_CURRENT_LIST_DIR}/validate_bench_engines.c
  LIBS scansim_capi)
target_compile_definitions(validate_bench_engines PRIVATE SCANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
