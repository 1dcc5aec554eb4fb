#include "feature_point6d.hpp"

#include "lie.hpp"

namespace sot::features {

FeaturePoint6d::FeaturePoint6d(const std::string& name) : Entity(name) {}

void FeaturePoint6d::computeError(Vector& e, Time t) {
  PoseError pe;
  poseError(position_(t), reference_(t), pe, false);
  selectEntries(selec_.at(t), pe.error, e);
}

void FeaturePoint6d::computeJacobian(Matrix& j, Time t) {
  const Matrix& jq = jq_(t);
  checkShape(jq_, jq, 6, jq.cols());
  PoseError pe;
  poseError(position_(t), reference_(t), pe, true);
  selectColumns<6>(selec_.at(t), jq.cols(), j,
                   [&](Eigen::Index c) -> Vector6 { return pe.dCurrent * jq.block<6, 1>(0, c); });
}

void FeaturePoint6d::computeErrordot(Vector& d, Time t) {
  const Vector& vref = referenceVelocity_(t);
  checkSize(referenceVelocity_, vref, 6);
  PoseError pe;
  poseError(position_(t), reference_(t), pe, true);
  const Vector6 full = pe.dDesired * vref.head<6>();
  selectEntries(selec_.at(t), full, d);
}

}  // namespace sot::features
