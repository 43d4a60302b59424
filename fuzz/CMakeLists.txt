# Fuzz harnesses (issue 14): fuzz_<name>.c holds one LLVMFuzzerTestOneInput. Each is an object
# library used two ways:
#  - fuzz_<name>: a libFuzzer program, built only with SCANSIM_FUZZ=ON and a compiler that
#    links -fsanitize=fuzzer (clang): `make fuzz` configures build-fuzz/ that way, runs each to
#    a plateau and merges what it found into fuzz/corpus/<name>/;
#  - fuzz_replay_<name> (tests/fuzz/): any compiler, feeds the harness every file of
#    fuzz/corpus/<name>/ and tests/fuzz/regressions/<name>/ in the normal suite.
# Dictionaries: fuzz/dict/ (scene.dict is generated from the schema by make_dicts.sh).
add_library(fuzz_scene_harness OBJECT fuzz_scene.c)
target_link_libraries(fuzz_scene_harness PUBLIC scansim_capi)
add_library(fuzz_bg_harness OBJECT fuzz_bg.c)
target_link_libraries(fuzz_bg_harness PUBLIC scansim_bg)
add_library(fuzz_cli_args_harness OBJECT fuzz_cli_args.c ${PROJECT_SOURCE_DIR}/apps/run_args.c)
target_include_directories(fuzz_cli_args_harness PRIVATE ${PROJECT_SOURCE_DIR}/apps)
target_link_libraries(fuzz_cli_args_harness PUBLIC scansim_capi)
set(SCANSIM_FUZZ_HARNESSES scene bg cli_args CACHE INTERNAL "fuzz harnesses")
foreach(h ${SCANSIM_FUZZ_HARNESSES})
  scansim_warnings(fuzz_${h}_harness)
endforeach()

if(SCANSIM_FUZZ)
  include(CheckCSourceCompiles)
  set(CMAKE_REQUIRED_FLAGS -fsanitize=fuzzer)
  check_c_source_compiles("#include <stddef.h>
    #include <stdint.h>
    int LLVMFuzzerTestOneInput(const uint8_t *d, size_t n) { (void)d; (void)n; return 0; }"
    SCANSIM_HAVE_LIBFUZZER)
  unset(CMAKE_REQUIRED_FLAGS)
  if(NOT SCANSIM_HAVE_LIBFUZZER)
    message(FATAL_ERROR "SCANSIM_FUZZ needs a compiler that links -fsanitize=fuzzer (clang)")
  endif()
  foreach(h ${SCANSIM_FUZZ_HARNESSES})
    add_executable(fuzz_${h} $<TARGET_OBJECTS:fuzz_${h}_harness>)
    target_link_libraries(fuzz_${h} PRIVATE fuzz_${h}_harness)
    target_link_options(fuzz_${h} PRIVATE -fsanitize=fuzzer)
    set_target_properties(fuzz_${h} PROPERTIES LINKER_LANGUAGE CXX RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  endforeach()
endif()
