# yaml: the YAML document reader the loaders share (scene files, bond-graph files, sweep and tune
# files): libyaml's document API with node lines, key look-up, typed reads and errors handed to
# each caller's own error record through a sink (yaml/ydoc.h). Internal like scansim_error:
# scene/, bondgraph/, study/ and the shared library link it PRIVATE, so the door stops there.
scansim_module(scansim_yaml SOURCES src/ydoc.c DOOR yaml HEADERS ydoc.h)
target_link_libraries(scansim_yaml PUBLIC PkgConfig::YAML ${MATH_LIBRARY})
