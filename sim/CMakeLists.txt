# sim: the simulation object (event schedule, mode switches, observers), the engine seam and
# the Simbody engine, the sample table and the results writer. Implements the scn_sim_*,
# scn_sensor_* and scn_results_* functions of the public API.
# It drives CVODE, so it is prelinked with SUNDIALS 6 (cmake/ScansimHelpers.cmake): only the
# scn_* and sim_* symbols stay global, so no link order binds its calls to libSimTKmath's copy.
add_library(scansim_sim_objs OBJECT
  src/sim.c src/controls.c src/engine_simbody.c src/sb_jacobian.c src/sb_integrator.c src/samples.c
  src/results.c src/results_plots.c src/status_codes.c src/mission_run.c src/results_mission.c
  src/state_names.c src/engine_bondgraph.c src/bge_params.c ${SCANSIM_NUM_NVECTOR_SOURCES}
  ${SCANSIM_NUM_LU_SOURCES})
target_compile_definitions(scansim_sim_objs PRIVATE SCANSIM_BUILDING_LIBRARY
  SCANSIM_BG_MODEL_DIR="${PROJECT_SOURCE_DIR}/bondgraph/models")
target_link_libraries(scansim_sim_objs PRIVATE SUNDIALS::cvode_static SUNDIALS::arkode_static scansim_numerics
  scansim_error PUBLIC scansim_scene scansim_api scansim_servo scansim_plant scansim_mission scansim_render scansim_bg)
scansim_warnings(scansim_sim_objs)
scansim_prelink_sundials(NAME scansim_sim OBJECTS scansim_sim_objs KEEP "scn_*" "sim_*"
  OUTPUT_VAR SCN_SIM_PRELINKED)
set(SCN_SIM_PRELINKED ${SCN_SIM_PRELINKED} PARENT_SCOPE)
add_library(scansim_sim STATIC ${SCN_SIM_PRELINKED})
set_target_properties(scansim_sim PROPERTIES LINKER_LANGUAGE C)
# LAPACK and BLAS: the Simbody engine's block LU (numerics/num_lu.h)
target_link_libraries(scansim_sim PUBLIC scansim_scene scansim_api scansim_servo scansim_plant
  scansim_mission scansim_render scansim_bg ${MATH_LIBRARY} PRIVATE scansim_error scansim_numerics_lapack)
