# The solver library against independent references (reference.cpp: the SVD cascade, the
# brute-force enumeration of active sets), the SOT entity through deployments with test-local
# tasks, and the tick path's allocations (alloc_counter.cpp counts them process-wide).
sot_add_test(solver_test SOURCES reference.cpp hierarchy_test.cpp inequality_test.cpp
             test_entities.cpp sot_entity_test.cpp sot_limits_test.cpp solver_alloc_test.cpp
             ../../rt/alloc_counter.cpp
             LINK sot_solver_static sot_solver_core)
