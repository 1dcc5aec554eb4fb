#include <sot/plugin.hpp>

#include "feature_com.hpp"
#include "feature_generic.hpp"
#include "feature_joint_limits.hpp"
#include "feature_point6d.hpp"
#include "feature_pose.hpp"
#include "feature_posture.hpp"
#include "feature_visual_point.hpp"

SOT_PLUGIN(features) {
  using namespace sot::features;
  registry.add<FeaturePoint6d>("FeaturePoint6d", FeaturePoint6d::kDoc);
  registry.add<FeaturePose>("FeaturePose", FeaturePose::kDoc);
  registry.add<FeaturePosture>("FeaturePosture", FeaturePosture::kDoc,
                               FeaturePosture::paramSchema());
  registry.add<FeatureGeneric>("FeatureGeneric", FeatureGeneric::kDoc);
  registry.add<FeatureCom>("FeatureCom", FeatureCom::kDoc);
  registry.add<FeatureVisualPoint>("FeatureVisualPoint", FeatureVisualPoint::kDoc,
                                   FeatureVisualPoint::paramSchema());
  registry.add<FeatureJointLimits>("FeatureJointLimits", FeatureJointLimits::kDoc,
                                   FeatureJointLimits::paramSchema());
}
