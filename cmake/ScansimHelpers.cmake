# Helpers shared by every folder's CMakeLists.txt.

# Warnings for one target (C or C++); -Werror when SCANSIM_WERROR is on.
function(scansim_warnings target)
  # -Wno-missing-field-initializers: a partial aggregate initializer zero-fills the rest by the
  # standard, and {.a = 1} / {"name", y} are how this code fills option structs
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wno-missing-field-initializers
    $<$<COMPILE_LANGUAGE:C>:-Wstrict-prototypes -Wmissing-prototypes>)
  if(SCANSIM_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(SCANSIM_SANITIZE)
    target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer
      -fno-sanitize-recover=undefined)
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
endfunction()

# Simbody 3.7 (Debian) changes struct layouts under NDEBUG and the library was built
# without it: every translation unit that includes Simbody headers must be compiled
# with NDEBUG undefined, whatever the build type (see docs/architecture.md, "Known traps").
function(scansim_use_simbody target)
  target_compile_options(${target} PRIVATE -UNDEBUG)
  target_include_directories(${target} SYSTEM PRIVATE ${Simbody_INCLUDE_DIR})
  target_link_libraries(${target} PRIVATE ${Simbody_LIBRARIES})
endfunction()

# libSimTKmath exports an old bundled SUNDIALS under the same symbol names as
# SUNDIALS 6. We link SUNDIALS statically and keep its symbols out of the dynamic
# symbol table (--exclude-libs,ALL), so our CVODE/IDA calls bind to SUNDIALS 6 and
# Simbody's internal calls bind to its own copy. tests/platform checks both work.
function(scansim_use_sundials target visibility)
  target_link_libraries(${target} ${visibility}
    SUNDIALS::cvode_static SUNDIALS::ida_static
    SUNDIALS::sunlinsoldense_static SUNDIALS::sunmatrixdense_static
    SUNDIALS::sunlinsolband_static SUNDIALS::sunmatrixband_static
    SUNDIALS::sunnonlinsolnewton_static
    SUNDIALS::nvecserial_static SUNDIALS::generic_static)
  # Not ALL: libscansim.so must still export the SCN_API symbols of our own archives.
  set(_hide "libsundials_cvode.a:libsundials_ida.a:libsundials_sunlinsoldense.a:libsundials_sunmatrixdense.a:libsundials_sunlinsolband.a:libsundials_sunmatrixband.a:libsundials_sunnonlinsolnewton.a:libsundials_nvecserial.a:libsundials_generic.a")
  target_link_options(${target} PUBLIC -Wl,--exclude-libs,${_hide})
endfunction()

# scansim_door(target NAME prefix HEADERS h...): the module's one door. The headers listed,
# and only they, become reachable as "<prefix>/<header>" for the target and whatever links it:
# they are linked into <build>/doors/<target>/<prefix>/, which is the include path the target
# exports. Nothing else of the folder (its src/, its private headers) is on anyone's path, so a
# module cannot reach into another's insides. An INTERFACE target gets an INTERFACE door.
function(scansim_door target)
  cmake_parse_arguments(D "" "NAME" "HEADERS" ${ARGN})
  set(door ${CMAKE_BINARY_DIR}/doors/${target})
  file(REMOVE_RECURSE ${door})
  file(MAKE_DIRECTORY ${door}/${D_NAME})
  foreach(h ${D_HEADERS})
    get_filename_component(name ${h} NAME)
    get_filename_component(abs ${h} ABSOLUTE BASE_DIR ${CMAKE_CURRENT_SOURCE_DIR})
    file(CREATE_LINK ${abs} ${door}/${D_NAME}/${name} SYMBOLIC)
  endforeach()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${D_HEADERS})
  get_target_property(type ${target} TYPE)
  if(type STREQUAL "INTERFACE_LIBRARY")
    target_include_directories(${target} INTERFACE $<BUILD_INTERFACE:${door}>)
  else()
    target_include_directories(${target} PUBLIC $<BUILD_INTERFACE:${door}>)
  endif()
endfunction()

# A module's static library with its door: scansim_module(target SOURCES ... DOOR prefix
# HEADERS ...). Its own sources reach their private headers by relative paths.
function(scansim_module target)
  cmake_parse_arguments(M "" "DOOR" "SOURCES;HEADERS" ${ARGN})
  add_library(${target} STATIC ${M_SOURCES})
  target_link_libraries(${target} PUBLIC scansim_units)
  if(M_DOOR)
    scansim_door(${target} NAME ${M_DOOR} HEADERS ${M_HEADERS})
  endif()
  scansim_warnings(${target})
endfunction()

# One executable that runs as the program of a sanitizer-aware build.
function(scansim_executable target)
  cmake_parse_arguments(E "" "" "SOURCES;LIBS" ${ARGN})
  add_executable(${target} ${E_SOURCES})
  target_link_libraries(${target} PRIVATE ${E_LIBS})
  scansim_warnings(${target})
endfunction()

# scansim_prelink_sundials(NAME name OBJECTS objlib KEEP pattern... OUTPUT_VAR var)
# The robust cure for the SUNDIALS/libSimTKmath symbol clash: in an executable that also
# links Simbody, the link order decides whether a call to, say, N_VGetArrayPointer binds to
# SUNDIALS 6 or to libSimTKmath's old copy (--exclude-libs does not help when the linker
# never pulls the archive member because the shared library already defines the symbol).
# So the objects of objlib are combined with the SUNDIALS 6 archives by `ld -r` and every
# defined symbol except those matching KEEP (the module's prefix as a wildcard, e.g. "srv_*",
# "bg_*", "scn_*") is made local: the
# CVODE/IDA calls are bound inside the object whatever the final link order. The path of the
# resulting object file is put in var, to be listed among a library's sources (the servo rig
# was the first to need this; see servo/CMakeLists.txt).
function(scansim_prelink_sundials)
  cmake_parse_arguments(P "" "NAME;OBJECTS;OUTPUT_VAR" "KEEP" ${ARGN})
  set(out ${CMAKE_CURRENT_BINARY_DIR}/${P_NAME}_prelinked.o)
  set(keep_args "")
  foreach(k ${P_KEEP})
    list(APPEND keep_args "--keep-global-symbol=${k}")
  endforeach()
  add_custom_command(OUTPUT ${out}
    COMMAND ${CMAKE_LINKER} -r -o ${out}.tmp $<TARGET_OBJECTS:${P_OBJECTS}>
      --start-group
      $<TARGET_FILE:SUNDIALS::cvode_static> $<TARGET_FILE:SUNDIALS::ida_static>
      $<TARGET_FILE:SUNDIALS::arkode_static>
      $<TARGET_FILE:SUNDIALS::sunlinsoldense_static> $<TARGET_FILE:SUNDIALS::sunmatrixdense_static>
      $<TARGET_FILE:SUNDIALS::sunlinsolband_static> $<TARGET_FILE:SUNDIALS::sunmatrixband_static>
      $<TARGET_FILE:SUNDIALS::sunnonlinsolnewton_static>
      $<TARGET_FILE:SUNDIALS::nvecserial_static> $<TARGET_FILE:SUNDIALS::generic_static>
      --end-group
    COMMAND ${CMAKE_OBJCOPY} --wildcard ${keep_args} ${out}.tmp ${out}
    DEPENDS ${P_OBJECTS} $<TARGET_OBJECTS:${P_OBJECTS}>
    COMMAND_EXPAND_LISTS
    COMMENT "Prelinking ${P_NAME} with SUNDIALS 6 (SUNDIALS symbols kept private)")
  set(${P_OUTPUT_VAR} ${out} PARENT_SCOPE)
endfunction()
