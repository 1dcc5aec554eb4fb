cmake_minimum_required(VERSION 3.22)
project(sot VERSION 0.1.0 DESCRIPTION "Whole-body robot control framework" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SOT_WERROR "Treat compiler warnings as errors" ON)
option(SOT_BUILD_TESTS "Build the test suite and benchmarks" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/framework/cmake)
include(SotDependencies)
include(SotLayout)
include(SotPlugin)

add_library(sot_warnings INTERFACE)
target_compile_options(sot_warnings INTERFACE -Wall -Wextra -Wpedantic
                                              $<$<BOOL:${SOT_WERROR}>:-Werror>)

add_subdirectory(framework)
add_subdirectory(components)
add_subdirectory(web)

# The robots and deployments are data: linked into the build tree's data folder, installed
# into the prefix's.
sot_add_data(robots ${CMAKE_CURRENT_SOURCE_DIR}/robots EXCLUDE tools)
sot_add_data(deploy ${CMAKE_CURRENT_SOURCE_DIR}/deploy)

if(SOT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
