# The general bond-graph engine (bg_): model, YAML format, causality (SCAP), ZCPs, sorted
# equations with break variables, dual-number residual, IDA. Header: bondgraph/bg.h.
#
# Platform trap (ARCHITECTURE.md): libSimTKmath.so exports an old SUNDIALS under SUNDIALS 6's
# names; in an executable that also links Simbody (scansim_cli) the link order decides which
# copy an N_V*/IDA call binds to, and N_VGetArrayPointer crashed. So the engine's objects are
# prelinked with the SUNDIALS 6 archives and every symbol except the public bg_* API (the
# functions of bg.h) is made local (scansim_prelink_sundials, cmake/ScansimHelpers.cmake).
set(BG_SOURCES src/expr.c src/model.c src/load_yaml.c src/causality.c src/equations.c
  src/zcp.c src/eval.c src/analyze.c src/analysis_free.c src/jacobian.c src/vexpr.c src/simulate.c src/initial.c src/report.c)
add_library(scansim_bg_objs OBJECT ${BG_SOURCES})
target_include_directories(scansim_bg_objs PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(scansim_bg_objs PRIVATE PkgConfig::YAML SUNDIALS::ida_static)
scansim_warnings(scansim_bg_objs)
# The symbols kept global: every bg_* function declared in bg.h, extracted at configure time
# (bg.h is a configure dependency, so the list follows the header).
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/bg.h)
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/bg.h BG_HEADER)
string(REGEX MATCHALL "bg_[a-z_]+\\(" BG_FUNCS "${BG_HEADER}")
list(TRANSFORM BG_FUNCS REPLACE "\\($" "")
list(REMOVE_DUPLICATES BG_FUNCS)
list(SORT BG_FUNCS)
string(REPLACE ";" "\n" BG_FUNCS "${BG_FUNCS}")
set(BG_KEEP ${CMAKE_CURRENT_BINARY_DIR}/exported_symbols.txt)
file(WRITE ${BG_KEEP}.new "${BG_FUNCS}\n")
configure_file(${BG_KEEP}.new ${BG_KEEP} COPYONLY) # rewritten only when it changes
scansim_prelink_sundials(NAME scansim_bg OBJECTS scansim_bg_objs KEEP_FILE ${BG_KEEP}
  OUTPUT_VAR BG_PRELINKED)
add_library(scansim_bg STATIC ${BG_PRELINKED})
set_target_properties(scansim_bg PROPERTIES LINKER_LANGUAGE C)
target_include_directories(scansim_bg PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(scansim_bg PUBLIC PkgConfig::YAML ${MATH_LIBRARY})
