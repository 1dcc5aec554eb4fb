# The robotics library (docs/conventions.md): SO(3) and SE(3), the spatial algebra, joint models,
# size checks and the robot description read from URDF. A static library, not a plugin: every
# component that needs robotics links it; urdfdom stays inside its sources.
add_library(sot_robotics STATIC src/lie.cpp src/checks.cpp src/format.cpp src/robot_model.cpp)
target_link_libraries(sot_robotics PUBLIC sot_framework Eigen3::Eigen
                      PRIVATE urdfdom::urdfdom_model sot_warnings)
target_include_directories(sot_robotics PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
set_target_properties(sot_robotics PROPERTIES POSITION_INDEPENDENT_CODE ON)
