# Mission tests (mission_*): geometry against hand-worked cases and finite differences, root
# functions against analytic event times, target tracks, guidance bounds, phase table.
foreach(t mission_los mission_roots mission_target mission_phase mission_guidance
          mission_pointing mission_loop)
  scansim_add_test(NAME ${t} SOURCES ${t}.c LIBS scansim_mission)
endforeach()
# The mission in the whole simulation, on the shipped scenes.
scansim_add_test(NAME mission_scenes SOURCES mission_scenes.c LIBS scansim_capi PkgConfig::PNG)
