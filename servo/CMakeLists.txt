# servo: the azimuth and elevation servo axes as bond-graph element groups (libm only),
# and servo/rig: one axis on a rigid load inertia integrated with CVODE.
scansim_module(scansim_servo SOURCES
  src/srv_params.c src/srv_current_amp.c src/srv_mechanics.c src/srv_control.c src/srv_axis.c
  DOOR servo HEADERS srv_params.h srv_axis.h srv_elements.h)
target_link_libraries(scansim_servo PUBLIC ${MATH_LIBRARY})

# The rig: one axis on a rigid load inertia, CVODE BDF with root finding for mode switches.
# Platform trap (docs/architecture.md): libSimTKmath.so exports an old SUNDIALS under SUNDIALS 6's
# names, and in an executable that also links Simbody the link order decides which copy a
# call binds to (scansim_cli put libSimTKmath before the static SUNDIALS and crashed in
# N_VDestroy). So the rig is prelinked: its objects and the SUNDIALS 6 archives are combined
# with `ld -r` and every symbol except the rig's public srv_* API is made local
# (scansim_prelink_sundials, cmake/ScansimHelpers.cmake). Its CVODE calls are then bound
# inside the object whatever the final link order.
add_library(scansim_servo_rig_objs OBJECT rig/srv_rig.c ${SCANSIM_NUM_NVECTOR_SOURCES} ${SCANSIM_NUM_LU_SOURCES} rig/srv_bode.c
  rig/srv_metrics.c)
add_library(scansim_servo_rig_door INTERFACE) # the rig's door, for its objects and its library
scansim_door(scansim_servo_rig_door NAME servo/rig HEADERS rig/srv_rig.h rig/srv_bode.h rig/srv_metrics.h)
target_link_libraries(scansim_servo_rig_objs PRIVATE SUNDIALS::cvode_static scansim_servo scansim_servo_rig_door
  scansim_numerics)
scansim_warnings(scansim_servo_rig_objs)
scansim_prelink_sundials(NAME scansim_servo_rig OBJECTS scansim_servo_rig_objs
  KEEP "srv_*" OUTPUT_VAR SRV_RIG_PRELINKED)
add_library(scansim_servo_rig STATIC ${SRV_RIG_PRELINKED})
set_target_properties(scansim_servo_rig PROPERTIES LINKER_LANGUAGE C)
target_link_libraries(scansim_servo_rig PUBLIC scansim_servo scansim_servo_rig_door ${MATH_LIBRARY}
  PRIVATE scansim_numerics_lapack)
