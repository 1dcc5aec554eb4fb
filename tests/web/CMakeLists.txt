# The `sot` command line, run as a user runs it.
sot_add_test(cli_test SOURCES cli_test.cpp process.cpp LINK sot_tutorial_model)
target_compile_definitions(cli_test PRIVATE SOT_CLI="$<TARGET_FILE:sot>"
                                            SOT_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(cli_test sot)
