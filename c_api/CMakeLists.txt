# The public door: include/scansim/scansim.h, the error record and the version (scansim_error,
# which scene/ and sim/ use too), and the libraries users link. scansim_capi is the static whole
# (used by the CLI and the tests); scansim is the shared library users link
# (find_package(scansim) -> scansim::scansim), which exports only the SCN_API functions
# declared in include/scansim/. Both are made of the same objects.
# scansim_api: the public header alone (include/scansim/), for every module that uses its types.
add_library(scansim_api INTERFACE)
target_include_directories(scansim_api INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
# scansim_error: the error record's functions, and internal/error_internal.h (the setter the
# library's modules use): scene/ and sim/ link it PRIVATE, so the internal door stops there.
add_library(scansim_error_objs OBJECT src/error.c src/version.c)
target_include_directories(scansim_error_objs PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>)
target_link_libraries(scansim_error_objs PUBLIC scansim_api)
target_compile_definitions(scansim_error_objs PRIVATE SCANSIM_BUILDING_LIBRARY)
scansim_warnings(scansim_error_objs)
add_library(scansim_error STATIC $<TARGET_OBJECTS:scansim_error_objs>)
target_include_directories(scansim_error INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>)
target_link_libraries(scansim_error PUBLIC scansim_api)

add_library(scansim_capi INTERFACE)
target_link_libraries(scansim_capi INTERFACE scansim_sim scansim_scene scansim_api
  $<LINK_ONLY:scansim_error>)

# sim's prelinked object is made by a custom command in sim/: say so here, and build it first.
set_source_files_properties(${SCN_SIM_PRELINKED} PROPERTIES GENERATED TRUE EXTERNAL_OBJECT TRUE)
add_library(scansim SHARED $<TARGET_OBJECTS:scansim_error_objs> $<TARGET_OBJECTS:scansim_scene_objs>
  ${SCN_SIM_PRELINKED})
add_library(scansim::scansim ALIAS scansim)
target_include_directories(scansim PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(scansim PRIVATE scansim_servo scansim_plant scansim_mission scansim_render scansim_bg
  scansim_yaml PkgConfig::YAML ${MATH_LIBRARY})
set_target_properties(scansim PROPERTIES VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  LINKER_LANGUAGE CXX)
add_dependencies(scansim scansim_sim)
scansim_warnings(scansim)

# ---- install: headers, library, CMake package, pkg-config file
include(CMakePackageConfigHelpers)
install(DIRECTORY include/scansim DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS scansim EXPORT scansimTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR}
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
  RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
  INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT scansimTargets NAMESPACE scansim::
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/scansim)
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/scansimConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/scansimConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/scansim)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/scansimConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/scansimConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/scansimConfigVersion.cmake
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/scansim)
# The .pc file finds its prefix from its own location, so an installed tree can move.
string(REGEX REPLACE "[^/]+" ".." SCN_PC_UP "${CMAKE_INSTALL_LIBDIR}/pkgconfig")
configure_file(${PROJECT_SOURCE_DIR}/cmake/scansim.pc.in ${CMAKE_CURRENT_BINARY_DIR}/scansim.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/scansim.pc DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig)
