# Rendering and result files: line plots and figures (PLplot), CSV tables, PNG writing (libpng),
# and the scenario as PNG frame sequences: OpenGL through OSMesa, the overlay through cairo,
# encoding in worker threads (pthreads); replaying a saved run reads its scene.resolved.yaml with
# libyaml. The packages are looked up here, where render uses them.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET GLOBAL osmesa)
pkg_check_modules(PNG REQUIRED IMPORTED_TARGET GLOBAL libpng)
pkg_check_modules(PLPLOT REQUIRED IMPORTED_TARGET GLOBAL plplot)
pkg_check_modules(CAIRO REQUIRED IMPORTED_TARGET GLOBAL cairo)
find_package(Threads REQUIRED)
find_package(double-conversion REQUIRED) # shortest round-trip numbers in the CSV tables
# csv_number.cpp wraps double-conversion (C++) behind a C function for csv.c
scansim_module(scansim_render SOURCES
  src/plot.c src/figure.c src/envelope.c src/csv.c src/csv_number.cpp src/png.c src/files.c
  src/table.c src/run_info.c src/replay.c
  src/frame_state.c src/math3.c src/views.c src/models_gl.c src/scene_gl.c src/hud.c src/frames.c
  DOOR render HEADERS csv.h envelope.h plot.h figure.h files.h frames.h png.h replay.h table.h)
target_link_libraries(scansim_render PUBLIC PkgConfig::PLPLOT PkgConfig::OSMESA PkgConfig::CAIRO
  PkgConfig::PNG PkgConfig::YAML Threads::Threads ${MATH_LIBRARY}
  PRIVATE double-conversion::double-conversion)
