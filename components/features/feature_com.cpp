#include "feature_com.hpp"

#include "lie.hpp"

namespace sot::features {

FeatureCom::FeatureCom(const std::string& name) : Entity(name) { reference_.addRole("target"); }

void FeatureCom::computeError(Vector& e, Time t) {
  const Vector& c = com_(t);
  const Vector& r = reference_(t);
  checkSize(com_, c, 3);
  checkSize(reference_, r, 3);
  const Vector3 full = c.head<3>() - r.head<3>();
  selectEntries(selec_.at(t), full, e);
}

void FeatureCom::computeJacobian(Matrix& j, Time t) {
  const Matrix& jc = jcom_(t);
  checkShape(jcom_, jc, 3, jc.cols());
  selectColumns<3>(selec_.at(t), jc.cols(), j,
                   [&](Eigen::Index c) -> Vector3 { return jc.block<3, 1>(0, c); });
}

void FeatureCom::computeErrordot(Vector& d, Time t) {
  const Vector& v = referenceVelocity_(t);
  checkSize(referenceVelocity_, v, 3);
  const Vector3 full = -v.head<3>();
  selectEntries(selec_.at(t), full, d);
}

}  // namespace sot::features
