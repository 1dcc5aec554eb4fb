#include "feature_generic.hpp"

#include "feature_support.hpp"

namespace sot::features {

FeatureGeneric::FeatureGeneric(const std::string& name) : Entity(name) {}

void FeatureGeneric::computeJacobian(Matrix& j, Time t) {
  const Matrix& in = jacobianIN_(t);
  if (!checkShape(jacobianIN_, in, errorIN_(t).size(), in.cols())) return;
  j = in;
}

void FeatureGeneric::computeErrordot(Vector& d, Time t) {
  const Eigen::Index m = errorIN_(t).size();
  const Vector& in = errordotIN_(t);
  if (in.size() == 0) {
    d.setZero(m);
    return;
  }
  if (!checkSize(errordotIN_, in, m)) return;
  d = in;
}

void FeatureGeneric::validate(ValidationContext& ctx) const {
  const Vector* e = ValidationContext::known(errorIN_);
  if (e == nullptr) return;
  validateRows(ctx, jacobianIN_, e->size());
  const Vector* d = ValidationContext::known(errordotIN_);
  if (d != nullptr && d->size() != 0) validateSize(ctx, errordotIN_, e->size());
}

}  // namespace sot::features
