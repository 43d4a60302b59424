# Benchmark of the frame renderer (issue 12): frames per second end to end at 960x540 for each
# camera, split into draw, read-back, overlay and encode (medians), the encoder thread count,
# and the PNG zlib level and filter against file size.
# Run: build/bin/render_bench_frames [FRAMES] [--keep] (make bench runs it)
scansim_executable(render_bench_frames SOURCES ${CMAKE_CURRENT_LIST_DIR}/render_bench.c
  LIBS scansim_render PkgConfig::PNG)
