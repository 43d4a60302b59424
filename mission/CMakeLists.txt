# mission: target tracks, radar, phases, guidance, the aircraft's autopilot and the scanner's
# demand generators (msn_). libm only. Every src/*.c is part of the library, every msn_*.h at
# the folder's root is its door.
file(GLOB MSN_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.c)
file(GLOB MSN_HEADERS CONFIGURE_DEPENDS RELATIVE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/msn_*.h)
if(MSN_SOURCES)
  scansim_module(scansim_mission SOURCES ${MSN_SOURCES} DOOR mission HEADERS ${MSN_HEADERS})
  target_link_libraries(scansim_mission PUBLIC ${MATH_LIBRARY})
endif()
