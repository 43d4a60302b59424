# Tests of numerics/ (what the SUNDIALS users share). Not prelinked: these executables link no
# Simbody, so SUNDIALS 6's archives can be linked as they are.
scansim_add_test(NAME num_lu SOURCES num_lu_solve.c ${SCANSIM_NUM_LU_SOURCES}
  LIBS scansim_numerics scansim_numerics_lapack SUNDIALS::sunlinsoldense_static
  SUNDIALS::sunmatrixdense_static SUNDIALS::generic_static ${MATH_LIBRARY})
