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
  ab_ = relative(t);
  poseError(ab_, reference_(t), pe_, true);
  Selection s;
  if (selec_.at(t, s)) selectEntries(s, pe_.error, e);
}

void FeaturePose::computeJacobian(Matrix& j, Time t) {
  error_(t);  // refreshes ab_ and pe_
  const Matrix& ja = jqA_(t);
  const Matrix& jb = jqB_(t);
  Selection s;
  if (!checkShape(jqA_, ja, 6, ja.cols()) || !checkShape(jqB_, jb, 6, ja.cols()) ||
      !selec_.at(t, s)) {
    return;
  }
  // A body twist xi_a of A moves aMb by exp(-xi_a) on the left, which is exp(-Ad(bMa) xi_a)
  // on the right: the relative twist in B is JqB v - Ad(bMa) JqA v.
  const Matrix3 rba = ab_.topLeftCorner<3, 3>().transpose();
  const Matrix6 throughA = pe_.dCurrent * adjoint(rba, -rba * ab_.topRightCorner<3, 1>());
  // The selected rows of both maps, then two products: nothing column by column.
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6> rowsB(s.count, 6), rowsA(s.count, 6);
  for (int i = 0; i < s.count; ++i) {
    rowsB.row(i) = pe_.dCurrent.row(s.rows[i]);
    rowsA.row(i) = throughA.row(s.rows[i]);
  }
  j.resize(s.count, ja.cols());
  j.noalias() = rowsB * jb;
  j.noalias() -= rowsA * ja;
}

void FeaturePose::computeErrordot(Vector& d, Time t) {
  error_(t);
  const Vector& vref = referenceVelocity_(t);
  Selection s;
  if (!checkSize(referenceVelocity_, vref, 6) || !selec_.at(t, s)) return;
  const Vector6 full = pe_.dDesired * vref.head<6>();
  selectEntries(s, full, d);
}

void FeaturePose::validate(ValidationContext& ctx) const {
  validateRows(ctx, jqA_, 6);
  validateRows(ctx, jqB_, 6);
}

}  // namespace sot::features
