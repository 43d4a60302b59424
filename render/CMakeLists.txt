# Rendering and result files: line plots (PLplot), CSV tables; OSMesa frames and PNG writing come with the renderer issue.
scansim_module(scansim_render SOURCES src/plot.c src/figure.c src/csv.c
  DOOR render HEADERS csv.h plot.h figure.h)
target_link_libraries(scansim_render PUBLIC PkgConfig::PLPLOT ${MATH_LIBRARY})
