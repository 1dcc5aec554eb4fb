# The real-time path allocates nothing. alloc_counter.cpp replaces the allocation functions of
# this executable only.
sot_add_test(rt_alloc_test SOURCES rt_alloc_test.cpp alloc_counter.cpp LINK sot_tutorial_static)
target_link_libraries(rt_alloc_test PRIVATE Threads::Threads)
