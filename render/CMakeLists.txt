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
# The drawing code (plots, figures, their canvas and PNG encoding, the frame writer and its
# overlay) is the module libscansim_render_draw.so, loaded at its first use or ahead of time
# (render/draw.h, src/draw_module.h): linked into every program, PLplot, cairo, pango, libpng
# and the X11 libraries behind them cost each scansim command ~1000 page faults and their
# constructors. The library keeps the rest and forwards the drawing functions (draw_module.c).
set(RND_DRAW_SOURCES src/plot.c src/figure.c src/figure_text.c src/figure_ticks.c src/canvas.c src/envelope.c src/png.c
  src/frame_state.c src/files.c src/math3.c src/views.c src/gl_module.c src/module_open.c src/hud.c src/frames.c)
scansim_module(scansim_render SOURCES
  src/envelope.c src/keep.c src/csv.c src/csv_number.cpp src/files.c src/table.c src/run_info.c src/replay.c
  src/frame_state.c src/math3.c src/views.c src/draw_module.c src/module_open.c
  DOOR render HEADERS csv.h draw.h envelope.h keep.h plot.h figure.h files.h frames.h png.h replay.h table.h)
target_link_libraries(scansim_render PUBLIC PkgConfig::YAML Threads::Threads ${MATH_LIBRARY}
  ${CMAKE_DL_LIBS} PRIVATE double-conversion::double-conversion)
target_link_libraries(scansim_render PRIVATE scansim_yaml) # run_info.c: scene.resolved.yaml

include(GNUInstallDirs)
# render/'s insides that tests reach, as "render_test/<name>.h": the canvas's test hook
# (render_canvas_prepare), the module loader (render_module_retry) and the figures' tick labels
# and text meter (render_ticks).
add_library(scansim_render_test_door INTERFACE)
scansim_door(scansim_render_test_door NAME render_test HEADERS src/canvas_hook.h src/module_open.h
  src/figure_ticks.h src/figure_text.h)
# The module's code apart from its entry, as objects: the module is made of them, and a test that
# must reach what the module hides (the canvas's test hook) links them itself.
add_library(scansim_render_draw_code OBJECT ${RND_DRAW_SOURCES})
set_target_properties(scansim_render_draw_code PROPERTIES C_VISIBILITY_PRESET hidden
  POSITION_INDEPENDENT_CODE ON)
target_link_libraries(scansim_render_draw_code PUBLIC PkgConfig::PLPLOT PkgConfig::CAIRO PkgConfig::PNG
  Threads::Threads scansim_units ${MATH_LIBRARY} ${CMAKE_DL_LIBS})
add_library(scansim_render_draw MODULE src/draw_entry.c)
set_target_properties(scansim_render_draw PROPERTIES C_VISIBILITY_PRESET hidden PREFIX "lib"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/scansim)
target_link_libraries(scansim_render_draw PRIVATE scansim_render_draw_code)
if(NOT SCANSIM_TSAN AND NOT SCANSIM_FUZZ AND NOT SCANSIM_SANITIZE)
  # every symbol resolved in the module's own libraries (a sanitizer's runtime is the program's)
  target_link_options(scansim_render_draw PRIVATE -Wl,--no-undefined)
endif()
target_include_directories(scansim_render_draw_code PUBLIC ${CMAKE_BINARY_DIR}/doors/scansim_render)
# where PLplot looks for its drivers unless PLPLOT_DRV_DIR says otherwise (src/plplot_device.h)
pkg_get_variable(PLPLOT_DRV_DIR plplot drvdir)
target_compile_definitions(scansim_render_draw_code PUBLIC SCANSIM_PLPLOT_DRV_DIR="${PLPLOT_DRV_DIR}")
scansim_warnings(scansim_render_draw_code)
scansim_warnings(scansim_render_draw)
add_dependencies(scansim_render scansim_render_draw) # whatever links render can draw
install(TARGETS scansim_render_draw LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/scansim)

# The OpenGL drawer (OSMesa, and through it LLVM) as a module the frame writer (in the drawing
# module) loads when it opens (render_internal.h, gl_module.c): linked into every program it
# cost each scansim command ~85 ms of start-up. It is looked for in scansim/ beside lib/ (the build tree's
# <build>/lib/scansim/, an install's <libdir>/scansim/), found from the file that holds the
# loader. Only its entry point (gl_entry.c) is exported.
add_library(scansim_render_gl MODULE src/gl_entry.c src/scene_gl.c src/models_gl.c src/math3.c
  src/views.c)
set_target_properties(scansim_render_gl PROPERTIES C_VISIBILITY_PRESET hidden PREFIX "lib"
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib/scansim)
target_link_libraries(scansim_render_gl PRIVATE PkgConfig::OSMESA scansim_units ${MATH_LIBRARY})
target_include_directories(scansim_render_gl PRIVATE ${CMAKE_BINARY_DIR}/doors/scansim_render)
scansim_warnings(scansim_render_gl)
add_dependencies(scansim_render scansim_render_gl) # whatever links render can draw frames
install(TARGETS scansim_render_gl LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}/scansim)
file(RELATIVE_PATH SCANSIM_BIN_TO_LIB ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBDIR})
file(RELATIVE_PATH SCANSIM_LIBEXEC_TO_LIB ${CMAKE_INSTALL_FULL_LIBEXECDIR}/scansim ${CMAKE_INSTALL_FULL_LIBDIR})
target_compile_definitions(scansim_render PRIVATE SCANSIM_BIN_TO_LIB="${SCANSIM_BIN_TO_LIB}"
  SCANSIM_LIBEXEC_TO_LIB="${SCANSIM_LIBEXEC_TO_LIB}" SCANSIM_DRAW_MODULE_NAME="libscansim_render_draw.so")
target_compile_definitions(scansim_render_draw_code PRIVATE SCANSIM_BIN_TO_LIB="${SCANSIM_BIN_TO_LIB}"
  SCANSIM_GL_MODULE_NAME="libscansim_render_gl.so")
