# Tests of the bond-graph engine (bondgraph/): each against an analytic or independent solution.
foreach(t bg_format bg_analysis bg_linear bg_zcp_models bg_pendulum bg_rigid_body bg_power_balance bg_callback bg_multibond bg_events bg_vector bg_external
    bg_initial)
  scansim_add_test(NAME ${t} SOURCES ${t}.c LIBS scansim_bg)
  target_include_directories(${t} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endforeach()
target_link_libraries(bg_external PRIVATE scansim_units) # SCN_PI

# The command-line program end to end (needs scansim_cli, built by the default target).
if(TARGET scansim_cli)
  add_test(NAME bg_cli COMMAND ${CMAKE_COMMAND} -DSCANSIM=$<TARGET_FILE:scansim_cli>
    -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/bg_cli_out
    -P ${CMAKE_CURRENT_SOURCE_DIR}/bg_cli.cmake)
  set_tests_properties(bg_cli PROPERTIES TIMEOUT 120)
endif()

# The servo axis as a bond graph against the servo modules on their rig (another engine).
if(TARGET scansim_servo_rig)
  scansim_add_test(NAME bg_servo SOURCES bg_servo.c LIBS scansim_bg scansim_servo_rig)
  target_include_directories(bg_servo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
endif()

# The whole scanner as a bond graph: analysis, a torque-free tumble, a servo step against the rig.
if(TARGET scansim_servo_rig)
  scansim_add_test(NAME bg_scanner SOURCES bg_scanner.c LIBS scansim_bg scansim_servo_rig
    TIMEOUT 300)
  target_include_directories(bg_scanner PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
endif()
