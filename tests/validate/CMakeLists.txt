# The two engines against each other and against conservation laws (issue 10, items 5 and 6;
# tolerances: docs/validation.md).
scansim_add_test(NAME validate_tumble SOURCES validate_tumble.c LIBS scansim_capi)
target_include_directories(validate_tumble PRIVATE ${PROJECT_SOURCE_DIR}) # tests/test_rotations.h
scansim_add_test(NAME validate_bondgraph_limits SOURCES validate_bondgraph_limits.c LIBS scansim_capi)
# the bond-graph engine's kept Jacobian against its difference quotients and a tighter reference
scansim_add_test(NAME validate_bg_kept_jacobian SOURCES validate_bg_kept_jacobian.c LIBS scansim_capi)
target_compile_definitions(validate_bg_kept_jacobian PRIVATE SCANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# scansim validate end to end: each scene on both engines, exit 0 only when every signal group
# is within its tolerance and the events agree within 1 ms. search-orbit whole (120 s, ~2 s of
# wall time): its currents are the tightest margin of the shipped scenes (0.85 of tolerance).
foreach(s servo-step maneuver-hold search-orbit)
  add_test(NAME validate_${s} COMMAND scansim_cli validate ${PROJECT_SOURCE_DIR}/scenes/${s}.yaml
           --out ${CMAKE_CURRENT_BINARY_DIR}/${s})
endforeach()
add_test(NAME validate_tumble_engines COMMAND scansim_cli validate
         ${CMAKE_CURRENT_SOURCE_DIR}/tumble.yaml --out ${CMAKE_CURRENT_BINARY_DIR}/tumble)
add_test(NAME validate_pursuit_20s COMMAND scansim_cli validate ${PROJECT_SOURCE_DIR}/scenes/pursuit.yaml
         --until 20 --out ${CMAKE_CURRENT_BINARY_DIR}/pursuit)
set_tests_properties(validate_pursuit_20s PROPERTIES TIMEOUT 600)
# scansim compare: the table, compare.csv and the plots; bad input exits 2
add_test(NAME validate_compare_cli COMMAND ${CMAKE_COMMAND} -DSCANSIM=$<TARGET_FILE:scansim_cli>
         -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CMAKE_CURRENT_BINARY_DIR}/compare_cli
         -P ${CMAKE_CURRENT_SOURCE_DIR}/validate_compare_cli.cmake)
