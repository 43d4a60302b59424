# study: sweeps and tuning over scenes (scansim sweep, scansim tune; docs/sweeps.md).
# Uses the public API (scansim_capi) and the servo rig; GSL for the designs' random numbers,
# NLopt for tuning, PLplot for the study plots, and OpenMPI when it is installed.
pkg_check_modules(GSL REQUIRED IMPORTED_TARGET gsl)
pkg_check_modules(NLOPT REQUIRED IMPORTED_TARGET nlopt)
find_package(Threads REQUIRED)
# MPI is optional at configure time only so that a machine without the package still builds:
# scripts/setup-deps.sh installs OpenMPI, so CI always has it (and the sweep_mpi test).
find_package(MPI COMPONENTS C QUIET)
set(SCANSIM_HAVE_MPI ${MPI_C_FOUND} PARENT_SCOPE)
if(MPI_C_FOUND)
  set(STD_MPI_SOURCE src/farm_mpi.c src/runner_mpi.c src/tune_mpi.c)
else()
  message(STATUS "study: MPI (libopenmpi-dev) not found: scansim sweep and tune run on threads only")
  set(STD_MPI_SOURCE src/runner_nompi.c)
endif()

scansim_module(scansim_study SOURCES
  src/units.c # the units sidecars of results.csv and journal.csv
  src/study_file.c src/parse_common.c src/sweep_load.c src/design.c src/summary.c src/evaluate.c
  src/journal.c src/runner.c ${STD_MPI_SOURCE} src/plots.c
  src/tune_load.c src/tune_judges.c src/tune_threads.c src/tune.c src/tune_plots.c
  DOOR study HEADERS std_sweep.h std_run.h std_plots.h std_tune.h)
target_link_libraries(scansim_study PUBLIC scansim_capi scansim_servo_rig scansim_render
  PkgConfig::GSL PkgConfig::NLOPT PkgConfig::YAML PkgConfig::PLPLOT Threads::Threads ${MATH_LIBRARY})
target_link_libraries(scansim_study PRIVATE scansim_yaml)
if(MPI_C_FOUND)
  target_link_libraries(scansim_study PUBLIC MPI::MPI_C)
endif()
