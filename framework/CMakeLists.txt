# The descriptor schema is compiled in, so that validation does not depend on where the
# sources are; the file stays the one users point their editors at.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/schema/deployment.schema.json SOT_DEPLOYMENT_SCHEMA)
configure_file(src/deployment/schema.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/deployment_schema.cpp
               @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS schema/deployment.schema.json)

add_library(sot_framework SHARED
  src/command.cpp
  src/entity.cpp
  src/error.cpp
  src/fault.cpp
  src/factory.cpp
  src/graph.cpp
  src/json.cpp
  src/json_document.cpp
  src/log.cpp
  src/paths.cpp
  src/metadata.cpp
  src/plugin.cpp
  src/plugin_loader.cpp
  src/pool.cpp
  src/scheduler.cpp
  src/signal.cpp
  src/validation.cpp
  src/value.cpp
  src/runtime.cpp
  src/runtime_loop.cpp
  src/runtime_watch.cpp
  src/tick_stats.cpp
  src/json_schema.cpp
  src/params.cpp
  src/params_json.cpp
  src/deployment/builder.cpp
  src/deployment/diagnostics.cpp
  src/deployment/export.cpp
  src/deployment/live.cpp
  src/deployment/loader.cpp
  src/deployment/merge.cpp
  src/deployment/reader.cpp
  src/deployment/substitute.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/deployment_schema.cpp)
add_library(sot::framework ALIAS sot_framework)
set_target_properties(sot_framework PROPERTIES OUTPUT_NAME sot VERSION ${PROJECT_VERSION})
target_include_directories(sot_framework PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sot_framework PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                                           Threads::Threads ${CMAKE_DL_LIBS}
                                    PRIVATE sot_warnings)
# Calls inside the library need not go through the PLT: the tick path is made of them.
target_compile_options(sot_framework PRIVATE -fno-semantic-interposition)
# Relative to libsot's folder, never absolute (SotLayout.cmake).
target_compile_definitions(sot_framework PRIVATE SOT_PLUGIN_SUBDIR="${SOT_PLUGIN_SUBDIR}"
                                                 SOT_DATA_SUBDIR="${SOT_DATA_SUBDIR}")
target_include_directories(sot_framework PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src/deployment)

install(TARGETS sot_framework LIBRARY DESTINATION ${SOT_INSTALL_LIBDIR})
sot_add_data(schema ${CMAKE_CURRENT_SOURCE_DIR}/schema)
