# Tests of the 'tasks' plugin, with test-local features (test_features.hpp). alloc_counter.cpp
# replaces the allocation functions of this executable.
sot_add_test(tasks_test SOURCES task_test.cpp gain_adaptive_test.cpp task_unilateral_test.cpp
             task_deployment_test.cpp task_alloc_test.cpp ../../rt/alloc_counter.cpp
             LINK sot_tasks_static)
