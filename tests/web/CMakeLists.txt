# The `sot` command line, run as a user runs it.
sot_add_test(cli_test SOURCES cli_test.cpp process.cpp LINK sot_tutorial_model)
target_compile_definitions(cli_test PRIVATE SOT_CLI="$<TARGET_FILE:sot>"
                                            SOT_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_test sot)

# The API server, real on a free loopback port, with real HTTP and WebSocket clients.
sot_add_test(api_server_test SOURCES api_methods_test.cpp api_errors_test.cpp api_stream_test.cpp
             api_graph_test.cpp
             http_client.cpp ws_client.cpp stalled_client.cpp LINK sot_server Boost::headers websocketpp::websocketpp
             nlohmann_json::nlohmann_json)
target_compile_definitions(api_server_test PRIVATE SOT_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(api_server_test sot_tutorial sot_operators)

sot_add_test(http_rules_test SOURCES http_rules_test.cpp LINK sot_server)
# The server's parts that need no socket: routing, static files, streaming, JSON bodies.
sot_add_test(http_server_parts_test SOURCES http_router_test.cpp static_files_test.cpp
             streaming_test.cpp json_bodies_test.cpp LINK sot_server nlohmann_json::nlohmann_json)

sot_add_test(cli_call_test SOURCES cli_call_test.cpp process.cpp LINK Boost::headers
             nlohmann_json::nlohmann_json)
target_compile_definitions(cli_call_test PRIVATE SOT_CLI="$<TARGET_FILE:sot>"
                                                 SOT_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_call_test sot)

# The Python client (web/python) and the examples of docs/examples, against real servers.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
add_test(NAME python_client COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/python_client_test.py
         $<TARGET_FILE:sot> ${PROJECT_SOURCE_DIR})
set_tests_properties(python_client PROPERTIES TIMEOUT 180)

# The dashboard (web/dashboard): its logic and its protocol client under node's test runner, and
# the whole page in headless Chromium, both against real servers. `make deps` installs node, the
# dashboard's packages (npm ci) and Chromium.
find_program(NODE_EXECUTABLE NAMES node nodejs REQUIRED)
set(DASHBOARD_TESTS ${CMAKE_CURRENT_SOURCE_DIR}/dashboard)
set(DASHBOARD_ENV SOT_BIN=$<TARGET_FILE:sot> SOT_ROOT=${PROJECT_SOURCE_DIR}
                  SOT_ARTIFACTS=${PROJECT_BINARY_DIR}/test-artifacts/dashboard)
add_test(NAME dashboard_unit
         COMMAND ${NODE_EXECUTABLE} --test ${DASHBOARD_TESTS}/lib.test.mjs ${DASHBOARD_TESTS}/client.test.mjs)
add_test(NAME dashboard_browser COMMAND ${NODE_EXECUTABLE} --test ${DASHBOARD_TESTS}/dashboard.e2e.mjs)
set_tests_properties(dashboard_unit PROPERTIES TIMEOUT 180 ENVIRONMENT "${DASHBOARD_ENV}")
set_tests_properties(dashboard_browser PROPERTIES TIMEOUT 300 ENVIRONMENT "${DASHBOARD_ENV}"
                     RUN_SERIAL TRUE)
