# The required Debian packages (see docs/architecture.md). Versions as Debian 12 ships them.
find_package(Threads REQUIRED)
find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(nlohmann_json 3.11 REQUIRED)
find_package(Boost 1.74 REQUIRED)
# websocketpp's version file accepts exactly its own version, and urdfdom ships none: ask for none.
find_package(websocketpp REQUIRED)
find_package(urdfdom REQUIRED)
find_package(Simbody 3.7 REQUIRED)

# Debian's Simbody is built without NDEBUG, and some of its classes change layout with NDEBUG:
# every target that includes Simbody headers links this, which undoes CMake's -DNDEBUG for it.
# Keep Simbody headers out of widely included headers so the rest keeps NDEBUG.
if(NOT TARGET sot_simbody)
  add_library(sot_simbody INTERFACE)
  target_link_libraries(sot_simbody INTERFACE SimTKsimbody SimTKmath SimTKcommon)
  target_compile_options(sot_simbody INTERFACE -UNDEBUG -Wno-array-bounds)
endif()
