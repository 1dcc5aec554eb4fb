add_subdirectory(tutorial)
add_subdirectory(dynamics)
add_subdirectory(features)
