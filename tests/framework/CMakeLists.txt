sot_add_test(framework_test SOURCES
  caching_test.cpp
  entity_test.cpp
  graph_test.cpp
  json_document_test.cpp
  json_test.cpp
  log_test.cpp
  pool_test.cpp
  scheduler_test.cpp
  signal_test.cpp
  value_test.cpp
  LINK sot_tutorial_static)
target_compile_definitions(framework_test PRIVATE SOT_DOT_EXECUTABLE="dot")

sot_add_test(simbody_setup_test SOURCES simbody_setup_test.cpp LINK sot_simbody)
