# Replay of the fuzz corpora (fuzz/corpus/<name>/) and of every input a fuzzer found a bug with
# (tests/fuzz/regressions/<name>/) through the harnesses of fuzz/, in the normal suite: seconds.
foreach(h ${SCANSIM_FUZZ_HARNESSES})
  scansim_executable(fuzz_replay_${h} SOURCES replay_main.c LIBS fuzz_${h}_harness)
  set_target_properties(fuzz_replay_${h} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  add_test(NAME fuzz_replay_${h} COMMAND fuzz_replay_${h}
    ${PROJECT_SOURCE_DIR}/fuzz/corpus/${h} ${CMAKE_CURRENT_SOURCE_DIR}/regressions/${h})
  set_tests_properties(fuzz_replay_${h} PROPERTIES TIMEOUT 120)
endforeach()
