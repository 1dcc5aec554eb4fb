# The remote API's method table (docs/protocol.md), independent of the transport.
add_library(sot_api STATIC api/dispatcher.cpp api/methods.cpp api/subscriptions.cpp)
target_link_libraries(sot_api PUBLIC sot_framework PRIVATE nlohmann_json::nlohmann_json sot_warnings)
target_include_directories(sot_api PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/api)

# The API server. server.cpp is the only unit that includes websocketpp: the endpoint and its
# handlers. The rules it applies are free of it: the request checks (http_rules), the routing
# (http_router), the static files, the streaming, and the JSON bodies, the only nlohmann unit.
add_library(sot_server STATIC server/server.cpp server/http_rules.cpp server/http_router.cpp
                              server/static_files.cpp server/streaming.cpp server/json_bodies.cpp)
target_link_libraries(sot_server PUBLIC sot_api PRIVATE websocketpp::websocketpp Boost::headers
                      nlohmann_json::nlohmann_json Threads::Threads sot_warnings)
target_include_directories(sot_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/server)

# The `sot` command line: loads deployments, runs them, checks them, draws their graph.
add_executable(sot cli/main.cpp cli/options.cpp cli/run.cpp cli/serve.cpp cli/call.cpp cli/check.cpp cli/describe.cpp)
# Heavy headers (nlohmann) stay in these few translation units.
target_link_libraries(sot PRIVATE sot_framework sot_server Boost::headers sot_warnings)
# The plugins a deployment names are built with it.
add_dependencies(sot sot_tutorial sot_dynamics sot_features sot_tasks sot_device sot_operators sot_solver)
target_compile_definitions(sot PRIVATE SOT_VERSION="${PROJECT_VERSION}")
sot_install_rpath(sot ${SOT_BIN_TO_LIB})
install(TARGETS sot RUNTIME DESTINATION ${SOT_INSTALL_BINDIR})

# The dashboard, served by `sot run` from share/sot/dashboard/, with the packages its page
# imports at run time (package.json's dependencies; the devDependencies only run its tests).
sot_add_data(dashboard ${CMAKE_CURRENT_SOURCE_DIR}/dashboard
             EXCLUDE node_modules package.json package-lock.json)
file(READ dashboard/package.json manifest)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS dashboard/package.json)
string(JSON count LENGTH "${manifest}" dependencies)
math(EXPR last "${count} - 1")
foreach(i RANGE ${last})
  string(JSON package MEMBER "${manifest}" dependencies ${i})
  install(DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR}/dashboard/node_modules/${package}
          DESTINATION ${SOT_INSTALL_DATADIR}/dashboard/node_modules)
endforeach()

