#Robot models from URDF(the kinematics and dynamics algorithms and the Dynamic entity build on
#this).urdfdom stays inside this library's sources.
add_library(sot_dynamics_model STATIC
                robot_model.cpp kinematics.cpp dynamics_reference.cpp rigid_body_dynamics.cpp
                native_engine.cpp)
    target_link_libraries(sot_dynamics_model PUBLIC sot_framework Eigen3::Eigen PRIVATE
                              urdfdom::urdfdom_model sot_warnings)
        target_include_directories(sot_dynamics_model PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
            set_target_properties(sot_dynamics_model PROPERTIES POSITION_INDEPENDENT_CODE ON)

                sot_add_plugin(
                    dynamics SOURCES dynamic_entity.cpp plugin.cpp LINK sot_dynamics_model)
