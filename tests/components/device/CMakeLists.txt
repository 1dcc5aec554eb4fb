# Tests of the 'device' plugin. alloc_counter.cpp replaces the allocation functions of this
# executable.
sot_add_test(device_test SOURCES device_test.cpp device_params_test.cpp
             device_runtime_test.cpp ../../rt/alloc_counter.cpp
             LINK sot_device_static)
target_compile_definitions(device_test PRIVATE SOT_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
