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
