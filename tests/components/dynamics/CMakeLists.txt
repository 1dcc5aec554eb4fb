sot_add_test(dynamics_model_test SOURCES robot_model_test.cpp kinematics_test.cpp test_models.cpp engine_test.cpp dynamic_entity_test.cpp
             malformed_urdf_test.cpp shipped_robots_test.cpp ../../rt/alloc_counter.cpp LINK sot_dynamics_static sot_dynamics_model
             sot_device_static)
target_compile_definitions(dynamics_model_test PRIVATE
                           SOT_ROBOTS_CORPUS="${PROJECT_SOURCE_DIR}/../shared/robots-corpus"
                           SOT_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots"
                           SOT_MALFORMED_URDF_DIR="${CMAKE_CURRENT_SOURCE_DIR}/malformed")

# The Simbody twin against the native engine, and the DynamicSimbody entity.
sot_add_test(dynamics_simbody_test SOURCES simbody_engine_test.cpp simbody_dynamic_entity_test.cpp simbody_physical_copy.cpp
             test_models.cpp LINK sot_dynamics_static sot_dynamics_simbody sot_dynamics_model)
target_compile_definitions(dynamics_simbody_test PRIVATE
                           SOT_ROBOTS_CORPUS="${PROJECT_SOURCE_DIR}/../shared/robots-corpus"
                           SOT_ROBOTS_DIR="${PROJECT_SOURCE_DIR}/robots")
