# The `sot` command line: loads deployments, runs them, checks them, draws their graph.
add_executable(sot cli/main.cpp cli/options.cpp cli/run.cpp cli/check.cpp cli/describe.cpp)
# Heavy headers (nlohmann) stay in these few translation units.
target_link_libraries(sot PRIVATE sot_framework sot_warnings)
# The plugins a deployment names are built with it.
add_dependencies(sot sot_tutorial sot_dynamics sot_features sot_tasks sot_device sot_operators sot_solver)
target_compile_definitions(sot PRIVATE SOT_VERSION="${PROJECT_VERSION}")
