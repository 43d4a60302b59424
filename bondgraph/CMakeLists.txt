# The general bond-graph engine (bg_): model, YAML format, causality (SCAP), ZCPs, sorted
# equations with break variables, dual-number residual, IDA. Header: bondgraph/bg.h.
#
# Platform trap (docs/architecture.md): libSimTKmath.so exports an old SUNDIALS under SUNDIALS 6's
# names; in an executable that also links Simbody (scansim_cli) the link order decides which
# copy an N_V*/IDA call binds to, and N_VGetArrayPointer crashed. So the engine's objects are
# prelinked with the SUNDIALS 6 archives and every symbol except the engine's bg_* ones is made
# local (scansim_prelink_sundials, cmake/ScansimHelpers.cmake).
set(BG_SOURCES src/expr.c src/model.c src/load_yaml.c src/causality.c src/equations.c
  src/zcp.c src/eval.c src/analyze.c src/analysis_free.c src/jacobian.c src/jac_kept.c src/vexpr.c src/simulate.c src/initial.c src/report.c)
add_library(scansim_bg_objs OBJECT ${BG_SOURCES} ${SCANSIM_NUM_NVECTOR_SOURCES} ${SCANSIM_NUM_LU_SOURCES})
# its sources name their private headers "bondgraph/src/...": the folder's parent, privately
target_include_directories(scansim_bg_objs PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(scansim_bg_objs PRIVATE PkgConfig::YAML SUNDIALS::ida_static scansim_units scansim_numerics)
target_link_libraries(scansim_bg_objs PRIVATE scansim_yaml) # the YAML reader (yaml/ydoc.h)
scansim_warnings(scansim_bg_objs)
scansim_prelink_sundials(NAME scansim_bg OBJECTS scansim_bg_objs KEEP "bg_*" OUTPUT_VAR BG_PRELINKED)
add_library(scansim_bg STATIC ${BG_PRELINKED})
set_target_properties(scansim_bg PROPERTIES LINKER_LANGUAGE C)
scansim_door(scansim_bg NAME bondgraph HEADERS bg.h)
target_link_libraries(scansim_bg PUBLIC PkgConfig::YAML ${MATH_LIBRARY})
# the YAML reader stays outside the prelinked object (its ydoc_* calls are left undefined there)
target_link_libraries(scansim_bg PRIVATE scansim_yaml)
target_link_libraries(scansim_bg PRIVATE scansim_numerics_lapack) # num_lu.c's dgetf2_
