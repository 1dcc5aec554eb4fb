add_test(NAME clang_format COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh)
add_test(NAME clang_tidy COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_clang_tidy.sh ${CMAKE_BINARY_DIR})
