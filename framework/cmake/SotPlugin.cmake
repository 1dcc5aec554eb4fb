# sot_add_plugin(NAME SOURCES... [LINK targets...])
#
# Builds plugin NAME twice from one set of objects:
#   sot_NAME_static  a static library for tests, registered with
#                    sot::registerPlugin(factory, "NAME", &sot_plugin_register_NAME)
#   sot_NAME         the shared module lib/sot/plugins/sot_NAME.so, found by the plugin
#                    loader beside libsot, in the build tree and once installed.
# The sources must contain `SOT_PLUGIN(NAME) { registry.add<...>(...); }`.
function(sot_add_plugin NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  set(objects sot_${NAME}_static)
  add_library(${objects} STATIC ${ARG_SOURCES})
  target_link_libraries(${objects} PUBLIC sot_framework ${ARG_LINK} PRIVATE sot_warnings)
  target_include_directories(${objects} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
  # Its objects also go into the shared module.
  set_target_properties(${objects} PROPERTIES POSITION_INDEPENDENT_CODE ON)

  set(entry ${CMAKE_CURRENT_BINARY_DIR}/sot_${NAME}_entry.cpp)
  file(WRITE ${entry}.in "#include <sot/plugin.hpp>\nSOT_PLUGIN_EXPORT(${NAME})\n")
  configure_file(${entry}.in ${entry} COPYONLY)
  add_library(sot_${NAME} MODULE ${entry})
  target_link_libraries(sot_${NAME} PRIVATE -Wl,--whole-archive ${objects} -Wl,--no-whole-archive
                                            sot_framework ${ARG_LINK})
  set_target_properties(sot_${NAME} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY
                                                          ${SOT_PLUGIN_OUTPUT_DIR})
  sot_install_rpath(sot_${NAME} ${SOT_PLUGIN_TO_LIB})
  install(TARGETS sot_${NAME} LIBRARY DESTINATION ${SOT_INSTALL_PLUGINDIR})
endfunction()
