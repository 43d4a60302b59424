# The test suite. One add_test per test executable, named by module prefix
# (servo_*, plant_*, bg_*, sim_*, mission_*, render_*, validate_*, api_*).
# Unit tests use cmocka. Each tests/<folder>/ with a CMakeLists.txt is picked up.
pkg_check_modules(CMOCKA REQUIRED IMPORTED_TARGET cmocka)

# scansim_add_test(NAME n SOURCES a.c ... [LIBS l ...] [TIMEOUT s])
function(scansim_add_test)
  cmake_parse_arguments(T "" "NAME;TIMEOUT" "SOURCES;LIBS" ${ARGN})
  scansim_executable(${T_NAME} SOURCES ${T_SOURCES} LIBS PkgConfig::CMOCKA ${T_LIBS})
  set_target_properties(${T_NAME} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  target_compile_definitions(${T_NAME} PRIVATE
    SCANSIM_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SCANSIM_BINARY_DIR="${CMAKE_BINARY_DIR}")
  # Each test in a directory of its own: tests of one folder that write files of the same name
  # (alone0.png, ...) run at once under ctest -j and would read each other's.
  set(wd ${CMAKE_CURRENT_BINARY_DIR}/${T_NAME}.d)
  file(MAKE_DIRECTORY ${wd})
  add_test(NAME ${T_NAME} COMMAND ${T_NAME} WORKING_DIRECTORY ${wd})
  if(NOT T_TIMEOUT)
    set(T_TIMEOUT 300)
  endif()
  set_tests_properties(${T_NAME} PROPERTIES TIMEOUT ${T_TIMEOUT})
endfunction()

file(GLOB SCANSIM_TEST_DIRS LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(d ${SCANSIM_TEST_DIRS})
  if(IS_DIRECTORY ${d} AND EXISTS ${d}/CMakeLists.txt)
    add_subdirectory(${d})
  endif()
endforeach()
