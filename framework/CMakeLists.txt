add_library(sot_framework SHARED
  src/command.cpp
  src/entity.cpp
  src/error.cpp
  src/factory.cpp
  src/graph.cpp
  src/json.cpp
  src/json_document.cpp
  src/log.cpp
  src/plugin.cpp
  src/plugin_loader.cpp
  src/pool.cpp
  src/scheduler.cpp
  src/signal.cpp
  src/value.cpp)
add_library(sot::framework ALIAS sot_framework)
set_target_properties(sot_framework PROPERTIES OUTPUT_NAME sot VERSION ${PROJECT_VERSION})
target_include_directories(sot_framework PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>)
target_link_libraries(sot_framework PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json
                                           Threads::Threads ${CMAKE_DL_LIBS}
                                    PRIVATE sot_warnings)
# Calls inside the library need not go through the PLT: the tick path is made of them.
target_compile_options(sot_framework PRIVATE -fno-semantic-interposition)
target_compile_definitions(sot_framework PRIVATE SOT_DEFAULT_PLUGIN_DIR="${SOT_PLUGIN_OUTPUT_DIR}")
