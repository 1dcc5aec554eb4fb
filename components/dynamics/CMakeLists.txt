# The kinematics and dynamics algorithms on the robotics library's model (the Dynamic entity
# builds on them).
add_library(sot_dynamics_model STATIC
  kinematics.cpp dynamics_reference.cpp rigid_body_dynamics.cpp native_engine.cpp)
target_link_libraries(sot_dynamics_model PUBLIC sot_framework sot_robotics Eigen3::Eigen
                      PRIVATE sot_warnings)
target_include_directories(sot_dynamics_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
set_target_properties(sot_dynamics_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

# The Simbody twin of the native engine: the only objects that include Simbody headers, so the
# only ones compiled with sot_simbody's -UNDEBUG (Debian's Simbody layout needs it). Its header,
# simbody_engine.hpp, includes no Simbody.
add_library(sot_dynamics_simbody STATIC simbody_engine.cpp)
target_link_libraries(sot_dynamics_simbody PUBLIC sot_dynamics_model
                      PRIVATE sot_simbody urdfdom::urdfdom_model sot_warnings)
set_target_properties(sot_dynamics_simbody PROPERTIES POSITION_INDEPENDENT_CODE ON)

sot_add_plugin(dynamics SOURCES dynamic_entity.cpp simbody_dynamic_entity.cpp plugin.cpp
               LINK sot_dynamics_model sot_dynamics_simbody)
