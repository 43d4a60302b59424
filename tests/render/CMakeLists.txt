scansim_add_test(NAME render_outputs SOURCES render_outputs.c LIBS scansim_render PkgConfig::PNG
  TIMEOUT 60) # a PLplot hang shows as a timeout
# The OSMesa frame writer and the replay of a saved run (issue 12).
scansim_add_test(NAME render_frames SOURCES render_frames.c LIBS scansim_render PkgConfig::PNG
  TIMEOUT 120)
