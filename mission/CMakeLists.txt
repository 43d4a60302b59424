# mission: target tracks, radar, phases, guidance, the aircraft's autopilot and the scanner's
# demand generators (msn_). libm only. Every src/*.c is part of the library.
file(GLOB MSN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.c)
if(MSN_SOURCES)
  scansim_module(scansim_mission SOURCES ${MSN_SOURCES})
  target_link_libraries(scansim_mission PUBLIC ${MATH_LIBRARY})
endif()
