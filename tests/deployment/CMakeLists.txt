# Deployment descriptors: reading, validation, building, export and merge.
sot_add_test(deployment_test SOURCES loader_test.cpp export_test.cpp template_test.cpp live_test.cpp resolve_test.cpp
             LINK sot_tutorial_static sot_tutorial_model)
target_compile_definitions(deployment_test PRIVATE SOT_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# The corpus of malformed descriptors (malformed/, goldens in malformed/expected.json): each one
# refused with its expected diagnostics, by the loader in process and by `sot check`.
sot_add_test(deployment_malformed_test
             SOURCES malformed_corpus.cpp malformed_test.cpp malformed_cli_test.cpp
             LINK sot_tutorial_static)
add_dependencies(deployment_malformed_test sot)
target_compile_definitions(deployment_malformed_test PRIVATE
  SOT_MALFORMED_SOURCE_DIR="${PROJECT_SOURCE_DIR}" SOT_MALFORMED_SOT="$<TARGET_FILE:sot>")
# The whole corpus in one process, under a name `ctest -R malformed` selects with the cases.
add_test(NAME deployment_malformed_all COMMAND deployment_malformed_test)
set_tests_properties(deployment_malformed_all PROPERTIES
                     ENVIRONMENT "SOT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
