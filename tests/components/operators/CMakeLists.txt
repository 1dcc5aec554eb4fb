# Tests of the 'operators' plugin. alloc_counter.cpp replaces the allocation functions of this
# executable only (alloc_test.cpp counts them).
sot_add_test(operators_test SOURCES
             algebra_test.cpp alloc_test.cpp integration_test.cpp joint_limitator_test.cpp oscillator_test.cpp
             operators_test_support.cpp pose_ops_test.cpp rotation_test.cpp test_plugin.cpp
             ../../rt/alloc_counter.cpp
             LINK sot_operators_static)
