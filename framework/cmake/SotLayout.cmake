# One layout, relative to a prefix, for the build tree and for an install (docs/architecture.md,
# "The layout"):
#   bin/sot                    the command line, RPATH $ORIGIN/../lib
#   lib/libsot.so              the framework
#   lib/sot/plugins/sot_*.so   the plugins, RPATH $ORIGIN/../.. (libsot's folder)
#   share/sot/                 dashboard/, robots/, deploy/, schema/
# The framework finds the plugins and the data relative to libsot's own file, so either tree
# keeps working when moved; no absolute path is compiled in. The build tree's share/sot/ holds
# links to the source folders, made at configure time.
set(SOT_INSTALL_BINDIR bin)
set(SOT_INSTALL_LIBDIR lib)
set(SOT_INSTALL_PLUGINDIR lib/sot/plugins)
set(SOT_INSTALL_DATADIR share/sot)

set(SOT_PLUGIN_OUTPUT_DIR ${CMAKE_BINARY_DIR}/${SOT_INSTALL_PLUGINDIR})
set(SOT_DATA_OUTPUT_DIR ${CMAKE_BINARY_DIR}/${SOT_INSTALL_DATADIR})
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${SOT_INSTALL_BINDIR})
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/${SOT_INSTALL_LIBDIR})

# The same folders relative to each other: what the framework and the RPATHs are given.
file(RELATIVE_PATH SOT_PLUGIN_SUBDIR /p/${SOT_INSTALL_LIBDIR} /p/${SOT_INSTALL_PLUGINDIR})
file(RELATIVE_PATH SOT_DATA_SUBDIR /p/${SOT_INSTALL_LIBDIR} /p/${SOT_INSTALL_DATADIR})
file(RELATIVE_PATH SOT_BIN_TO_LIB /p/${SOT_INSTALL_BINDIR} /p/${SOT_INSTALL_LIBDIR})
file(RELATIVE_PATH SOT_PLUGIN_TO_LIB /p/${SOT_INSTALL_PLUGINDIR} /p/${SOT_INSTALL_LIBDIR})
string(REGEX REPLACE "/$" "" SOT_PLUGIN_TO_LIB ${SOT_PLUGIN_TO_LIB})

# __FILE__ (in assertion messages, for one) names no source or build folder. Debug information
# keeps its absolute paths, for debuggers.
add_compile_options(-fmacro-prefix-map=${CMAKE_SOURCE_DIR}/= -fmacro-prefix-map=${CMAKE_BINARY_DIR}/=)

# sot_install_rpath(TARGET RELATIVE): TARGET finds libsot at $ORIGIN/RELATIVE, in the build tree
# as once installed, so neither carries the build tree's path.
function(sot_install_rpath TARGET RELATIVE)
  set_target_properties(${TARGET} PROPERTIES INSTALL_RPATH "$ORIGIN/${RELATIVE}"
                                             BUILD_WITH_INSTALL_RPATH ON)
endfunction()

# sot_add_data(NAME SOURCE_DIR [EXCLUDE entries...]): the data folder share/sot/NAME, a link to
# SOURCE_DIR in the build tree (edits show at once) and a copy in the install prefix, without
# the entries of SOURCE_DIR named by EXCLUDE.
function(sot_add_data NAME SOURCE_DIR)
  cmake_parse_arguments(ARG "" "" "EXCLUDE" ${ARGN})
  file(MAKE_DIRECTORY ${SOT_DATA_OUTPUT_DIR})
  file(CREATE_LINK ${SOURCE_DIR} ${SOT_DATA_OUTPUT_DIR}/${NAME} SYMBOLIC)
  set(excluded)
  foreach(entry IN LISTS ARG_EXCLUDE)
    list(APPEND excluded PATTERN ${entry} EXCLUDE)
  endforeach()
  install(DIRECTORY ${SOURCE_DIR}/ DESTINATION ${SOT_INSTALL_DATADIR}/${NAME} ${excluded})
endfunction()
