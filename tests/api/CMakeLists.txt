# The public API as a user's program sees it: only scansim/scansim.h is included.
foreach(t api_version_status api_scene_keys api_sensor_table api_reset_state api_results api_misuse)
  scansim_add_test(NAME ${t} SOURCES ${t}.c LIBS scansim_capi)
endforeach()
# api_results compares with the command line: it runs the scansim binary
add_dependencies(api_results scansim_cli)
