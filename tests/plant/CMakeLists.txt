# Tests of the Simbody plant (plant_simbody/plant.h). The helpers (plant_testutil) are shared.
add_library(plant_testutil STATIC plant_testutil.c)
target_link_libraries(plant_testutil PUBLIC scansim_plant ${MATH_LIBRARY})
scansim_warnings(plant_testutil)

foreach(t params cardan tumble freefall pendulum reaction drag loads fixed static fast_path)
  scansim_add_test(NAME plant_${t} SOURCES plant_${t}.c LIBS plant_testutil)
endforeach()

# The plant as CVODE's right-hand side, static SUNDIALS 6 and Simbody in one process.
scansim_add_test(NAME plant_cvode SOURCES plant_cvode.c LIBS plant_testutil)
scansim_use_sundials(plant_cvode PRIVATE)
target_link_libraries(plant_cvode PRIVATE SUNDIALS::sunnonlinsolfixedpoint_static)
