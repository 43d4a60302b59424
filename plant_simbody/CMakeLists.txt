# plant_simbody: the aircraft, gimbal box and antenna in Simbody behind a C header (plant.h).
# Simbody is compiled in (PRIVATE, with -UNDEBUG); a static library's PRIVATE link items
# still reach its consumers' link line (as $<LINK_ONLY:...>), so C programs that link
# scansim_plant get libSimTK* and, through the CXX sources, the C++ runtime.
scansim_module(scansim_plant SOURCES params.c plant.cpp DOOR plant_simbody HEADERS plant.h)
scansim_use_simbody(scansim_plant)
target_link_libraries(scansim_plant PRIVATE ${MATH_LIBRARY})
