# The coupled simulation (c_api/): scenes, energy, the public API.
foreach(t sim_scene_errors sim_scene_rules sim_energy_balance api_two_sims api_user_controller api_modes_and_resume
    sim_numerical_faults)
  scansim_add_test(NAME ${t} SOURCES ${t}.c LIBS scansim_capi)
endforeach()
scansim_add_test(NAME sim_servo_step_vs_rig SOURCES sim_servo_step_vs_rig.c
  LIBS scansim_capi scansim_servo_rig)
scansim_add_test(NAME sim_pointing_feedforward SOURCES sim_pointing_feedforward.c LIBS scansim_capi)
# the structured Newton Jacobian against difference quotients (issue 15)
scansim_add_test(NAME sim_jacobian_agree SOURCES sim_jacobian_agree.c LIBS scansim_capi scansim_servo)
target_compile_definitions(sim_jacobian_agree PRIVATE SCANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# a user controller's sampled input: the kept Jacobian and solver.method esdirk (issue 16)
scansim_add_test(NAME sim_sampled_input SOURCES sim_sampled_input.c LIBS scansim_capi scansim_servo)
target_compile_definitions(sim_sampled_input PRIVATE SCANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# A stretch of the one-hour flight: memory, speed and energy over time (bench/long_flight.c: the hour)
scansim_add_test(NAME sim_long_flight SOURCES sim_long_flight.c LIBS scansim_capi)
# servo.start: trimmed, an equilibrium start on both engines (issue 15)
scansim_add_test(NAME sim_trimmed_start SOURCES sim_trimmed_start.c LIBS scansim_capi)
target_compile_definitions(sim_trimmed_start PRIVATE SCANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
