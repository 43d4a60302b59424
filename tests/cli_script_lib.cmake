# Helpers of the CLI tests written as CMake scripts (cmake -P): run a command and keep its exit
# code and output; expect a condition or fail naming the test (CLI_TEST) and showing the output.
function(run)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
  set(rc "${rc}" PARENT_SCOPE)
  set(out "${out}" PARENT_SCOPE)
  set(err "${err}" PARENT_SCOPE)
endfunction()
function(expect msg)
  if(NOT (${ARGN}))
    message(FATAL_ERROR "${CLI_TEST}: ${msg}\nstdout: ${out}\nstderr: ${err}")
  endif()
endfunction()
