# numerics: what the modules that drive SUNDIALS share (prefix num_). Its sources are compiled
# into each of those modules' object libraries (servo/rig, sim/, bondgraph/) rather than into a
# library of its own: each module is prelinked with SUNDIALS and keeps only its own prefix
# global (scansim_prelink_sundials), so every copy stays local to its module.
add_library(scansim_numerics INTERFACE)
scansim_door(scansim_numerics NAME numerics HEADERS num_nvector.h num_lu.h)
target_link_libraries(scansim_numerics INTERFACE SUNDIALS::nvecserial_static)
set(SCANSIM_NUM_NVECTOR_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/num_nvector.c
  CACHE INTERNAL "numerics/: the serial vector's compiled operations, for SUNDIALS users")
set(SCANSIM_NUM_LU_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/src/num_lu.c
  CACHE INTERNAL "numerics/: the block LU Newton solver on LAPACK, for SUNDIALS users")
# LAPACK (and BLAS) for num_lu.c's dgetf2: the prelinked object leaves dgetf2_ undefined, so the
# library of every module that compiles num_lu.c links this (Debian's reference LAPACK; SUNDIALS'
# own dense LU is built unoptimised, num_lu.h).
find_package(LAPACK REQUIRED)
add_library(scansim_numerics_lapack INTERFACE)
target_link_libraries(scansim_numerics_lapack INTERFACE LAPACK::LAPACK)
