# The scansim program as a user runs it: files, columns, exit codes, failure handling.
add_test(NAME sim_cli_run COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_run.sh
  $<TARGET_FILE:scansim_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/run)
add_test(NAME sim_cli_run_failure COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_run_failure.sh
  $<TARGET_FILE:scansim_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/failure)
set_tests_properties(sim_cli_run sim_cli_run_failure PROPERTIES TIMEOUT 300)
# --set, scene keys, scene default (the parameters by dotted key, from the command line)
add_test(NAME sim_cli_run_set COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_run_set.sh
  $<TARGET_FILE:scansim_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/run_set)
add_test(NAME sim_cli_scene COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_scene.sh
  $<TARGET_FILE:scansim_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/scene)
set_tests_properties(sim_cli_run_set sim_cli_scene PROPERTIES TIMEOUT 300)
# Interrupted runs (SIGINT/SIGTERM sent by the script) and write failures (/dev/full, a
# directory in a file's place): issue 14, items 2 and 3.
add_test(NAME sim_cli_run_signal COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_run_signal.sh
  $<TARGET_FILE:scansim_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/signal)
add_test(NAME sim_cli_run_write_failure COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_run_write_failure.sh
  $<TARGET_FILE:scansim_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/write_failure)
set_tests_properties(sim_cli_run_signal sim_cli_run_write_failure PROPERTIES TIMEOUT 300)
# Every table a command writes has its units sidecar (issue 16, item 5).
add_test(NAME sim_cli_units COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_units.sh
  $<TARGET_FILE:scansim_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/units)
set_tests_properties(sim_cli_units PROPERTIES TIMEOUT 300)
# a program found without its drawing module says so, after writing what it could
add_test(NAME sim_cli_no_draw_module COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_no_draw_module.sh
  $<TARGET_FILE:scansim_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/no_draw_module)
# What the commands say (servo step's "not settled", run --help's --engine, the option named
# in a message, the example's overshoot)
# (the examples are built as a user's program, without the sanitizers: under them the library
# they load would need the ASan runtime preloaded, so that part is left out there)
set(_example_pid "")
if(TARGET example_pid_2khz AND NOT SCANSIM_SANITIZE)
  set(_example_pid $<TARGET_FILE:example_pid_2khz>)
endif()
add_test(NAME sim_cli_messages COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_messages.sh
  $<TARGET_FILE:scansim_cli> ${PROJECT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/messages ${_example_pid})
set_tests_properties(sim_cli_messages PROPERTIES TIMEOUT 120)
