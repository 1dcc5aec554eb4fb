#include "feature_com.hpp"

#include "lie.hpp"

namespace sot::features {

FeatureCom::FeatureCom(const std::string& name) : Entity(name) { reference_.addRole("target"); }

void FeatureCom::computeError(Vector& e, Time t) {
  const Vector& c = com_(t);
  const Vector& r = reference_(t);
  Selection s;
  if (!checkSize(com_, c, 3) || !checkSize(reference_, r, 3) || !selec_.at(t, s)) return;
  const Vector3 full = c.head<3>() - r.head<3>();
  selectEntries(s, full, e);
}

void FeatureCom::computeJacobian(Matrix& j, Time t) {
  const Matrix& jc = jcom_(t);
  Selection s;
  if (!checkShape(jcom_, jc, 3, jc.cols()) || !selec_.at(t, s)) return;
  selectColumns<3>(s, jc.cols(), j,
                   [&](Eigen::Index c) -> Vector3 { return jc.block<3, 1>(0, c); });
}

void FeatureCom::computeErrordot(Vector& d, Time t) {
  const Vector& v = referenceVelocity_(t);
  Selection s;
  if (!checkSize(referenceVelocity_, v, 3) || !selec_.at(t, s)) return;
  const Vector3 full = -v.head<3>();
  selectEntries(s, full, d);
}

void FeatureCom::validate(ValidationContext& ctx) const {
  validateSize(ctx, com_, 3);
  validateRows(ctx, jcom_, 3);
  validateSize(ctx, reference_, 3);
}

}  // namespace sot::features
