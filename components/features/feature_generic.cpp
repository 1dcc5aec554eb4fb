#include "feature_generic.hpp"

#include "feature_support.hpp"

namespace sot::features {

FeatureGeneric::FeatureGeneric(const std::string& name) : Entity(name) {}

void FeatureGeneric::computeJacobian(Matrix& j, Time t) {
  const Matrix& in = jacobianIN_(t);
  checkShape(jacobianIN_, in, errorIN_(t).size(), in.cols());
  j = in;
}

void FeatureGeneric::computeErrordot(Vector& d, Time t) {
  const Eigen::Index m = errorIN_(t).size();
  const Vector& in = errordotIN_(t);
  if (in.size() == 0) {
    d.setZero(m);
    return;
  }
  checkSize(errordotIN_, in, m);
  d = in;
}

}  // namespace sot::features
