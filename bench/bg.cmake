# Benchmark of the bond-graph engine (issue 6): residual evaluation cost per bond, and IDA
# steps per simulated second, on the test models in bondgraph/models.
scansim_executable(bg_bench SOURCES ${CMAKE_CURRENT_LIST_DIR}/bg_bench.c LIBS scansim_bg)
target_compile_definitions(bg_bench PRIVATE SCANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_include_directories(bg_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/bg)
