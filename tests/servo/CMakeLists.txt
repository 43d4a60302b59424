# Servo layer tests: each against something independent (analytic solutions, conservation of
# energy, the specs of docs/model.md section 5). Names: servo_*.
# The element tests need only the servo library; the others run the axis on the CVODE rig.
foreach(t servo_current_loop servo_motor_noload servo_resonance servo_params)
  scansim_add_test(NAME ${t} SOURCES ${t}.c LIBS scansim_servo)
endforeach()
foreach(t servo_power_balance servo_mode_switch servo_specs servo_bode_check servo_rest_state
          servo_velocity servo_metrics servo_antiwindup servo_large_step servo_rig_reference)
  scansim_add_test(NAME ${t} SOURCES ${t}.c LIBS scansim_servo_rig)
endforeach()
