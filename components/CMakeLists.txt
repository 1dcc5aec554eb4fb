add_subdirectory(tutorial)
