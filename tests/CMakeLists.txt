find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

# sot_add_test(NAME SOURCES... [LINK targets...]): one GoogleTest executable, its tests
# registered with ctest when ctest runs (not at build time, which keeps builds short).
function(sot_add_test NAME)
  cmake_parse_arguments(ARG "" "" "SOURCES;LINK" ${ARGN})
  add_executable(${NAME} ${ARG_SOURCES})
  target_link_libraries(${NAME} PRIVATE sot_framework GTest::gtest GTest::gtest_main sot_warnings
                                        ${ARG_LINK})
  gtest_discover_tests(${NAME} DISCOVERY_MODE PRE_TEST
                       PROPERTIES ENVIRONMENT "SOT_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endfunction()

add_subdirectory(framework)
add_subdirectory(components)
add_subdirectory(plugins)
add_subdirectory(deployment)
add_subdirectory(bench)
add_subdirectory(rt)
add_subdirectory(web)
add_subdirectory(tools)
add_subdirectory(deploy)
