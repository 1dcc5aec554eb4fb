# Tests of the 'features' plugin, against a random kinematic chain written in the test (no
# dependency on the dynamics plugin).
sot_add_test(features_test SOURCES
  chain.cpp
  chain_test.cpp
  point6d_test.cpp
  pose_test.cpp
  posture_com_generic_test.cpp
  visual_point_test.cpp
  joint_limits_test.cpp
  realtime_test.cpp
  deployment_test.cpp
  ../../rt/alloc_counter.cpp
  LINK sot_features_static)
# The deployment test also loads the shared module from the build tree.
add_dependencies(features_test sot_features)
