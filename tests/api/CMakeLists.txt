# The public API as a user's program sees it: only scansim/scansim.h is included.
foreach(t api_version_status api_scene_keys api_sensor_table api_reset_state api_results api_misuse)
  scansim_add_test(NAME ${t} SOURCES ${t}.c LIBS scansim_capi)
endforeach()
# api_results compares with the command line: it runs the scansim binary
add_dependencies(api_results scansim_cli)
# results through the library use threads of their own (timeseries.csv's writer, the plots'
# pages made ready during the run, their PNG encoding); ThreadSanitizer runs it (label tsan)
set_tests_properties(api_results PROPERTIES LABELS tsan)
# N simulations in N threads, bit-identical to one by one; ThreadSanitizer runs it (label tsan)
find_package(Threads REQUIRED)
scansim_add_test(NAME api_threads SOURCES api_threads.c LIBS scansim_capi Threads::Threads)
set_tests_properties(api_threads PROPERTIES LABELS tsan)
