#include "feature_point6d.hpp"

namespace sot::features {

FeaturePoint6d::FeaturePoint6d(const std::string& name) : Entity(name) {
  reference_.addRole("target");
}

void FeaturePoint6d::computeError(Vector& e, Time t) {
  poseError(position_(t), reference_(t), pe_, true);
  Selection s;
  if (selec_.at(t, s)) selectEntries(s, pe_.error, e);
}

void FeaturePoint6d::computeJacobian(Matrix& j, Time t) {
  error_(t);  // refreshes pe_
  const Matrix& jq = jq_(t);
  Selection s;
  if (!checkShape(jq_, jq, 6, jq.cols()) || !selec_.at(t, s)) return;
  // The selected rows of de/dxi, then one product: no column-by-column work, no allocation.
  Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 6, 6> rows(s.count, 6);
  for (int i = 0; i < s.count; ++i) rows.row(i) = pe_.dCurrent.row(s.rows[i]);
  j.resize(s.count, jq.cols());
  j.noalias() = rows * jq;
}

void FeaturePoint6d::computeErrordot(Vector& d, Time t) {
  error_(t);
  const Vector& vref = referenceVelocity_(t);
  Selection s;
  if (!checkSize(referenceVelocity_, vref, 6) || !selec_.at(t, s)) return;
  const Vector6 full = pe_.dDesired * vref.head<6>();
  selectEntries(s, full, d);
}

void FeaturePoint6d::validate(ValidationContext& ctx) const { validateRows(ctx, jq_, 6); }

}  // namespace sot::features
