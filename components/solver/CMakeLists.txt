# Plugin 'solver': the hierarchical least-squares library (no entity code, so tests and the
# benchmark use it directly) and the SOT entity built on it.
add_library(sot_solver_core STATIC pivoted_lq.cpp hierarchical_solver.cpp active_set.cpp)
target_link_libraries(sot_solver_core PUBLIC sot_framework Eigen3::Eigen PRIVATE sot_warnings)
target_include_directories(sot_solver_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(sot_solver_core PROPERTIES POSITION_INDEPENDENT_CODE ON)

sot_add_plugin(solver SOURCES sot_entity.cpp sot_control.cpp plugin.cpp LINK sot_solver_core)
