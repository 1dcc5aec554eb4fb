# Deliberately broken plugins for the loader tests. They live outside the plugin folder so that
# nothing but these tests ever finds them.
set(broken_dir ${CMAKE_CURRENT_BINARY_DIR}/broken)
set(shadow_dir ${CMAKE_CURRENT_BINARY_DIR}/shadow)

# Not an ELF file at all, under a plugin's name.
set(not_a_library ${broken_dir}/sot_not_a_library.so)
file(WRITE ${not_a_library} "This is a text file, not a shared library.\n")

# broken_plugin(NAME SOURCE [DIR dir] [FILE base]): module DIR/FILE.so (by default
# broken/sot_NAME.so) built from SOURCE, as target plugin_test_NAME.
set(broken_targets)
function(broken_plugin NAME SOURCE)
  cmake_parse_arguments(ARG "" "DIR;FILE" "" ${ARGN})
  if(NOT ARG_DIR)
    set(ARG_DIR ${broken_dir})
  endif()
  if(NOT ARG_FILE)
    set(ARG_FILE sot_${NAME})
  endif()
  add_library(plugin_test_${NAME} MODULE ${SOURCE})
  target_link_libraries(plugin_test_${NAME} PRIVATE sot_framework sot_warnings)
  set_target_properties(plugin_test_${NAME} PROPERTIES PREFIX "" OUTPUT_NAME ${ARG_FILE}
                                                       LIBRARY_OUTPUT_DIRECTORY ${ARG_DIR})
  set(broken_targets ${broken_targets} plugin_test_${NAME} PARENT_SCOPE)
endfunction()

broken_plugin(no_entry no_entry.cpp)
broken_plugin(null_entry null_entry.cpp)
broken_plugin(entry_throws entry_throws.cpp)
broken_plugin(abi_version abi_version.cpp)
broken_plugin(compiler_abi compiler_abi.cpp)
broken_plugin(build_fingerprint build_fingerprint.cpp)
broken_plugin(duplicate_type duplicate_type.cpp)
broken_plugin(type_twice type_twice.cpp)
broken_plugin(throws throws.cpp)
broken_plugin(throws_non_standard throws_non_standard.cpp)
broken_plugin(unresolved unresolved.cpp)
broken_plugin(shadow_tutorial shadow_tutorial.cpp DIR ${shadow_dir} FILE sot_tutorial)

sot_add_test(plugin_loader_test SOURCES plugin_loader_test.cpp LINK sot_tutorial_static)
add_dependencies(plugin_loader_test sot_tutorial ${broken_targets})
target_compile_definitions(plugin_loader_test PRIVATE
  SOT_TEST_BROKEN_DIR="${broken_dir}"
  SOT_TEST_SHADOW_DIR="${shadow_dir}"
  SOT_TEST_PLUGIN_DIR="${SOT_PLUGIN_OUTPUT_DIR}"
  SOT_TEST_LIB_DIR="${CMAKE_LIBRARY_OUTPUT_DIRECTORY}"
  SOT_TEST_DATA_DIR="${SOT_DATA_OUTPUT_DIR}"
  SOT_TEST_TUTORIAL="$<TARGET_FILE:sot_tutorial>"
  SOT_TEST_NOT_A_LIBRARY="${not_a_library}"
  SOT_TEST_NO_ENTRY="$<TARGET_FILE:plugin_test_no_entry>"
  SOT_TEST_NULL_ENTRY="$<TARGET_FILE:plugin_test_null_entry>"
  SOT_TEST_ENTRY_THROWS="$<TARGET_FILE:plugin_test_entry_throws>"
  SOT_TEST_ABI_VERSION="$<TARGET_FILE:plugin_test_abi_version>"
  SOT_TEST_COMPILER_ABI="$<TARGET_FILE:plugin_test_compiler_abi>"
  SOT_TEST_BUILD_FINGERPRINT="$<TARGET_FILE:plugin_test_build_fingerprint>"
  SOT_TEST_DUPLICATE_TYPE="$<TARGET_FILE:plugin_test_duplicate_type>"
  SOT_TEST_TYPE_TWICE="$<TARGET_FILE:plugin_test_type_twice>"
  SOT_TEST_THROWS="$<TARGET_FILE:plugin_test_throws>"
  SOT_TEST_THROWS_NON_STANDARD="$<TARGET_FILE:plugin_test_throws_non_standard>"
  SOT_TEST_UNRESOLVED="$<TARGET_FILE:plugin_test_unresolved>")

# The discovered tests run one case per process; this runs every case in one process too, where
# plugins stay mapped from case to case (which must not matter). It is also what
# `ctest -R plugin` selects, the discovered names being CamelCase.
add_test(NAME plugin_loader_test_all COMMAND plugin_loader_test)
