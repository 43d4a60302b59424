# long_flight_bench (issue 14, item 5): scenes/long-orbit.yaml for the whole hour with results
# and plots: memory, real-time factor and energy balance per 5 minutes. Run:
# build/bin/long_flight_bench [SCENE [OUT_DIR]]
scansim_executable(long_flight_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/long_flight.c LIBS scansim_capi)
target_include_directories(long_flight_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/sim)
target_compile_definitions(long_flight_bench PRIVATE SCANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
