#include "feature_pose.hpp"

#include "lie.hpp"

namespace sot::features {

FeaturePose::FeaturePose(const std::string& name) : Entity(name) {}

Homogeneous FeaturePose::relative(Time t) {
  const Homogeneous& a = positionA_(t);
  const Homogeneous& b = positionB_(t);
  const Matrix3 rat = a.topLeftCorner<3, 3>().transpose();
  Homogeneous ab = Homogeneous::Identity();
  ab.topLeftCorner<3, 3>() = rat * b.topLeftCorner<3, 3>();
  ab.topRightCorner<3, 1>() = rat * (b.topRightCorner<3, 1>() - a.topRightCorner<3, 1>());
  return ab;
}

void FeaturePose::computeError(Vector& e, Time t) {
  PoseError pe;
  poseError(relative(t), reference_(t), pe, false);
  selectEntries(selec_.at(t), pe.error, e);
}

void FeaturePose::computeJacobian(Matrix& j, Time t) {
  const Matrix& ja = jqA_(t);
  const Matrix& jb = jqB_(t);
  checkShape(jqA_, ja, 6, ja.cols());
  checkShape(jqB_, jb, 6, ja.cols());
  const Homogeneous ab = relative(t);
  PoseError pe;
  poseError(ab, reference_(t), pe, true);
  // A body twist xi_a of A moves aMb by exp(-xi_a) on the left, which is exp(-Ad(bMa) xi_a)
  // on the right: the relative twist in B is JqB v - Ad(bMa) JqA v.
  const Matrix3 rba = ab.topLeftCorner<3, 3>().transpose();
  const Matrix6 throughA = pe.dCurrent * adjoint(rba, -rba * ab.topRightCorner<3, 1>());
  selectColumns<6>(selec_.at(t), ja.cols(), j, [&](Eigen::Index c) -> Vector6 {
    return pe.dCurrent * jb.block<6, 1>(0, c) - throughA * ja.block<6, 1>(0, c);
  });
}

void FeaturePose::computeErrordot(Vector& d, Time t) {
  const Vector& vref = referenceVelocity_(t);
  checkSize(referenceVelocity_, vref, 6);
  PoseError pe;
  poseError(relative(t), reference_(t), pe, true);
  const Vector6 full = pe.dDesired * vref.head<6>();
  selectEntries(selec_.at(t), full, d);
}

}  // namespace sot::features
