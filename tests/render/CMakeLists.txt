scansim_add_test(NAME render_outputs SOURCES render_outputs.c LIBS scansim_render PkgConfig::PNG
  TIMEOUT 60) # a PLplot hang shows as a timeout
# The OSMesa frame writer and the replay of a saved run (issue 12).
scansim_add_test(NAME render_frames SOURCES render_frames.c LIBS scansim_render PkgConfig::PNG
  TIMEOUT 120)
scansim_add_test(NAME render_replay SOURCES render_replay.c LIBS scansim_render PkgConfig::PNG
  TIMEOUT 120)
# scansim render as a user runs it (exit codes, messages, files).
add_test(NAME render_cli COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/render_cli.sh
  $<TARGET_FILE:scansim_cli> ${CMAKE_CURRENT_BINARY_DIR}/cli ${PROJECT_SOURCE_DIR})
set_tests_properties(render_cli PROPERTIES TIMEOUT 120)
# Nothing of a plot is cut off at the image's edges (issue 16).
scansim_add_test(NAME render_not_clipped SOURCES render_not_clipped.c LIBS scansim_render PkgConfig::PNG
  TIMEOUT 60)
# The figures' own tick labels and the power of ten named in the axis label (figure_ticks.h,
# through the render_test door; it links the drawing code, where they are).
scansim_add_test(NAME render_ticks SOURCES render_ticks.c
  LIBS scansim_render_draw_code scansim_render_test_door TIMEOUT 60)
# The plots' per-pixel-column envelope keeps every column's extremes (issue 15).
scansim_add_test(NAME render_envelope SOURCES render_envelope.c LIBS scansim_render TIMEOUT 60)
scansim_add_test(NAME render_keep SOURCES render_keep.c LIBS scansim_render TIMEOUT 60)
# timeseries.csv formatted and written on the CSV writer's thread: the same bytes, a failed
# write reported with the rows before it kept (issue 15); ThreadSanitizer runs it (label tsan)
scansim_add_test(NAME render_csv_background SOURCES render_csv_background.c LIBS scansim_render
  TIMEOUT 60)
set_tests_properties(render_csv_background PROPERTIES LABELS tsan)
# The plots' pages made ready on the canvas's thread during a run give the same pixels (issue
# 15), in each order of that thread and the figures, forced through the canvas's test hook
# (render_test/canvas_hook.h), which is why it links the drawing code itself, not the module;
# ThreadSanitizer runs it (label tsan)
scansim_add_test(NAME render_canvas_prepare SOURCES render_canvas_prepare.c
  LIBS scansim_render_draw_code scansim_render_test_door PkgConfig::PNG TIMEOUT 60) # a hold never let go shows as a timeout
set_tests_properties(render_canvas_prepare PROPERTIES LABELS tsan)
# The drawing module preloaded while a canvas is made and prepared, as a run does it: no
# deadlock joining the preload, the same pixels (issue 15); ThreadSanitizer runs it (label tsan)
scansim_add_test(NAME render_preload SOURCES render_preload.c LIBS scansim_render PkgConfig::PNG
  TIMEOUT 60) # a deadlock shows as a timeout
set_tests_properties(render_preload PROPERTIES LABELS tsan)
# A failed loading of the drawing module kept only when it lasts: too many open files is tried
# again, directly and by a preload started again (the loader's door, render_test/module_open.h);
# ThreadSanitizer runs it (label tsan)
scansim_add_test(NAME render_module_retry SOURCES render_module_retry.c
  LIBS scansim_render scansim_render_test_door TIMEOUT 60)
set_tests_properties(render_module_retry PROPERTIES LABELS tsan)
