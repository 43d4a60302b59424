# The scansim command-line program: <build>/bin/scansim.
# Each subcommand lives in its own cmd_<name>.c; libraries are added as they land.
scansim_executable(scansim_cli
  SOURCES scansim.c cmd_run.c run_args.c cmd_scene.c cmd_servo.c cmd_bg.c cmd_sweep.c cmd_tune.c study_args.c
    cmd_render.c cmd_validate.c cmd_compare.c cmd_compare_core.c
  LIBS scansim_capi scansim_render scansim_study)
set_target_properties(scansim_cli PROPERTIES OUTPUT_NAME scansim)
target_include_directories(scansim_cli PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET scansim_servo_rig)
  target_link_libraries(scansim_cli PRIVATE scansim_servo_rig)
endif()
# Module libraries are linked as their folders define them (no edit here when one lands).
foreach(lib scansim_servo scansim_plant scansim_bg scansim_mission)
  if(TARGET ${lib})
    target_link_libraries(scansim_cli PRIVATE ${lib})
  endif()
endforeach()
install(TARGETS scansim_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
