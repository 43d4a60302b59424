# The shared YAML reader (ydoc_*): what reaches a sink, lines, typed reads, key checks.
scansim_add_test(NAME ydoc_reader SOURCES ydoc_reader.c LIBS scansim_yaml)
