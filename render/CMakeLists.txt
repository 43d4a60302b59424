# Rendering and result files: line plots (PLplot), CSV tables, PNG writing (libpng), and the
# scenario as PNG frame sequences: OpenGL through OSMesa, the overlay through cairo, encoding in
# worker threads (pthreads); replaying a saved run reads its scene.resolved.yaml with libyaml.
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET cairo)
find_package(Threads REQUIRED)
scansim_module(scansim_render SOURCES
  src/plot.c src/csv.c src/png.c
  src/table.c src/run_info.c src/replay.c
  src/frame_state.c src/math3.c src/views.c src/models_gl.c src/scene_gl.c src/hud.c src/frames.c)
target_link_libraries(scansim_render PUBLIC PkgConfig::PLPLOT PkgConfig::OSMESA PkgConfig::CAIRO
  PkgConfig::PNG PkgConfig::YAML Threads::Threads ${MATH_LIBRARY})
