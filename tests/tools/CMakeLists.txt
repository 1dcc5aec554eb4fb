add_test(NAME clang_format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh)
add_test(NAME clang_tidy COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_clang_tidy.sh ${CMAKE_BINARY_DIR})

# `cmake --install` into a temporary prefix, moved, then run from elsewhere.
add_test(NAME install_test COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/install_test.sh ${CMAKE_COMMAND}
                                   ${CMAKE_BINARY_DIR} ${PROJECT_SOURCE_DIR} $<TARGET_FILE:sot>)
set_tests_properties(install_test PROPERTIES TIMEOUT 120)
