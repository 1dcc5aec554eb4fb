# Plugin 'features': the sot-core features (docs/components/features.md).
sot_add_plugin(features SOURCES
  lie.cpp
  feature_support.cpp
  feature_point6d.cpp
  feature_pose.cpp
  feature_posture.cpp
  feature_generic.cpp
  feature_com.cpp
  feature_visual_point.cpp
  feature_joint_limits.cpp
  plugin.cpp
  LINK sot_robotics)
