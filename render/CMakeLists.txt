# Rendering and result files: line plots (PLplot), CSV tables; OSMesa frames and PNG writing come with the renderer issue.
# csv_number.cpp wraps double-conversion (C++) behind a C function for csv.c.
find_package(double-conversion REQUIRED)
scansim_module(scansim_render SOURCES src/plot.c src/figure.c src/csv.c src/csv_number.cpp
  DOOR render HEADERS csv.h plot.h figure.h)
target_link_libraries(scansim_render PUBLIC PkgConfig::PLPLOT ${MATH_LIBRARY}
  PRIVATE double-conversion::double-conversion)
