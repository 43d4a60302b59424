# scansim: radar scanner simulator (Simbody plant + C servo layer + bond-graph engine).
# All build logic lives here; the top-level Makefile only wraps these commands.
cmake_minimum_required(VERSION 3.18)
project(scansim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_C_STANDARD 11)
set(CMAKE_C_STANDARD_REQUIRED ON)
set(CMAKE_C_EXTENSIONS OFF)
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)   # module libraries go into libscansim.so
set(CMAKE_C_VISIBILITY_PRESET hidden)      # only SCN_API symbols leave libscansim.so
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)

option(SCANSIM_WERROR   "Treat warnings as errors (on in CI)" OFF)
option(SCANSIM_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SCANSIM_BUILD_TESTS "Build the test suite" ON)
option(SCANSIM_BUILD_BENCH "Build the benchmarks" ON)
option(SCANSIM_FUZZ     "Build the libFuzzer harnesses, everything instrumented (clang; make fuzz)" OFF)
option(SCANSIM_TSAN     "Build with ThreadSanitizer (make test-tsan)" OFF)

include(GNUInstallDirs)
list(APPEND CMAKE_MODULE_PATH ${PROJECT_SOURCE_DIR}/cmake)
include(ScansimHelpers)
# Whole-build instrumentation for the fuzzers (coverage and ASan/UBSan in every module, so
# the fuzzers see inside the library) and for ThreadSanitizer; both are separate build trees.
if(SCANSIM_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SCANSIM_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=thread)
endif()

# ---- dependencies (all Debian bookworm packages; scripts/setup-deps.sh installs them)
find_package(SUNDIALS 6 REQUIRED CONFIG)
find_package(Simbody 3.7 REQUIRED CONFIG)
find_package(PkgConfig REQUIRED)
pkg_check_modules(YAML   REQUIRED IMPORTED_TARGET yaml-0.1)
# OSMesa, libpng, PLplot and cairo are looked up in render/, which uses them.
find_library(MATH_LIBRARY m REQUIRED)

# The angle constants every module shares: the header c_api/include/scansim/units.h alone.
add_library(scansim_units INTERFACE)
scansim_door(scansim_units NAME scansim HEADERS c_api/include/scansim/units.h)

# ---- modules, bottom-up (each folder is one static library with one header door)
add_subdirectory(numerics)  # sources the SUNDIALS users compile in (before servo/, sim/, bondgraph/)
add_subdirectory(servo)
add_subdirectory(mission)
add_subdirectory(plant_simbody)
add_subdirectory(yaml)      # the YAML reader of bondgraph/, scene/ and study/ (internal)
add_subdirectory(bondgraph)
add_subdirectory(render)
add_subdirectory(scene)
add_subdirectory(sim)
add_subdirectory(c_api)   # after sim/: the shared library takes sim's prelinked object
add_subdirectory(study)   # sweeps and tuning (scansim sweep|tune)
add_subdirectory(apps)

add_subdirectory(examples)
add_subdirectory(fuzz)      # harnesses; the fuzzers themselves only with SCANSIM_FUZZ

if(SCANSIM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(SCANSIM_BUILD_BENCH)
  add_subdirectory(bench)
endif()
