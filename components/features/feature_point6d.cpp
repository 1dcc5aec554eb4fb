#include "feature_point6d.hpp"

namespace sot::features {

FeaturePoint6d::FeaturePoint6d(const std::string& name) : Entity(name) {
  reference_.addRole("target");
}

void FeaturePoint6d::computeError(Vector& e, Time t) {
  poseError(position_(t), reference_(t), pe_, true);
  selectEntries(selec_.at(t), pe_.error, e);
}

void FeaturePoint6d::computeJacobian(Matrix& j, Time t) {
  error_(t);  // refreshes pe_
  const Matrix& jq = jq_(t);
  checkShape(jq_, jq, 6, jq.cols());
  // The selected rows of de/dxi, then one product: no column-by-column work, no allocation.
  const Selection s = selec_.at(t);
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6> rows(s.count, 6);
  for (int i = 0; i < s.count; ++i) rows.row(i) = pe_.dCurrent.row(s.rows[i]);
  j.resize(s.count, jq.cols());
  j.noalias() = rows * jq;
}

void FeaturePoint6d::computeErrordot(Vector& d, Time t) {
  error_(t);
  const Vector& vref = referenceVelocity_(t);
  checkSize(referenceVelocity_, vref, 6);
  const Vector6 full = pe_.dDesired * vref.head<6>();
  selectEntries(selec_.at(t), full, d);
}

}  // namespace sot::features
