# The scansim command-line program: <build>/bin/scansim.
# Each subcommand lives in its own cmd_<name>.c; libraries are added as they land.
# The study commands (sweep, tune: Open MPI, GSL, NLopt) are a program of their own,
# scansim-study in libexec/scansim/, that `scansim sweep|tune` becomes (apps/study_exec.c), so
# that the other commands do not load those libraries at every start.
scansim_executable(scansim_cli
  SOURCES scansim.c cmd_run.c run_args.c cmd_scene.c cmd_servo.c cmd_bg.c study_exec.c
    cmd_render.c cmd_validate.c cmd_compare.c cmd_compare_core.c
  LIBS scansim_capi scansim_render)
set_target_properties(scansim_cli PROPERTIES OUTPUT_NAME scansim)
target_include_directories(scansim_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
scansim_executable(scansim_study_cli
  SOURCES study_main.c cmd_sweep.c cmd_tune.c study_args.c
  LIBS scansim_capi scansim_render scansim_study)
set_target_properties(scansim_study_cli PROPERTIES OUTPUT_NAME scansim-study
  RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/libexec/scansim)
target_include_directories(scansim_study_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(scansim_cli scansim_study_cli) # whatever builds scansim can run its sweeps
include(GNUInstallDirs)
file(RELATIVE_PATH SCANSIM_BIN_TO_LIBEXEC ${CMAKE_INSTALL_FULL_BINDIR} ${CMAKE_INSTALL_FULL_LIBEXECDIR})
target_compile_definitions(scansim_cli PRIVATE SCANSIM_BIN_TO_LIBEXEC="${SCANSIM_BIN_TO_LIBEXEC}")
if(TARGET scansim_servo_rig)
  target_link_libraries(scansim_cli PRIVATE scansim_servo_rig)
  target_link_libraries(scansim_study_cli PRIVATE scansim_servo_rig)
endif()
# Module libraries are linked as their folders define them (no edit here when one lands).
foreach(lib scansim_servo scansim_plant scansim_bg scansim_mission)
  if(TARGET ${lib})
    target_link_libraries(scansim_cli PRIVATE ${lib})
    target_link_libraries(scansim_study_cli PRIVATE ${lib})
  endif()
endforeach()
install(TARGETS scansim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(TARGETS scansim_study_cli RUNTIME DESTINATION ${CMAKE_INSTALL_LIBEXECDIR}/scansim)
