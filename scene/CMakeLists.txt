# scene: the scene struct, its schema table, loader and writer, parameters by dotted key.
# Implements the scn_scene_* functions of the public API (c_api/include/scansim/scansim.h).
add_library(scansim_scene_objs OBJECT
  src/schema.c src/defaults.c src/keylines.c src/load.c src/write.c
  src/validate.c src/keys.c src/derived.c)
target_include_directories(scansim_scene_objs PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_definitions(scansim_scene_objs PRIVATE SCANSIM_BUILDING_LIBRARY)
target_link_libraries(scansim_scene_objs PUBLIC scansim_api scansim_plant scansim_servo
  scansim_mission PkgConfig::YAML PRIVATE scansim_error scansim_yaml)
scansim_warnings(scansim_scene_objs)
add_library(scansim_scene STATIC $<TARGET_OBJECTS:scansim_scene_objs>)
scansim_door(scansim_scene NAME scene HEADERS scene.h)
scansim_door(scansim_scene_objs NAME scene HEADERS scene.h)
target_link_libraries(scansim_scene PUBLIC scansim_api scansim_plant scansim_servo
  scansim_mission PkgConfig::YAML PRIVATE scansim_error scansim_yaml)
