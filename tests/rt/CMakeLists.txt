# The real-time path allocates nothing. alloc_counter.cpp replaces the allocation functions of
# this executable only.
sot_add_test(rt_alloc_test SOURCES rt_alloc_test.cpp alloc_counter.cpp LINK sot_tutorial_static)
target_link_libraries(rt_alloc_test PRIVATE Threads::Threads)

# The runtime: loop, modes, requests, faults; the tick statistics.
sot_add_test(rt_runtime_test SOURCES runtime_test.cpp runtime_realtime_test.cpp
             runtime_requests_test.cpp runtime_lifecycle_test.cpp tick_stats_test.cpp
             LINK sot_tutorial_static Threads::Threads)
# The runtime's tick path, counted like rt_alloc_test (its own executable: the counter replaces
# malloc process-wide).
sot_add_test(rt_runtime_alloc_test SOURCES runtime_alloc_test.cpp alloc_counter.cpp
             LINK sot_tutorial_static Threads::Threads)
# Published signal snapshots (Runtime::watch).
sot_add_test(rt_runtime_snapshot_test SOURCES runtime_snapshot_test.cpp
             LINK sot_tutorial_static Threads::Threads)
