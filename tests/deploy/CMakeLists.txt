# The shipped deployments (deploy/*.json), loaded with the real plugins and run in batch.
sot_add_test(deploy_test SOURCES humanoid_test.cpp humanoid_faults_test.cpp ../rt/alloc_counter.cpp)
add_dependencies(deploy_test sot_dynamics sot_device sot_features sot_tasks sot_solver
                 sot_operators)
target_compile_definitions(deploy_test PRIVATE SOT_TEST_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
