# The cart-pole model on its own, for the entities and for tools that design gains.
add_library(sot_tutorial_model STATIC pendulum_model.cpp)
target_link_libraries(sot_tutorial_model PUBLIC Eigen3::Eigen PRIVATE sot_warnings)
target_include_directories(sot_tutorial_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(sot_tutorial_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

sot_add_plugin(tutorial SOURCES
  feedback_controller.cpp
  inverted_pendulum.cpp
  plugin.cpp
  LINK sot_tutorial_model)

# The seed's tutorial session; it creates its entities from the loaded plugin.
add_executable(sot-tutorial-demo demo/pendulum_demo.cpp)
target_link_libraries(sot-tutorial-demo PRIVATE sot_framework sot_tutorial_model sot_warnings)
add_dependencies(sot-tutorial-demo sot_tutorial)
