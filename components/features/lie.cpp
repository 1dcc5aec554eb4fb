#include "lie.hpp"

#include <Eigen/Geometry>
#include <cmath>

namespace sot::features {

void poseError(const Homogeneous& current, const Homogeneous& desired, PoseError& out,
               bool derivatives) {
  const Matrix3 r = current.topLeftCorner<3, 3>();
  const Matrix3 rd = desired.topLeftCorner<3, 3>();
  const Matrix3 rerr = rd.transpose() * r;
  const Vector3 et =
      r.transpose() * (current.topRightCorner<3, 1>() - desired.topRightCorner<3, 1>());
  const Vector3 phi = logSO3(rerr);
  out.error << et, phi;
  if (!derivatives) return;
  // Current frame moved by (v, w): p' = R v and R' = R [w]x give et' = v + et x w; Rerr
  // becomes Rerr exp(w), whose log moves by Jr^-1 w (exact, not the small-angle identity).
  const Matrix3 jinv = inverseRightJacobian(phi);
  out.dCurrent.topLeftCorner<3, 3>().setIdentity();
  out.dCurrent.topRightCorner<3, 3>() = skew(et);
  out.dCurrent.bottomLeftCorner<3, 3>().setZero();
  out.dCurrent.bottomRightCorner<3, 3>() = jinv;
  // Desired frame moved by (vd, wd): pd' = Rd vd, and Rerr becomes exp(-wd) Rerr, that is
  // Rerr exp(-Rerr^T wd).
  out.dDesired.topLeftCorner<3, 3>() = -rerr.transpose();
  out.dDesired.topRightCorner<3, 3>().setZero();
  out.dDesired.bottomLeftCorner<3, 3>().setZero();
  out.dDesired.bottomRightCorner<3, 3>() = -jinv * rerr.transpose();
}

}  // namespace sot::features
