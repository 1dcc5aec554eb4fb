# Signal-graph overhead against direct calls; the smoke test keeps the benchmark building and
# running (its figures mean nothing at that duration).
add_executable(sot-bench-signals bench_signals.cpp)
target_link_libraries(sot-bench-signals PRIVATE sot_framework sot_tutorial_static
                                                benchmark::benchmark sot_warnings)
add_test(NAME bench_signals_smoke COMMAND sot-bench-signals --benchmark_min_time=0.01)
set_tests_properties(bench_signals_smoke PROPERTIES TIMEOUT 60)

# The Runtime's batch loop against the bare scheduler loop, per tick.
add_executable(sot-bench-runtime bench_runtime.cpp)
target_link_libraries(sot-bench-runtime PRIVATE sot_framework sot_tutorial_static
                                                benchmark::benchmark sot_warnings)
add_test(NAME bench_runtime_smoke COMMAND sot-bench-runtime --benchmark_min_time=0.01)
set_tests_properties(bench_runtime_smoke PROPERTIES TIMEOUT 60)

# The native dynamics engine against KDL and the Simbody twin, per part of the control-side
# update, on TALOS from the robots corpus (skipped when absent) and the shipped adult humanoid
# (README.md). KDL is used by this benchmark only; Debian's orocos_kdl config defines no imported
# target, only variables (the library is orocos-kdl). Simbody refuses TALOS's non-physical
# inertias: the bench uses the tests' physical copy of that URDF.
find_package(orocos_kdl CONFIG REQUIRED)
add_executable(sot-bench-dynamics bench_dynamics.cpp bench_dynamics_robots.cpp
                                  bench_dynamics_runners.cpp kdl_tree.cpp
                                  ../components/dynamics/simbody_physical_copy.cpp
                                  ../components/dynamics/test_models.cpp)
target_include_directories(sot-bench-dynamics SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
target_include_directories(sot-bench-dynamics PRIVATE ${PROJECT_SOURCE_DIR}/tests/components/dynamics)
target_link_libraries(sot-bench-dynamics PRIVATE sot_dynamics_model sot_dynamics_simbody
                                                 ${orocos_kdl_LIBRARIES} benchmark::benchmark
                                                 sot_warnings)
target_compile_definitions(sot-bench-dynamics PRIVATE
                           SOT_ROBOTS_CORPUS="${PROJECT_SOURCE_DIR}/../shared/robots-corpus"
                           SOT_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
                           SOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_test(NAME bench_dynamics_smoke COMMAND sot-bench-dynamics --benchmark_min_time=0.01)
set_tests_properties(bench_dynamics_smoke PROPERTIES TIMEOUT 120)

# The hierarchical solver against the upstream SVD cascade, and with joint limits binding
# (README.md).
add_executable(sot-bench-solver bench_solver.cpp)
target_link_libraries(sot-bench-solver PRIVATE sot_solver_core benchmark::benchmark sot_warnings)
add_test(NAME bench_solver_smoke COMMAND sot-bench-solver --benchmark_min_time=0.01)
set_tests_properties(bench_solver_smoke PROPERTIES TIMEOUT 60)

# A whole tick of deploy/humanoid.json through the graph against the same computations called
# directly (README.md). It loads the real plugins, and uses their static libraries' functions
# for the direct code.
add_executable(sot-bench-tick bench_tick.cpp direct_humanoid.cpp)
target_link_libraries(sot-bench-tick PRIVATE sot_dynamics_model sot_features_static
                                             sot_operators_static sot_device_static
                                             sot_solver_core benchmark::benchmark sot_warnings)
target_compile_definitions(sot-bench-tick PRIVATE SOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sot-bench-tick sot_dynamics sot_device sot_features sot_tasks sot_solver
                 sot_operators)
add_test(NAME bench_tick_smoke COMMAND sot-bench-tick --benchmark_min_time=0.01)
set_tests_properties(bench_tick_smoke PROPERTIES TIMEOUT 120)

# The API server under load (20 clients x 50 signals at 50 Hz) against the idle loop, in real
# time (README.md). The smoke test runs each scenario for half a second.
add_executable(sot-bench-api bench_api.cpp ../web/http_client.cpp ../web/ws_client.cpp)
target_link_libraries(sot-bench-api PRIVATE sot_server Boost::headers websocketpp::websocketpp
                                            benchmark::benchmark sot_warnings)
target_compile_definitions(sot-bench-api PRIVATE SOT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(sot-bench-api sot_dynamics sot_device sot_features sot_tasks sot_solver
                 sot_operators)
add_test(NAME bench_api_smoke COMMAND sot-bench-api --api_seconds=0.5)
set_tests_properties(bench_api_smoke PROPERTIES TIMEOUT 120)
