# Tests of the platform traps listed in docs/architecture.md ("Known traps on this platform").
scansim_add_test(NAME plant_simbody_without_ndebug SOURCES simbody_without_ndebug.cpp)
scansim_use_simbody(plant_simbody_without_ndebug)
target_compile_definitions(plant_simbody_without_ndebug PRIVATE SCANSIM_BUILD_TYPE="${CMAKE_BUILD_TYPE}")

scansim_add_test(NAME plant_sundials_simbody_coexist SOURCES sundials_simbody_coexist.cpp)
scansim_use_simbody(plant_sundials_simbody_coexist)
scansim_use_sundials(plant_sundials_simbody_coexist PRIVATE)
