sot_add_plugin(tutorial SOURCES
  feedback_controller.cpp
  inverted_pendulum.cpp
  pendulum_model.cpp
  plugin.cpp)

add_executable(sot-tutorial-demo demo/pendulum_demo.cpp)
target_link_libraries(sot-tutorial-demo PRIVATE sot_tutorial_static sot_warnings)
target_include_directories(sot-tutorial-demo PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
add_dependencies(sot-tutorial-demo sot_tutorial)
